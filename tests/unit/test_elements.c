/* Element stamps against closed forms, through the whole pipeline
 * (deck string -> circuit -> KLU sweep -> printed quantities). */
#include <complex.h>
#include <string.h>
#include <stdlib.h>
#include "../../core/common.h"
#include "../../core/solve.h"
#include "../../core/store.h"
#include "../../elab/elab.h"
#include "unit.h"

/* One deck through the whole lifecycle: parse, elaborate, evaluate, build
 * the topology, prepare, solve. */
typedef struct run { ms_diag *d; nl_deck *k; ms_design *dsn; ms_values *v; ms_topo *t; ms_result r; int ok; } run;

static run simulate(const char *deck)
{
    run s = {0};
    s.d = calloc(1, sizeof *s.d);
    ms_diag_init(s.d);
    s.k = nl_deck_load_string("unit.cir", deck, s.d);
    s.dsn = ms_elab(s.k, 0, NULL, s.d);
    if (s.d->nerr) return s;
    ms_common cm;
    ms_common_init(&cm, s.d);
    ms_store *store = ms_store_new();
    s.v = ms_design_eval(s.dsn, NULL, 0, &cm);
    s.t = ms_topo_build(s.dsn, &cm);
    s.ok = !s.v->nerr && s.t && !ms_values_prepare(s.v, &cm, store) && !ms_ac_solve(s.t, s.v, &s.r, 0, &cm) && !s.r.nfail;
    ms_store_free(&store);
    ms_common_free(&cm);
    return s;
}

static void done(run *s)
{
    ms_result_free(&s->r);
    ms_topo_free(&s->t);
    ms_values_free(&s->v);
    ms_design_free(&s->dsn);
    nl_deck_free(&s->k);
    ms_diag_free(s->d);
    free(s->d);
}

/* Complex value printed as two columns (vr, vi) starting at col. */
static double complex at(const run *s, int pt, int col)
{
    const double *row = s->r.val + (size_t)pt * (size_t)s->r.ncols;
    return row[col] + I * row[col + 1];
}

int main(void)
{
    /* Gyrator: a load R on port s is seen from port p as r^2/R; a C as an
     * inductance r^2 C. The source current gives Z = 1/(-i(V)). */
    {
        run s = simulate("gyr\nV1 1 0 AC 1\nYGYRATOR g1 1 0 2 0 r=5\nR1 2 0 20\n.ac list 100\n.print ac i(v1) v(2)\n.end\n");
        CHECK("gyrator.ok", s.ok, "simulation failed");
        if (s.ok) {
            double complex z = -1.0 / at(&s, 0, 0);
            CHECK_CLOSE("gyrator.r.re", creal(z), 25.0 / 20.0, 1e-12);
            CHECK("gyrator.r.im", fabs(cimag(z)) < 1e-12, "imag %g", cimag(z));
            /* v_s = r i_p, i_p = -i(V1)... with i into p+ equal to -i(v1) */
            double complex ip = -at(&s, 0, 0);
            CHECK_CLOSE("gyrator.vs", creal(at(&s, 0, 2)), creal(5.0 * ip), 1e-12);
        }
        done(&s);
        s = simulate("gyr\nV1 1 0 AC 1\nYGYRATOR g1 1 0 2 0 r=3\nC1 2 0 1m\n.ac list 50 500\n.print ac i(v1)\n.end\n");
        CHECK("gyrator.c.ok", s.ok, "simulation failed");
        for (int k = 0; s.ok && k < 2; k++) {
            double w = 2 * M_PI * (k ? 500 : 50);
            double complex z = -1.0 / at(&s, k, 0);
            CHECK_CLOSE(k ? "gyrator.c.hi" : "gyrator.c.lo", cimag(z), w * 9.0 * 1e-3, 1e-12);
        }
        done(&s);
    }
    /* Transformer n:1: a load Z on s is seen as n^2 Z; v_p = n v_s; the
     * current out of s+ is n times the current into p+. */
    {
        run s = simulate("xfmr\nV1 1 0 AC 2\nYTRANSFORMER t1 1 0 2 0 n=4\nR1 2 0 3\nL1 2 0 10m\n"
                         ".ac list 100\n.print ac i(v1) v(2) i(r1)\n.end\n");
        CHECK("xfmr.ok", s.ok, "simulation failed");
        if (s.ok) {
            double w = 2 * M_PI * 100;
            double complex zl = 1.0 / (1.0 / 3.0 + 1.0 / (I * w * 10e-3));
            double complex zin = 2.0 / -at(&s, 0, 0);
            CHECK_CLOSE("xfmr.zin.re", creal(zin), creal(16.0 * zl), 1e-12);
            CHECK_CLOSE("xfmr.zin.im", cimag(zin), cimag(16.0 * zl), 1e-12);
            CHECK_CLOSE("xfmr.vs", creal(at(&s, 0, 2)), 0.5, 1e-12);
            double complex is = at(&s, 0, 2) / zl, ip = -at(&s, 0, 0);
            CHECK_CLOSE("xfmr.is", cabs(is), 4.0 * cabs(ip), 1e-12);
            CHECK_CLOSE("xfmr.ir1", creal(at(&s, 0, 4)), 0.5 / 3.0, 1e-12);
        }
        done(&s);
    }
    /* Series RLC: |I| peaks at 1/(2 pi sqrt(LC)) with |I| = V/R. */
    {
        double L = 1e-3, C = 1e-6, f0 = 1.0 / (2 * M_PI * sqrt(L * C));
        char deck[512];
        snprintf(deck, sizeof deck, "rlc\nV1 1 0 AC 1\nR1 1 2 10\nL1 2 3 1m\nC1 3 0 1u\n.ac list %.17g %.17g\n"
                 ".print ac im(v1) vp(3)\n.end\n", f0, 2 * f0);
        run s = simulate(deck);
        CHECK("rlc.ok", s.ok, "simulation failed");
        if (s.ok) {
            CHECK_CLOSE("rlc.peak", s.r.val[0], 0.1, 1e-12);
            CHECK_CLOSE("rlc.phase", s.r.val[1], -M_PI / 2, 1e-12);
            double w = 2 * M_PI * 2 * f0, x = w * L - 1 / (w * C);
            CHECK_CLOSE("rlc.off", s.r.val[s.r.ncols], 1 / sqrt(100 + x * x), 1e-12);
        }
        done(&s);
    }
    /* K with k=1 and L2 = n^2 L1 is an ideal transformer in the limit of
     * large reactance: v2/v1 = sqrt(L2/L1) (dots at first nodes). */
    {
        run s = simulate("k\nV1 1 0 AC 1\nL1 1 0 1\nL2 2 0 4\nK1 L1 L2 1\nR2 2 0 1e3\n.ac list 1e6\n.print ac v(2)\n.end\n");
        CHECK("mutual.ok", s.ok, "simulation failed");
        if (s.ok) CHECK_CLOSE("mutual.ratio", creal(at(&s, 0, 0)), 2.0, 1e-9);
        done(&s);
    }
    /* Controlled sources: E, G, F, H against their defining equations. */
    {
        run s = simulate("ctl\nV1 1 0 AC 1\nR1 1 0 1k\nE1 2 0 1 0 3\nR2 2 0 1\nG1 0 3 1 0 2m\nR3 3 0 1k\n"
                         "V2 4 0 AC 0.5\nVs 4 5 0\nR5 5 0 100\nF1 0 6 Vs 10\nR6 6 0 1\nH1 7 0 Vs 200\nR7 7 0 1\n"
                         ".ac list 10\n.print ac vr(2) vr(3) vr(6) vr(7)\n.end\n");
        CHECK("ctl.ok", s.ok, "simulation failed");
        if (s.ok) {
            CHECK_CLOSE("vcvs", s.r.val[0], 3.0, 1e-14);
            CHECK_CLOSE("vccs", s.r.val[1], 2.0, 1e-14);
            CHECK_CLOSE("cccs", s.r.val[2], 10 * 0.005, 1e-14);
            CHECK_CLOSE("ccvs", s.r.val[3], 200 * 0.005, 1e-14);
        }
        done(&s);
    }
    /* AC phase in degrees, current source direction (n+ -> n- inside). */
    {
        run s = simulate("src\nV1 1 0 AC 2 90\nR1 1 0 1\nI1 0 2 AC 1m 180\nR2 2 0 1k\n.ac list 1\n.print ac v(1) v(2)\n.end\n");
        CHECK("src.ok", s.ok, "simulation failed");
        if (s.ok) {
            CHECK_CLOSE("src.vphase", cimag(at(&s, 0, 0)), 2.0, 1e-14);
            CHECK_CLOSE("src.iphase", creal(at(&s, 0, 2)), -1.0, 1e-12);
        }
        done(&s);
    }
    return unit_failures != 0;
}
