#include "impulse.h"
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../core/quantity.h"
#include "../util/csv.h"
#include "../util/impulse.h"
#include "../util/xalloc.h"
#include "cli.h"

typedef struct ictx {
    const ms_design *d;
    const ms_variants *V;
    int first, digits, nq;
    const ms_print **q;          /* the quantities with a complex value, one each */
    double complex *x0;          /* [variant * nq + j]: their values at 0 Hz */
    unsigned char *dc;           /* 1 where that value exists */
    FILE *out;
    ms_diag *dg;
    ms_status rc;
} ictx;

static int nunknowns(const ms_design *dsn, const ms_values *v)
{
    int n = dsn->nnodes - 1;
    for (int i = 0; i < dsn->elems.n; i++) n += v->el[i].type->nbr;
    return n;
}

static double complex value_at(const ictx *c, int j, const ms_values *v, const ms_result *r, int k)
{
    ms_sol s = {v, r->x + (size_t)k * (size_t)nunknowns(c->d, v), 2 * M_PI * v->sweep.f[k], k};
    return ms_print_cplx(c->q[j], &s);
}

/* the 0 Hz point's run: each quantity's value, where the circuit has one */
static ms_status dc_sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    ictx *c = ctx;
    for (int j = 0; j < c->nq; j++) {
        double complex x = r->flag[0] & MS_PT_SINGULAR ? NAN : value_at(c, j, v, r, 0);
        c->x0[(size_t)i * c->nq + j] = x;
        c->dc[(size_t)i * c->nq + j] = isfinite(creal(x)) && isfinite(cimag(x));
    }
    return MS_OK;
}

static ms_status grid_sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    ictx *c = ctx;
    if (r->nfail) {
        for (int k = 0; k < r->npts; k++)
            if (r->flag[k] & MS_PT_SINGULAR) {
                ms_error(c->dg, NULL, "--impulse: the circuit is singular at %g Hz of the impulse grid", v->sweep.f[k]);
                break;
            }
        return c->rc = MS_ERR_SOLVE;
    }
    int npts = v->sweep.n, N = ms_impulse_nout(npts);
    double df = v->sweep.f[0];
    double complex *X = ms_xmalloc((size_t)npts * sizeof *X);
    double *t = ms_xmalloc((size_t)N * sizeof *t), *h = ms_xmalloc((size_t)N * (size_t)c->nq * sizeof *h),
           *st = ms_xmalloc((size_t)N * (size_t)c->nq * sizeof *st);
    for (int j = 0; j < c->nq; j++) {
        for (int k = 0; k < npts; k++) X[k] = value_at(c, j, v, r, k);
        size_t at = (size_t)i * c->nq + j;
        double complex x0 = c->dc[at] ? c->x0[at] : ms_impulse_dc(X);
        ms_impulse_response(x0, X, npts, df, t, h + (size_t)j * N, st + (size_t)j * N);
    }
    const double *sv = c->V->nstep ? c->V->val + (size_t)(c->first + i) * c->V->nstep : NULL;
    for (int k = 0; k < N; k++) {
        for (int s = 0; s < c->V->nstep; s++) {
            ms_csv_put_number(c->out, sv[s], c->digits);
            fputc(',', c->out);
        }
        ms_csv_put_number(c->out, t[k], c->digits);
        for (int j = 0; j < c->nq; j++) {
            fputc(',', c->out);
            ms_csv_put_number(c->out, h[(size_t)j * N + k], c->digits);
            fputc(',', c->out);
            ms_csv_put_number(c->out, st[(size_t)j * N + k], c->digits);
        }
        fputc('\n', c->out);
    }
    free(X), free(t), free(h), free(st);
    return MS_OK;
}

ms_status ms_write_impulse(const ms_design *dsn, const ms_run *runs, int n, const ms_variants *V, int first, const char *path,
                     int digits, ms_common *cm)
{
    ictx c = {dsn, V, first, digits};
    c.dg = cm->d;
    c.q = ms_xcalloc((size_t)dsn->nprint + 1, sizeof *c.q);
    const char **names = ms_xcalloc((size_t)dsn->nprint + 1, sizeof *names);
    for (int i = 0; i < dsn->nprint; i++) {
        const ms_print *p = dsn->prints.v[i];
        const char *name = ms_print_cplx_name(dsn, p);
        int seen = !name;
        for (int j = 0; j < c.nq && !seen; j++) seen = !strcmp(names[j], name);
        if (seen) continue;
        names[c.nq] = name;
        c.q[c.nq++] = p;
    }
    ms_status rc = MS_OK;
    if (!c.nq) {
        ms_error(cm->d, NULL, "--impulse: no printed quantity has a complex value (v, i, z, spl, x, u, q or a complex "
                 "expression)");
        rc = MS_ERR_INPUT;
    }
    c.x0 = ms_xcalloc((size_t)n * (size_t)(c.nq ? c.nq : 1), sizeof *c.x0);
    c.dc = ms_xcalloc((size_t)n * (size_t)(c.nq ? c.nq : 1), 1);
    /* 0 Hz first, quietly: a circuit singular there gets its value from the grid's first points */
    if (!rc) {
        ms_diag q;
        ms_diag_init(&q);
        q.quiet = 1;
        ms_common c0 = *cm;
        c0.d = &q;
        c0.impulse = 2;
        c0.progress = 0;
        ms_batch(dsn, runs, n, 1, NULL, dc_sink, &c, &c0);
        ms_diag_free(&q);
    }
    if (!rc && !(c.out = ms_open_out(path))) rc = MS_ERR_INPUT;
    if (!rc) {
        for (int s = 0; s < V->nstep; s++) {
            ms_csv_put_field(c.out, V->name[s]);
            fputc(',', c.out);
        }
        fputs("time", c.out);
        for (int j = 0; j < c.nq; j++) {
            char *a = ms_xmalloc(strlen(names[j]) + 16);
            sprintf(a, "impulse(%s)", names[j]);
            fputc(',', c.out);
            ms_csv_put_field(c.out, a);
            sprintf(a, "step(%s)", names[j]);
            fputc(',', c.out);
            ms_csv_put_field(c.out, a);
            free(a);
        }
        fputc('\n', c.out);
        ms_common c1 = *cm;
        c1.impulse = 1;
        rc = ms_batch(dsn, runs, n, 1, NULL, grid_sink, &c, &c1);
        cm->st = c1.st;
        if (!rc) rc = c.rc;
        if (ms_close_out(c.out, path && strcmp(path, "-") ? path : NULL) && !rc) rc = MS_ERR_IO;
    }
    free(c.q), free(names), free(c.x0), free(c.dc);
    return rc;
}
