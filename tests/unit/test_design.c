/* The lifecycle of a design (parse once, elaborate once, evaluate and
 * solve many times): one topology serves several variants, each variant's
 * numbers equal a design built with its values written in, overrides
 * (numbers and expressions) reach every value that reads them, elements
 * may refer to elements written after them, and evaluations share nothing. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>
#include "../../core/common.h"
#include "../../core/solve.h"
#include "../../core/store.h"
#include "../../elab/elab.h"
#include "unit.h"

typedef struct loaded { ms_diag d; nl_deck *k; ms_design *dsn; } loaded;

static loaded *load(const char *text)
{
    loaded *L = calloc(1, sizeof *L);
    ms_diag_init(&L->d);
    L->d.out = fopen("/dev/null", "w");
    L->k = nl_deck_load_string("unit.cir", text, &L->d);
    L->dsn = ms_elab(L->k, 0, NULL, &L->d);
    return L;
}

static void unload(loaded *L)
{
    ms_design_free(&L->dsn);
    nl_deck_free(&L->k);
    fclose(L->d.out);
    ms_diag_free(&L->d);
    free(L);
}

/* Solve one variant over t; the complex value of printed columns (c, c+1) at point k. */
static double complex solve(loaded *L, const ms_topo *t, const ms_override *ov, int nov, int k, int c, int *ok)
{
    ms_common cm;
    ms_common_init(&cm, &L->d);
    ms_values *v = ms_design_eval(L->dsn, ov, nov, &cm);
    ms_result r = {0};
    double complex z = NAN;
    *ok = !v->nerr && !ms_values_prepare(v, &cm, NULL) && !ms_ac_solve(t, v, &r, 0, &cm) && !r.nfail;
    if (*ok) z = r.val[(size_t)k * r.ncols + c] + I * r.val[(size_t)k * r.ncols + c + 1];
    ms_result_free(&r);
    ms_values_free(&v);
    ms_common_free(&cm);
    return z;
}

int main(void)
{
    /* K and F written before the inductors and the source they refer to:
     * every branch is numbered before any element reserves its slots */
    {
        loaded *a = load("k first\nK1 L1 L2 0.5\nF1 0 3 V2 2\nV1 1 0 AC 1\nL1 1 0 1m\nL2 2 0 1m\nR2 2 0 10\n"
                         "V2 5 0 AC 1\nR5 5 4 1\nR6 4 0 1\nV3 4 6 0\nR3 6 0 1\nR4 3 0 1\n.ac list 1k\n.print ac v(2) v(3)\n.end\n");
        loaded *b = load("k last\nV1 1 0 AC 1\nL1 1 0 1m\nL2 2 0 1m\nR2 2 0 10\n"
                         "V2 5 0 AC 1\nR5 5 4 1\nR6 4 0 1\nV3 4 6 0\nR3 6 0 1\nR4 3 0 1\nK1 L1 L2 0.5\nF1 0 3 V2 2\n.ac list 1k\n.print ac v(2) v(3)\n.end\n");
        ms_common cm;
        ms_common_init(&cm, &a->d);
        ms_topo *ta = ms_topo_build(a->dsn, &cm), *tb = ms_topo_build(b->dsn, &cm);
        int oka = 0, okb = 0;
        CHECK("order.topo", ta && tb, "topology failed");
        if (ta && tb) {
            double complex va = solve(a, ta, NULL, 0, 0, 0, &oka), vb = solve(b, tb, NULL, 0, 0, 0, &okb);
            double complex fa = solve(a, ta, NULL, 0, 0, 2, &oka), fb = solve(b, tb, NULL, 0, 0, 2, &okb);
            /* v(2) of the coupled inductors: k L2 / L1 sqrt(...) in the ideal limit; here both orders must agree */
            CHECK("order.k", oka && okb && cabs(va - vb) <= 1e-14 * cabs(vb) && cabs(vb) > 0.1,
                  "K first: %g%+gj, K last: %g%+gj", creal(va), cimag(va), creal(vb), cimag(vb));
            CHECK("order.f", oka && okb && cabs(fa - fb) <= 1e-14 * cabs(fb) && cabs(fb) > 0,
                  "F first: %g%+gj, F last: %g%+gj", creal(fa), cimag(fa), creal(fb), cimag(fb));
        }
        ms_topo_free(&ta);
        ms_topo_free(&tb);
        ms_common_free(&cm);
        unload(a);
        unload(b);
    }
    /* one topology, three variants by override, each equal to the deck
     * with the value written in; the second solve of a variant equals the first */
    {
        const char *deck = "rc\n.param r=1k c=1u rr={2*r}\nV1 1 0 AC 1\nR1 1 2 {r}\nC1 2 0 {c}\nR2 2 0 {rr}\n"
                           ".ac list 50 159 2k\n.print ac v(2)\n.end\n";
        loaded *L = load(deck);
        ms_common cm;
        ms_common_init(&cm, &L->d);
        ms_topo *t = ms_topo_build(L->dsn, &cm);
        int slot_r = ms_scope_find_local(L->dsn->global, "r"), ok = 0, ok2 = 0;
        CHECK("topo.one", t && slot_r >= 0, "topology or slot missing");
        const double rs[] = {470, 1000, 3300};
        for (int i = 0; t && i < 3; i++) {
            ms_override ov = {slot_r, NULL, rs[i]};
            double complex z = solve(L, t, &ov, 1, 1, 0, &ok), z2 = solve(L, t, &ov, 1, 1, 0, &ok2);
            /* the same deck with r written in */
            char text[512];
            snprintf(text, sizeof text, "rc\n.param r=%.17g c=1u rr={2*r}\nV1 1 0 AC 1\nR1 1 2 {r}\nC1 2 0 {c}\nR2 2 0 {rr}\n"
                     ".ac list 50 159 2k\n.print ac v(2)\n.end\n", rs[i]);
            loaded *W = load(text);
            ms_topo *tw = ms_topo_build(W->dsn, &cm);
            int okw = 0;
            double complex zw = tw ? solve(W, tw, NULL, 0, 1, 0, &okw) : NAN;
            /* closed form: divider R1 against C1 || 2 R1 */
            double w = 2 * M_PI * 159, r = rs[i];
            double complex zp = 1.0 / (I * w * 1e-6 + 1.0 / (2 * r)), want = zp / (r + zp);
            char id[32];
            snprintf(id, sizeof id, "override.%d", i + 1);
            CHECK(id, ok && ok2 && okw && z == z2 && z == zw && cabs(z - want) <= 1e-12 * cabs(want),
                  "r=%g: %.17g%+.17gj, again %.17g, written in %.17g, closed form %.17g", r, creal(z), cimag(z),
                  creal(z2), creal(zw), creal(want));
            ms_topo_free(&tw);
            unload(W);
        }
        /* an override by an expression of the other parameters */
        const ms_expr *e = nl_parse_expr_string(L->dsn->arena, &L->d, "c*1e9", (ms_loc){0});
        ms_override ov = {slot_r, e, 0};
        ms_values *v = ms_design_eval(L->dsn, &ov, 1, &cm);
        CHECK("override.expr", !v->nerr && v->el[1].p[0] == 1000 && v->el[3].p[0] == 2000,
              "R1 = %g, R2 = %g", v->el[1].p[0], v->el[3].p[0]);
        ms_values_free(&v);
        /* evaluations share nothing: a variant freed leaves the next one whole */
        ms_override a1 = {slot_r, NULL, 10}, a2 = {slot_r, NULL, 20};
        ms_values *v1 = ms_design_eval(L->dsn, &a1, 1, &cm), *v2 = ms_design_eval(L->dsn, &a2, 1, &cm);
        double r1 = v1->el[1].p[0];
        ms_values_free(&v1);
        CHECK("eval.separate", r1 == 10 && v2->el[1].p[0] == 20 && v2->el[3].p[0] == 40, "%g %g %g", r1, v2->el[1].p[0],
              v2->el[3].p[0]);
        ms_values_free(&v2);
        ms_topo_free(&t);
        ms_common_free(&cm);
        unload(L);
    }
    /* the run's store: objects found by class and key; a class with a
     * capacity drops its least recently used */
    {
        ms_store *s = ms_store_new();
        int *a = malloc(sizeof *a), *b = malloc(sizeof *b), *c = malloc(sizeof *c);
        ms_store_put(s, 1, 100, a, free, 2);
        ms_store_put(s, 1, 200, b, free, 2);
        CHECK("store.get", ms_store_get(s, 1, 100) == a && ms_store_get(s, 2, 100) == NULL, "lookup by class and key");
        ms_store_put(s, 1, 300, c, free, 2);   /* 200 is the least recently used: dropped */
        CHECK("store.lru", ms_store_get(s, 1, 200) == NULL && ms_store_get(s, 1, 100) == a && ms_store_get(s, 1, 300) == c,
              "least recently used not dropped");
        ms_store_free(&s);
    }
    return unit_failures != 0;
}
