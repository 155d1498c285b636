/* Every element type's frequency derivative (ac_dload) against the central
 * difference of its stamp (ac_load) at omega +- h, entry by entry, at a low,
 * a middle and a high frequency: the derivative gd() solves with
 * (A dx = db - dA x) is the element's own closed form, so each must be the
 * exact derivative of its load. Types whose load is a table of the sweep's
 * points (YZFEA, YZFEA2) give none, and say so. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../../core/common.h"
#include "../../core/solve.h"
#include "../../core/store.h"
#include "../../elab/elab.h"
#include "../../elements/registry.h"
#include "unit.h"

static const char deck[] =
    "one of each\n.options validity=off\n"
    "V1 1 0 AC 1\nR1 1 2 5\nC1 2 0 10u\nL1 2 3 1m\nL2 3 0 2m\nK1 L1 L2 0.3\n"
    "I1 0 3 AC 0.1\nE1 4 0 2 0 2\nF1 4 5 V1 0.5\nG1 5 0 2 0 1m\nH1 6 0 V1 3\nR6 6 0 1k\nR5 5 0 1k\nR4 4 0 1k\n"
    "E2 7 0 LAPLACE {v(2)} {(1 + s/1k)/(1 + s/2k + s*s/1e8)}\nR7 7 0 1\n"
    "G2 8 0 LAPLACE {v(2)} {1m/(1 + s/500)}\nR8 8 0 1\n"
    "YGYRATOR g 2 0 m1 0 r=4\nYTRANSFORMER t m1 0 a1 0 n=2m\nRm m1 0 3\n"
    "YCAVITY cav a1 0 v=2m q=7\nYPORT port a1 a2 r=20m l=0.1\nYTUBE tube a2 a3 r=0.2m l=5m\n"
    "YSLIT slit a3 a4 t=0.1m w=5m l=2m\nYPERFORATE perf a4 a5 a=0.4m b=2m t=0.3m n=12\n"
    "YSCREEN scr a5 a6 mesh=100 s=1e-4\nYSCREEN scr2 a6 a7 r=1e4\n"
    "YRADIATOR rb a7 0 a=6.2m\nYRADIATOR rt a7 0 a=6.2m model=tube\nYRADIATOR rx a7 0 a=6.2m model=exact\n"
    "YWAVEGUIDE wg a1 0 b1 0 s=1e-3 l=0.3\nYWAVEGUIDE wl b1 0 b2 0 s=1e-4 l=0.2 loss=1\nYCAVITY cb b2 0 v=1m\n"
    "YDRIVER d1 1 0 f1 r1 re=6 le=1m rle=30 bl=7 mms=20m cms=1m rms=1 sd=0.02\nYRADIATOR f1r f1 0 a=80m\nYCAVITY r1c r1 0 v=10m\n"
    "YDRIVER d2 1 0 f2 0 re=6 le=0.5m model=lr2 l2=0.4m r2=5 bl=7 mmd=20m cms=1m rms=1 sd=0.02\nYRADIATOR f2r f2 0 a=80m\n"
    "YDRIVER d3 1 0 f3 0 re=6 model=semi ke=0.05 n=0.7 bl=7 mmd=20m cms=1m rms=1 sd=0.02\nYRADIATOR f3r f3 0 a=80m\n"
    "YHORN hc b2 0 h1 0 s1=1e-3 s2=1e-2 l=0.5 flare=con\nYHORN he h1 0 h2 0 s1=1e-3 s2=1e-2 l=0.5 flare=exp\n"
    "YHORN ht h2 0 h3 0 s1=1e-3 s2=1e-2 l=0.5 flare=tractrix\nYRADIATOR hr h3 0 a=56m\n"
    "YWAVEGUIDE wf a3 0 b3 0 s=1e-3 l=0.2 fill=8000\nYCAVITY cf b3 0 v=5m fill=5000\n"
    "YCAVITY cl r2 0 v=20m ql=7 qa=30\nYPORT pl r2 0 r=25m l=0.1 qp=40\n"
    "YDRIVER d4 1 0 f4 r2 re=6 le=0.5m bl=7 mmd=20m cms=1m rms=1 sd=0.02\nYRADIATOR f4r f4 0 a=80m\n"
    "YPASSIVE pr r2 0 mmd=30m cms=0.5m rms=2 sd=0.03\n"
    /* LTspice's parasitics, and the transmission lines T, O, W (one short, one long in wavelengths) */
    "L5 2 9 1m Rser=0.5 Rpar=2k Cpar=10p\nR9 9 0 10\nC5 2 10 4u Rser=0.2 Lser=10n RLshunt=5 Rpar=1meg Cpar=1n m=2\n"
    "R10 10 0 10\nV2 11 0 AC 1 Rser=1 Cpar=1n\nR11 11 2 10\nT1 2 0 12 0 Z0=50 TD=20u\nR12 12 0 60\n"
    "O1 2 0 13 0 ol\nR13 13 0 75\n.model ol LTRA R=12 L=260n C=95p LEN=2000\n"
    "W1 2 0 14 0 N=1 L=0.8 RLGCmodel=wm\nR14 14 0 75\n.model wm W MODELTYPE=RLGC N=1 Lo=260n Co=95p Ro=12 Go=1m\n"
    ".ac list 37 1234 15000\n.end\n";

/* the load of e at omega into st (cleared), its values copied out */
static void load(const ms_elem *e, ms_stamp *st, double w, int k, double complex *A, double complex *b, int nnz, int n,
                 int deriv)
{
    ms_stamp_clear(st);
    if (deriv) e->type->ac_dload(e, st, w, k);
    else e->type->ac_load(e, st, w, k);
    memcpy(A, st->Ax, (size_t)nnz * sizeof *A);
    memcpy(b, st->b, (size_t)n * sizeof *b);
}

int main(void)
{
    ms_diag d;
    ms_diag_init(&d);
    nl_deck *k = nl_deck_load_string("unit.cir", deck, &d);
    ms_design *dsn = ms_elab(k, 0, NULL, &d);
    CHECK("dload.deck", !d.nerr, "the deck has errors");
    if (d.nerr) return 1;
    ms_common cm;
    ms_common_init(&cm, &d);
    ms_values *v = ms_design_eval(dsn, NULL, 0, &cm);
    ms_topo *t = ms_topo_build(dsn, &cm);
    ms_store *store = ms_store_new();
    CHECK("dload.values", !v->nerr && t && !ms_values_prepare(v, &cm, store), "evaluation failed");
    ms_topo_attach(t, v);
    ms_stamp st;
    ms_stamp_alloc(&st, (ms_pattern *)&t->pat);
    int nnz = t->pat.nnz, n = t->n, seen[64] = {0}, ntypes = 0;
    double complex *ap = malloc((size_t)nnz * sizeof *ap), *am = malloc((size_t)nnz * sizeof *am),
                   *ad = malloc((size_t)nnz * sizeof *ad), *bp = malloc((size_t)n * sizeof *bp),
                   *bm = malloc((size_t)n * sizeof *bm), *bd = malloc((size_t)n * sizeof *bd);
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        char id[96];
        snprintf(id, sizeof id, "dload.%s.given", e->type->prefix);
        CHECK(id, e->type->ac_dload != NULL, "%s '%s' has no ac_dload", e->type->name, e->name);
        if (!e->type->ac_dload) continue;
        for (int q = 0; q < 3; q++) {
            double w = 2 * M_PI * v->sweep.f[q], h = 1e-6 * w;
            load(e, &st, w + h, q, ap, bp, nnz, n, 0);
            load(e, &st, w - h, q, am, bm, nnz, n, 0);
            load(e, &st, w, q, ad, bd, nnz, n, 1);
            double worst = 0, scale = 0, amax = 0;
            for (int j = 0; j < nnz; j++) amax = fmax(amax, cabs(ap[j]));
            for (int j = 0; j < nnz; j++) scale = fmax(scale, cabs(ad[j]));
            for (int j = 0; j < n; j++) scale = fmax(scale, cabs(bd[j]));
            for (int j = 0; j < nnz; j++) worst = fmax(worst, cabs((ap[j] - am[j]) / (2 * h) - ad[j]));
            for (int j = 0; j < n; j++) worst = fmax(worst, cabs((bp[j] - bm[j]) / (2 * h) - bd[j]));
            snprintf(id, sizeof id, "dload.%s.%s.%g", e->type->prefix, e->name, v->sweep.f[q]);
            /* the difference's own error: h^2/6 of the third derivative, and roundoff eps |A| / h */
            CHECK(id, worst <= 1e-7 * scale + 1e-12 + 64 * 2.2e-16 * amax / h, "dA/dw off by %.3g (largest entry %.3g)",
                  worst, scale);
        }
        int t0 = 0;
        for (int j = 0; j < ntypes; j++) t0 |= seen[j] == (int)(intptr_t)e->type;
        if (!t0 && ntypes < 64) seen[ntypes++] = (int)(intptr_t)e->type;
    }
    /* every registered type that stamps (YFRD only senses) but the FEA
     * tables (and YTABLE, whose table is its sweep's:
     * tests/physics/groupdelay.py) is in the deck */
    for (int i = 0; el_types[i]; i++) {
        const ms_elem_type *ty = el_types[i];
        int in = 0;
        for (int j = 0; j < dsn->elems.n; j++) in |= v->el[j].type == ty;
        char id[96];
        snprintf(id, sizeof id, "dload.%s.covered", ty->prefix);
        if (ty == &el_zfea || ty == &el_zfea2) CHECK(id, !ty->ac_dload, "an FEA table claims a derivative");
        else if (ty != &el_table && ty->ac_load) CHECK(id, in, "%s is not in the test's deck", ty->name);
    }
    free(ap), free(am), free(ad), free(bp), free(bm), free(bd);
    ms_stamp_release(&st);
    ms_store_free(&store);
    ms_topo_free(&t);
    ms_values_free(&v);
    ms_common_free(&cm);
    ms_design_free(&dsn);
    nl_deck_free(&k);
    ms_diag_free(&d);
    return unit_failures != 0;
}
