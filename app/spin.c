/* msspice spin DECK.cir [-o FILE] [-r DIST] [-j N]: the CTA-2034-A curves
 * (field/spin.h) of the sources of the deck's first printed spl(): their
 * pressure at DIST (the spl()'s r=, else 2 m) on the standard's two orbits,
 * 70 points every 10 degrees, as 72 more spl() columns of a run of the
 * deck (its sweep, every variant), then reduced to the on-axis response,
 * the listening window, the early reflections (and their five groups), the
 * sound power, the predicted in-room response and the two directivity
 * indices, one CSV row per frequency; a stepped deck's table as msspice
 * run's: the stepped parameters first, one block of rows a variant. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../analyses/step.h"
#include "../core/batch.h"
#include "../core/common.h"
#include "../core/quantity.h"
#include "../field/spin.h"
#include "../util/csv.h"
#include "../util/xalloc.h"
#include "../study/plan.h"
#include "cli.h"

typedef struct spinctx {
    FILE *out;
    int col[2][FLD_SPIN_N];      /* the orbits' columns */
    int digits;
    const ms_variants *V;
} spinctx;

static ms_status sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    spinctx *x = ctx;
    int dg = x->digits ? x->digits : v->numdgt, ns = x->V->nstep;
    for (int k = 0; k < r->npts; k++) {
        const double *row = r->val + (size_t)k * (size_t)r->ncols;
        double complex orbit[2][FLD_SPIN_N];
        for (int o = 0; o < 2; o++)
            for (int a = 0; a < FLD_SPIN_N; a++)   /* a peak pressure of that level (spin.h reads peaks) */
                orbit[o][a] = sqrt(2) * 20e-6 * pow(10, row[x->col[o][a]] / 20);
        fld_spin s;
        fld_spin_eval(orbit[0], orbit[1], &s);
        const double c[] = {s.on, s.lw, s.er, s.sp, s.pir, s.spdi, s.erdi, s.floor_b, s.ceiling_b, s.front_b, s.side_b,
                            s.rear_b};
        for (int j = 0; j < ns; j++) {
            ms_csv_put_number(x->out, x->V->val[(size_t)i * ns + j], dg);
            fputc(',', x->out);
        }
        ms_csv_put_number(x->out, v->sweep.f[k], dg);
        for (size_t j = 0; j < sizeof c / sizeof c[0]; j++) {
            fputc(',', x->out);
            ms_csv_put_number(x->out, c[j], dg);
        }
        fputc('\n', x->out);
    }
    return MS_OK;
}

/* The deck's first printed spl() with its sources. */
static const ms_print *first_spl(const ms_design *dsn)
{
    for (int i = 0; i < dsn->nprint; i++) {
        const ms_print *p = dsn->prints.v[i];
        if (!strncmp(p->col, "spl(", 4) && p->nelem > 0) return p;
    }
    return NULL;
}

ms_status ms_cmd_spin(int argc, char **argv)
{
    const char *deck = NULL, *outpath = NULL, *dist = NULL;
    int threads = 0;
    for (int i = 0; i < argc; i++) {
        double v;
        const char *js;
        if (!strcmp(argv[i], "-o") && i + 1 < argc) outpath = argv[++i];
        else if (!strcmp(argv[i], "-r") && i + 1 < argc) {
            dist = argv[++i];
            if (ms_parse_si("-r", dist, "m", &v)) return MS_ERR_INPUT;
            if (!(v > 0)) { fprintf(stderr, "msspice: error: -r must be a positive distance (m)\n"); return MS_ERR_INPUT; }
        } else if ((js = ms_opt_threads(argc, argv, &i))) {
            if (ms_parse_threads(js, &threads)) return MS_ERR_INPUT;
        } else if (argv[i][0] == '-' && argv[i][1]) return ms_bad_option("spin", argv[i]);
        else if (!deck) deck = argv[i];
        else { fprintf(stderr, "msspice: error: more than one deck given\n"); return MS_ERR_INPUT; }
    }
    if (!deck) return ms_usage(stderr, MS_ERR_INPUT);
    ms_loaded L;
    ms_status rc = ms_load(&L, deck, 0);
    if (rc) { ms_loaded_free(&L); return rc; }
    ms_design *dsn = L.design;
    const ms_print *p = first_spl(dsn);
    if (!p) {
        fprintf(stderr, "%s: error: msspice spin needs a printed spl() naming the sources (spl(woofer, tweeter, r=2))\n",
                deck);
        ms_loaded_free(&L);
        return MS_ERR_INPUT;
    }
    if (!dist) dist = p->dist_text ? p->dist_text : "2";
    int ns = p->nelem, nargs = ns + 3;
    const char **args = ms_xcalloc((size_t)nargs, sizeof *args);
    ms_loc *loc = ms_xcalloc((size_t)nargs, sizeof *loc);
    char rarg[64], aarg[32], parg[32];
    snprintf(rarg, sizeof rarg, "r=%s", dist);
    for (int j = 0; j < ns; j++) args[j] = ms_design_elem(dsn, p->elems[j])->e.name;
    args[ns] = rarg;
    args[ns + 1] = aarg;
    args[ns + 2] = parg;
    for (int j = 0; j < nargs; j++) loc[j] = p->loc;
    ms_print *orb[2][FLD_SPIN_N];
    for (int o = 0; o < 2 && !rc; o++)
        for (int a = 0; a < FLD_SPIN_N && !rc; a++) {
            int deg = 10 * a <= 180 ? 10 * a : 10 * a - 360;
            snprintf(aarg, sizeof aarg, "angle=%d", deg);
            snprintf(parg, sizeof parg, "phi=%d", o ? 90 : 0);
            if (!(orb[o][a] = ms_print_bind(dsn, "spl", args, loc, nargs, &p->loc, &L.d))) rc = MS_ERR_INPUT;
            else ms_print_add(dsn, orb[o][a], 1);
        }
    spinctx x = {.digits = 0};
    ms_common cm;
    ms_common_init(&cm, &L.d);
    ms_settings_env(&cm);   /* the cache directory and block size from the environment, as msspice run takes them */
    cm.threads = threads;
    ms_variants V = {0};
    ms_plan P = {0};
    ms_override none[1];
    if (!rc && ms_step_variants(dsn, none, 0, &V, &cm)) rc = MS_ERR_INPUT;
    if (!rc) ms_plan_make(&P, &V, none, 0);
    x.V = &V;
    if (!rc && !(x.out = ms_open_out(outpath))) rc = MS_ERR_INPUT;
    if (!rc) {
        for (int o = 0; o < 2; o++)
            for (int a = 0; a < FLD_SPIN_N; a++) x.col[o][a] = orb[o][a]->col0;
        for (int j = 0; j < V.nstep; j++) {
            ms_csv_put_field(x.out, V.name[j]);
            fputc(',', x.out);
        }
        fputs("freq,spl(on),spl(lw),spl(er),spl(sp),spl(pir),di(sp),di(er),spl(floor),spl(ceiling),spl(front),"
              "spl(side),spl(rear)\n", x.out);
        rc = ms_batch(dsn, P.runs, P.n, 0, NULL, sink, &x, &cm);
        if (ms_close_out(x.out, outpath) && !rc) rc = MS_ERR_IO;
    }
    ms_plan_free(&P);
    ms_variants_free(&V);
    free(args);
    free(loc);
    ms_common_free(&cm);
    ms_loaded_free(&L);
    return rc;
}
