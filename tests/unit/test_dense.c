/* The dense refactorization of small systems (core/dense.h) against KLU's
 * on the same matrices and pivot order: random sparse complex systems of 1
 * to MS_DENSE_MAX unknowns (an MNA-like pattern: a full diagonal, a few
 * couplings, some zero diagonals that need KLU's row pivots), values over
 * many decades; the solution to 1e-12 normwise, the pivot ratio (KLU's
 * rcond) to 1e-9 and its near-singular flag (below 1e-14) the same;
 * matrices the pivot order does not serve (a zero row, an exactly
 * singular refactor, a NaN) refused as KLU refuses them; entries whose
 * squares overflow or underflow. Two matrices factored and solved at once
 * (ms_dense_factor2, ms_dense_solve2) give each the bits the one-matrix
 * path gives it (factors, solution, pivot ratio, weakest column), exact
 * zeros in one of the two included (where one lane's step is skipped). */
#include <complex.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <klu.h>
#include "../../core/dense.h"
#include "unit.h"

static uint64_t state = 0x9e3779b97f4a7c15ull;
static uint64_t next(void) { state ^= state << 13; state ^= state >> 7; state ^= state << 17; return state; }
static double uni(void) { return (double)(next() >> 11) / 9007199254740992.0; }

typedef struct { int n, nnz, Ap[MS_DENSE_MAX + 1], Ai[MS_DENSE_MAX * MS_DENSE_MAX]; } pattern;

/* A random pattern: the diagonal but where zdiag of them are left out (a
 * branch row of MNA), symmetric couplings of density dens. */
static void make_pattern(pattern *p, int n, double dens, double zdiag)
{
    static char on[MS_DENSE_MAX][MS_DENSE_MAX];
    memset(on, 0, sizeof on);
    for (int i = 0; i < n; i++) {
        if (uni() >= zdiag) on[i][i] = 1;
        for (int j = 0; j < i; j++)
            if (uni() < dens) on[i][j] = on[j][i] = 1;
        if (i > 0 && !on[i][i]) on[i][i - 1] = on[i - 1][i] = 1;   /* a zero diagonal needs a coupling */
    }
    p->n = n;
    p->nnz = 0;
    for (int j = 0; j < n; j++) {
        p->Ap[j] = p->nnz;
        for (int i = 0; i < n; i++) if (on[i][j]) p->Ai[p->nnz++] = i;
    }
    p->Ap[n] = p->nnz;
}

/* Random values 10^(+-decades) in modulus, random phase. */
static void values(const pattern *p, double *Ax, double decades)
{
    for (int q = 0; q < p->nnz; q++) {
        double m = pow(10, decades * (2 * uni() - 1)), ph = 2 * M_PI * uni();
        Ax[2 * q] = m * cos(ph);
        Ax[2 * q + 1] = m * sin(ph);
    }
}

static void matvec(const pattern *p, const double *Ax, const double complex *x, double complex *y)
{
    for (int i = 0; i < p->n; i++) y[i] = 0;
    for (int j = 0; j < p->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) y[p->Ai[q]] += CMPLX(Ax[2 * q], Ax[2 * q + 1]) * x[j];
}

/* The componentwise backward error of x: max_i |Ax - b|_i / (|A||x| + |b|)_i. */
static double berr(const pattern *p, const double *Ax, const double complex *x, const double complex *b)
{
    double complex res[MS_DENSE_MAX];
    double den[MS_DENSE_MAX], w = 0;
    for (int i = 0; i < p->n; i++) res[i] = -b[i], den[i] = cabs(b[i]);
    for (int j = 0; j < p->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) {
            double complex a = CMPLX(Ax[2 * q], Ax[2 * q + 1]);
            res[p->Ai[q]] += a * x[j];
            den[p->Ai[q]] += cabs(a) * cabs(x[j]);
        }
    for (int i = 0; i < p->n; i++) if (den[i] > 0 && cabs(res[i]) / den[i] > w) w = cabs(res[i]) / den[i];
    return w;
}

static double norm(const double complex *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) if (cabs(x[i]) > m) m = cabs(x[i]);
    return m;
}

int main(void)
{
    klu_common kc;
    klu_defaults(&kc);
    kc.halt_if_singular = 1;
    static double A0[2 * MS_DENSE_MAX * MS_DENSE_MAX], A1[2 * MS_DENSE_MAX * MS_DENSE_MAX], A2[2 * MS_DENSE_MAX * MS_DENSE_MAX];
    long npair = 0, npair_bad = 0, npair_refused = 0;
    double complex b[MS_DENSE_MAX], xk[MS_DENSE_MAX], xd[MS_DENSE_MAX], r[MS_DENSE_MAX];
    pattern p;
    long nsys = 0, nsolve_bad = 0, nrc_bad = 0, nflag_bad = 0, nnear = 0, nrefuse_bad = 0, nberr_bad = 0, nenv_bad = 0, nenv = 0;
    double worst = 0, worst_rc = 0, worst_b = 0;
    char why[256] = "";
    for (int trial = 0; trial < 3000; trial++) {
        int n = 1 + (int)(uni() * MS_DENSE_MAX);
        if (n > MS_DENSE_MAX) n = MS_DENSE_MAX;
        double decades = trial % 3 == 0 ? 0.5 : trial % 3 == 1 ? 4 : 9;
        make_pattern(&p, n, 0.05 + 0.3 * uni(), 0.3 * uni());
        klu_symbolic *sym = klu_analyze(n, p.Ap, p.Ai, &kc);
        if (!sym) { snprintf(why, sizeof why, "klu_analyze failed, n %d", n); nsolve_bad++; continue; }
        /* pivots from a first matrix, as at a segment's first point; the
         * refactorization on a second one of the same pattern, nearby or not */
        values(&p, A0, decades);
        klu_numeric *num = klu_z_factor(p.Ap, p.Ai, A0, sym, &kc);
        if (!num || kc.status != KLU_OK) { if (num) klu_z_free_numeric(&num, &kc); klu_free_symbolic(&sym, &kc); continue; }
        for (int q = 0; q < 2 * p.nnz; q++) A1[q] = trial % 2 ? A0[q] * (1 + 0.1 * (2 * uni() - 1)) : A0[q];
        if (trial % 5 == 4) values(&p, A1, decades);
        int kok = klu_z_refactor(p.Ap, p.Ai, A1, sym, num, &kc) && kc.status == KLU_OK;
        ms_dense d, de;
        ms_dense_init(&d, n, p.Ap, p.Ai, 0);
        ms_dense_order(&d, num->Pnum, sym->Q);
        int dok = ms_dense_factor(&d, A1) == 0;
        /* over each column's whole profile: the same arithmetic on every
         * entry that can be nonzero, so the same bits */
        ms_dense_init(&de, n, p.Ap, p.Ai, 1);
        ms_dense_order(&de, num->Pnum, sym->Q);
        int eok = ms_dense_factor(&de, A1) == 0;
        if (eok != dok || (dok && (memcmp(&d.rcond, &de.rcond, sizeof d.rcond) || d.weakest != de.weakest))) {
            nenv_bad++;
            snprintf(why, sizeof why, "trial %d n %d: envelope %d rcond %.17g, pattern %d rcond %.17g", trial, n, eok,
                     de.rcond, dok, d.rcond);
        }
        nenv += dok && d.cp[n] < de.cp[n];
        if (!kok) {   /* KLU's refactor found a zero pivot: the dense one must refuse or show it near singular */
            if (dok && d.rcond >= 1e-14) { nrefuse_bad++; snprintf(why, sizeof why, "trial %d: KLU refused, dense rcond %g", trial, d.rcond); }
        } else if (dok) {
            nsys++;
            for (int i = 0; i < n; i++) b[i] = CMPLX(2 * uni() - 1, 2 * uni() - 1);
            memcpy(xk, b, sizeof b);
            klu_z_solve(sym, num, n, 1, (double *)xk, &kc);
            memcpy(xd, b, sizeof b);
            ms_dense_solve(&d, xd);
            double complex xe[MS_DENSE_MAX];
            memcpy(xe, b, sizeof b);
            ms_dense_solve(&de, xe);
            if (memcmp(xe, xd, (size_t)n * sizeof *xd)) {
                nenv_bad++;
                snprintf(why, sizeof why, "trial %d n %d: the envelope's solution differs in its bits", trial, n);
            }
            klu_z_rcond(sym, num, &kc);
            for (int i = 0; i < n; i++) r[i] = xd[i] - xk[i];
            double e = norm(r, n) / norm(xk, n);
            double erc = fabs(d.rcond - kc.rcond) / kc.rcond;
            /* the rcond compared where it is a sound figure: a pivot ratio
             * of 1e-8 and less carries the cancellation that made it */
            if (kc.rcond > 1e-8 && erc > worst_rc) worst_rc = erc;
            if (kc.rcond > 1e-8 && erc > 1e-9) { nrc_bad++; snprintf(why, sizeof why, "trial %d n %d: rcond %.17g vs KLU %.17g", trial, n, d.rcond, kc.rcond); }
            /* the near-singular flag the same, but for pivot ratios within
             * two decades of its threshold (rounding moves a ratio that small) */
            int band = kc.rcond > 1e-16 && kc.rcond < 1e-12;
            if ((d.rcond < 1e-14) != (kc.rcond < 1e-14) && !band) nflag_bad++;
            if (kc.rcond < 1e-14) nnear++;
            /* the solver's decision the same: where KLU's solution has a
             * backward error it keeps by a margin (1e-12, its threshold
             * 1e-10), the dense one's is a decade below the threshold
             * (stale pivots that fail KLU fail both: re-pivoted either way) */
            double bd = berr(&p, A1, xd, b), bk = berr(&p, A1, xk, b);
            if (bk <= 1e-12 && bd > 1e-11) { nberr_bad++; snprintf(why, sizeof why, "trial %d n %d: backward error %g vs KLU %g", trial, n, bd, bk); }
            if (bk <= 1e-12 && bk > 0 && bd / bk > worst_b) worst_b = bd / bk;
            /* the same solution to 1e-12 where the values span a decade
             * (well conditioned: two roundings of one order agree that far) */
            if (decades < 1 && kc.rcond > 1e-6) {
                if (e > worst) worst = e;
                if (e > 1e-12) { nsolve_bad++; snprintf(why, sizeof why, "trial %d n %d: |xd - xk| / |xk| = %g (rcond %g)", trial, n, e, kc.rcond); }
            }
        } else if (kc.rcond = 0, klu_z_rcond(sym, num, &kc), kc.rcond > 1e-12) {
            nrefuse_bad++;
            snprintf(why, sizeof why, "trial %d: dense refused a matrix KLU factors with rcond %g", trial, kc.rcond);
        }
        /* a second matrix beside A1, some entries exact zeros (one lane's
         * update or solve step skipped, the other's not), some right-hand
         * sides with zeros in one lane: the pair gives each the one-matrix
         * bits (its random numbers a stream of their own, the checks above
         * left on theirs) */
        uint64_t keep = state;
        state = 0x2545f4914f6cdd1dull ^ (uint64_t)(trial + 1) * 0x9e3779b97f4a7c15ull;
        for (int q = 0; q < 2 * p.nnz; q += 2) {
            double f = 1 + 0.2 * (2 * uni() - 1), z = trial % 4 == 0 && uni() < 0.1 ? 0 : 1;
            A2[q] = A1[q] * f * z;
            A2[q + 1] = A1[q + 1] * f * z;
        }
        {
            double complex b1[MS_DENSE_MAX], b2[MS_DENSE_MAX], x1[MS_DENSE_MAX], x2[MS_DENSE_MAX];
            double complex y1[MS_DENSE_MAX], y2[MS_DENSE_MAX];
            for (int i = 0; i < n; i++) {
                b1[i] = CMPLX(2 * uni() - 1, 2 * uni() - 1);
                b2[i] = uni() < 0.3 ? 0 : CMPLX(2 * uni() - 1, 2 * uni() - 1);
            }
            int ok1 = ms_dense_factor(&d, A1) == 0;
            double rc1 = d.rcond;
            int wk1 = d.weakest;
            memcpy(y1, b1, sizeof b1);
            if (ok1) ms_dense_solve(&d, y1);
            int ok2 = ms_dense_factor(&d, A2) == 0;
            double rc2 = d.rcond;
            int wk2 = d.weakest;
            memcpy(y2, b2, sizeof b2);
            if (ok2) ms_dense_solve(&d, y2);
            if (ms_dense_factor2(&d, A1, A2) == 0) {
                npair++;
                memcpy(x1, b1, sizeof b1);
                memcpy(x2, b2, sizeof b2);
                ms_dense_solve2(&d, x1, x2);
                int bad = !ok1 || !ok2 || memcmp(x1, y1, (size_t)n * sizeof *x1) || memcmp(x2, y2, (size_t)n * sizeof *x2) ||
                          memcmp(&d.rcond2[0], &rc1, sizeof rc1) || memcmp(&d.rcond2[1], &rc2, sizeof rc2) ||
                          d.weakest2[0] != wk1 || d.weakest2[1] != wk2;
                for (int l = 0; l < 2 && !bad; l++) {   /* each lane's factors as the one point's */
                    double complex xl[MS_DENSE_MAX];
                    memcpy(xl, l ? b2 : b1, sizeof b1);
                    ms_dense_lane(&d, l, 1);
                    ms_dense_solve(&d, xl);
                    bad = memcmp(xl, l ? y2 : y1, (size_t)n * sizeof *xl) || d.rcond != (l ? rc2 : rc1);
                }
                if (bad) {
                    npair_bad++;
                    snprintf(why, sizeof why, "trial %d n %d: the pair's bits differ from one at a time (ok %d %d)", trial, n,
                             ok1, ok2);
                }
            } else if (ok1 && ok2)
                npair_refused++;   /* both factor alone: only a square out of range refuses them as a pair */
        }
        state = keep;
        ms_dense_free(&d);
        ms_dense_free(&de);
        klu_z_free_numeric(&num, &kc);
        klu_free_symbolic(&sym, &kc);
    }
    CHECK("dense-1", nsys > 2000, "only %ld systems solved", nsys);
    CHECK("dense-2", nsolve_bad == 0, "%ld solutions off KLU's by more than 1e-12 (worst %g): %s", nsolve_bad, worst, why);
    CHECK("dense-3", nrc_bad == 0, "%ld pivot ratios off KLU's by more than 1e-9 (worst %g): %s", nrc_bad, worst_rc, why);
    CHECK("dense-4", nflag_bad == 0, "%ld near-singular flags differ from KLU's", nflag_bad);
    CHECK("dense-5", nrefuse_bad == 0, "%s", why);
    CHECK("dense-13", nberr_bad == 0, "%ld backward errors worse than KLU's: %s", nberr_bad, why);
    CHECK("dense-14", nenv_bad == 0, "%ld factorizations differ between the profile and the pattern: %s", nenv_bad, why);
    CHECK("dense-15", nenv > 1000, "only %ld systems whose pattern is smaller than their profile", nenv);
    CHECK("dense-16", npair > 1500 && npair_bad == 0, "%ld of %ld pairs differ from one at a time: %s", npair_bad, npair, why);
    CHECK("dense-17", npair_refused < npair / 10, "%ld pairs refused whose matrices factor alone", npair_refused);
    printf("# %ld systems, worst solution difference %.3g (values in a decade), worst rcond difference %.3g, "
           "worst backward error %.3g times KLU's, %ld near singular, %ld pairs\n", nsys, worst, worst_rc, worst_b, nnear, npair);

    /* a 3 x 3 system of known solution, its pivot order the identity */
    {
        pattern q = {3, 9, {0, 3, 6, 9}, {0, 1, 2, 0, 1, 2, 0, 1, 2}};
        double complex M[3][3] = {{4, 1 + 1 * I, 0}, {1 - 1 * I, 3, 2 * I}, {0, -2 * I, 5}}, xs[3] = {1, 2 * I, -1 + 1 * I};
        double Ax[18];
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < 3; i++) { Ax[2 * (3 * j + i)] = creal(M[i][j]); Ax[2 * (3 * j + i) + 1] = cimag(M[i][j]); }
        matvec(&q, Ax, xs, b);
        ms_dense d;
        ms_dense_init(&d, 3, q.Ap, q.Ai, 0);
        CHECK("dense-6", ms_dense_factor(&d, Ax) == 0, "factor refused");
        ms_dense_solve(&d, b);
        for (int i = 0; i < 3; i++) r[i] = b[i] - xs[i];
        CHECK("dense-7", norm(r, 3) < 1e-15, "solution off by %g", norm(r, 3));
        /* a zero row; a zero pivot in this order (M(0,0) = 0); a NaN */
        double Z[18];
        memcpy(Z, Ax, sizeof Z);
        Z[2 * 1] = Z[2 * 1 + 1] = Z[2 * 4] = Z[2 * 4 + 1] = Z[2 * 7] = Z[2 * 7 + 1] = 0;   /* row 1 */
        CHECK("dense-8", ms_dense_factor(&d, Z) == -1, "a zero row factored");
        memcpy(Z, Ax, sizeof Z);
        Z[0] = Z[1] = 0;
        CHECK("dense-9", ms_dense_factor(&d, Z) == -1, "a zero pivot factored");
        memcpy(Z, Ax, sizeof Z);
        Z[0] = NAN;
        CHECK("dense-10", ms_dense_factor(&d, Z) == -1, "a NaN pivot factored");
        /* the same system times 1e200 and 1e-200 (squares out of range):
         * the same solution over the factor, the same pivot ratio */
        double rc = (ms_dense_factor(&d, Ax), d.rcond);
        for (int s = 0; s < 2; s++) {
            double f = s ? 1e-200 : 1e200;
            for (int k = 0; k < 18; k++) Z[k] = Ax[k] * f;
            matvec(&q, Ax, xs, b);
            for (int i = 0; i < 3; i++) b[i] *= f;
            int ok = ms_dense_factor(&d, Z) == 0;
            ms_dense_solve(&d, b);
            for (int i = 0; i < 3; i++) r[i] = b[i] - xs[i];
            CHECK(s ? "dense-12" : "dense-11", ok && norm(r, 3) < 1e-14 && close_rel(d.rcond, rc, 1e-14),
                  "scaled by %g: ok %d, solution off by %g, rcond %.17g vs %.17g", f, ok, norm(r, 3), d.rcond, rc);
            /* as a pair, beside the unscaled one: refused (the one-matrix path's scaled arithmetic decides) */
            CHECK(s ? "dense-19" : "dense-18", ms_dense_factor2(&d, Ax, Z) == -1 && ms_dense_factor2(&d, Z, Ax) == -1,
                  "a pair with squares out of range factored");
        }
        memcpy(Z, Ax, sizeof Z);
        Z[0] = NAN;
        CHECK("dense-20", ms_dense_factor2(&d, Ax, Z) == -1 && ms_dense_factor2(&d, Z, Ax) == -1, "a pair with a NaN pivot factored");
        memcpy(Z, Ax, sizeof Z);
        Z[2 * 1] = Z[2 * 1 + 1] = Z[2 * 4] = Z[2 * 4 + 1] = Z[2 * 7] = Z[2 * 7 + 1] = 0;
        CHECK("dense-21", ms_dense_factor2(&d, Ax, Z) == -1, "a pair with a zero row factored");
        ms_dense_free(&d);
    }
    return unit_failures != 0;
}
