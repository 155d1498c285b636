/* msspice ts DECK.cir: the Thiele-Small parameters of every YDRIVER in a
 * deck (its own parameter values), as CSV rows driver,parameter,value,unit,
 * and the enclosure it sits in (box_ rows, app/enclosure.h); and the lumped
 * twin of every FEA diaphragm (YZFEA2, YZFEA: app/twin.h). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "../core/common.h"
#include "../elements/driver.h"
#include "../util/csv.h"
#include "../util/xalloc.h"
#include "cli.h"
#include "enclosure.h"
#include "twin.h"

static const struct { const char *name; size_t off; const char *unit; } rows[] = {
#define R(f, u) {#f, offsetof(el_ts, f), u}
    R(fs, "Hz"),       R(qms, ""),        R(qes, ""),        R(qts, ""),
    R(vas, "m^3"),     R(mms, "kg"),      R(mmd, "kg"),      R(cms, "m/N"),
    R(rms, "N s/m"),   R(bl, "T m"),      R(re, "ohm"),      R(le, "H"),
    R(sd, "m^2"),      R(a, "m"),         R(mas, "kg/m^4"),  R(cas, "m^5/N"),
    R(ras, "N s/m^5"), R(res, "ohm"),     R(cmes, "F"),      R(lces, "H"),
    R(rat, "N s/m^5"), R(rmt, "N s/m"),   R(eta0, ""),       R(spl_1w, "dB"),
    R(spl_1v, "dB"),
#undef R
};

/* The twin of each FEA diaphragm, its model analysed once however many
 * elements share it; -1 after an error. */
static int report_fea(FILE *f, const ms_values *v, int digits, ms_diag *dg)
{
    int n = 0, nm = v->d->models.n;
    fea_twin *tw = ms_xcalloc((size_t)(nm ? nm : 1), sizeof *tw);
    signed char *done = ms_xcalloc((size_t)(nm ? nm : 1), 1);
    for (int i = 0; i < v->d->elems.n && n >= 0; i++) {
        const ms_elem *e = &v->el[i];
        if (!(e->type->flags & MS_EF_FEA)) continue;
        int m = ms_design_find_model(v->d, ms_sval(e, 0));   /* model= is the first parameter of both */
        if (m < 0) continue;
        if (!done[m]) done[m] = ms_twin_of_card(&v->model[m], dg, &tw[m]) ? -1 : 1;
        if (done[m] < 0) { n = -1; break; }
        ms_twin_rows(f, e->name, &tw[m], digits);
        n++;
    }
    free(tw);
    free(done);
    return n;
}

static int report(FILE *f, const ms_values *v, int digits, ms_diag *dg)
{
    int n = 0;
    fputs("driver,parameter,value,unit\n", f);
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        if (e->type != &el_driver) continue;
        el_ts t;
        el_driver_ts(e, &t);
        for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++)
            fprintf(f, "%s,%s,%.*e,%s\n", e->name, rows[r].name, digits - 1,
                    *(const double *)((const char *)&t + rows[r].off), rows[r].unit);
        ms_enclosure_report(f, v, e, digits);
        n++;
    }
    int nf = report_fea(f, v, digits, dg);
    return nf < 0 ? -1 : n + nf;
}

ms_status ms_cmd_ts(int argc, char **argv)
{
    const char *deck = NULL, *outpath = NULL;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc) outpath = argv[++i];
        else if (argv[i][0] == '-' && argv[i][1]) return ms_bad_option("ts", argv[i]);
        else if (!deck) deck = argv[i];
        else { fprintf(stderr, "msspice: error: more than one deck given\n"); return MS_ERR_INPUT; }
    }
    if (!deck) return ms_usage(stderr, MS_ERR_INPUT);
    ms_loaded L;
    ms_status rc = ms_load(&L, deck, MS_ELAB_NO_ANALYSIS);
    if (!rc) {
        ms_common cm;
        ms_common_init(&cm, &L.d);
        ms_settings_env(&cm);
        ms_values *v = ms_design_eval(L.design, NULL, 0, &cm);
        FILE *out = ms_open_out(outpath);
        if (!out) rc = MS_ERR_INPUT;
        else {
            int n = v->nerr ? -1 : report(out, v, v->numdgt, &L.d);
            if (n < 0) rc = MS_ERR_INPUT;
            else if (!n) {
                fprintf(stderr, "%s: error: no YDRIVER and no FEA diaphragm (YZFEA2, YZFEA) in the deck\n", deck);
                rc = MS_ERR_INPUT;
            }
            if (ms_close_out(out, outpath) && !rc) rc = MS_ERR_IO;
        }
        ms_values_free(&v);
        ms_common_free(&cm);
    }
    ms_loaded_free(&L);
    return rc;
}
