#include "mor.h"
#include <complex.h>
#include <math.h>
#include <string.h>
#include "../util/lapack.h"
#include "../util/numlib.h"
#include "../util/xalloc.h"
#include "common.h"
#include "solve_int.h"


#define MOR_MIN_N 2000           /* auto: unknowns from which a basis pays for its factorizations */
#define MOR_MIN_PTS (2 * MS_AC_SEGMENT)  /* auto: and points */
#define MOR_MIN_FILL 4.0         /* auto: and entries of L and U per entry of A */
#define MOR_CAP 48               /* real basis vectors of a segment at most */
#define MOR_MOMENTS 8            /* derivative vectors at a segment's expansion point */
#define MOR_GREEDY 3             /* and at a point solved directly */
#define MOR_REFINE 2             /* refinement steps with the segment's factorization per try */
#define MOR_ENRICH 2             /* residual corrections a point may add before it is solved directly */
#define MOR_DROP 1e-10           /* a vector whose part outside the basis is below this share of it adds nothing */
#define MOR_ESIG 1e-14           /* an entry of A(s) - A0 - omega A1 above this share of its terms is not affine */

struct ms_mor {
    int n, nnz, m;
    int affine;                  /* A(s) = A0 + omega A1 known at the expansion point (every element gave dA) */
    klu_numeric *fe;             /* the factorization at the segment's expansion point */
    double *V;                   /* n x MOR_CAP, column-major */
    double complex *A0, *A1;     /* nnz */
    double complex *P0, *P1;     /* MOR_CAP x MOR_CAP, column-major: V^T A0 V, V^T A1 V */
    double complex *M, *y;       /* the reduced system, m x m, and its right-hand side */
    int *ipiv, *col, *eq;        /* zgesv's pivots; per entry of A its column; the entries off the affine split */
    double complex *u, *z;       /* n */
    double *vr;                  /* n */
};

static double cabs1(double complex a) { return fabs(creal(a)) + fabs(cimag(a)); }

static struct ms_mor *mor_get(const ms_topo *t, ms_ac_work *w)
{
    if (w->mor) return w->mor;
    struct ms_mor *mo = ms_xcalloc(1, sizeof *mo);
    const ms_pattern *p = &t->pat;
    size_t n = (size_t)(t->n ? t->n : 1), nnz = (size_t)(p->nnz ? p->nnz : 1), c2 = (size_t)MOR_CAP * MOR_CAP;
    mo->n = t->n;
    mo->nnz = p->nnz;
#define ARRAY(a, count) (mo->a = ms_xmalloc((count) * sizeof *mo->a))   /* count of a's elements */
    ARRAY(V, n * MOR_CAP);
    ARRAY(A0, nnz), ARRAY(A1, nnz), ARRAY(col, nnz), ARRAY(eq, nnz);
    ARRAY(P0, c2), ARRAY(P1, c2), ARRAY(M, c2);
    ARRAY(y, MOR_CAP), ARRAY(ipiv, MOR_CAP);
    ARRAY(u, n), ARRAY(z, n), ARRAY(vr, n);
#undef ARRAY
    for (int j = 0; j < t->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) mo->col[q] = j;
    w->mor = mo;
    return mo;
}

void ms_mor_free(struct ms_mor **mo)
{
    if (!mo || !*mo) return;
    struct ms_mor *m = *mo;
    ms_free(m->V); ms_free(m->A0); ms_free(m->A1); ms_free(m->P0); ms_free(m->P1); ms_free(m->M); ms_free(m->y);
    ms_free(m->ipiv); ms_free(m->col); ms_free(m->eq); ms_free(m->u); ms_free(m->z); ms_free(m->vr);
    ms_free(m);
    *mo = NULL;
}

int ms_mor_chosen(const ms_topo *t, const ms_values *v)
{
    if (v->d->ngd && !v->impulse) return 0;
    if (v->d->acsolver == MS_ACSOLVER_MOR) return 1;
    /* auto: where a factorization is dear, its fill in L and U (KLU's
     * estimate) several times the matrix's entries: a 2D grid, not a ladder */
    return v->d->acsolver == MS_ACSOLVER_AUTO && t->n >= MOR_MIN_N && v->sweep.n >= MOR_MIN_PTS &&
           t->sym->lnz + t->sym->unz >= MOR_MIN_FILL * t->pat.nnz;
}

static double complex dot(const double *a, const double complex *b, int n)
{
    double sr = 0, si = 0;
    for (int i = 0; i < n; i++) sr += a[i] * creal(b[i]), si += a[i] * cimag(b[i]);
    double complex z;   /* re, im as C11 lays them out (clang has no CMPLX) */
    ((double *)&z)[0] = sr;
    ((double *)&z)[1] = si;
    return z;
}

/* y = A x and y = A^T x for a real x */
static void spmv(const ms_pattern *p, const double complex *A, const double *x, double complex *y)
{
    memset(y, 0, (size_t)p->n * sizeof *y);
    for (int j = 0; j < p->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) y[p->Ai[q]] += A[q] * x[j];
}

static void spmv_t(const ms_pattern *p, const double complex *A, const double *x, double complex *y)
{
    for (int j = 0; j < p->n; j++) {
        double complex s = 0;
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) s += A[q] * x[p->Ai[q]];
        y[j] = s;
    }
}

/* mo->vr, orthogonalized against the basis (twice: classical Gram-Schmidt
 * loses orthogonality once), joins it unless it lies in it; the projected
 * affine parts grow by its row and column. */
static void add_real(struct ms_mor *mo, const ms_pattern *p, ms_stats *sa)
{
    int n = mo->n, m = mo->m;
    double *x = mo->vr;
    if (m == MOR_CAP) return;
    double n0 = 0;
    for (int i = 0; i < n; i++) n0 += x[i] * x[i];
    if (!(n0 > 0) || !isfinite(n0)) return;
    for (int pass = 0; pass < 2; pass++)
        for (int a = 0; a < m; a++) {
            const double *va = mo->V + (size_t)a * n;
            double c = 0;
            for (int i = 0; i < n; i++) c += va[i] * x[i];
            for (int i = 0; i < n; i++) x[i] -= c * va[i];
        }
    double n1 = 0;
    for (int i = 0; i < n; i++) n1 += x[i] * x[i];
    if (!(n1 > MOR_DROP * MOR_DROP * n0)) return;
    double s = 1 / sqrt(n1), *vm = mo->V + (size_t)m * n;
    for (int i = 0; i < n; i++) vm[i] = x[i] * s;
    if (mo->affine) {
        double complex *P[2] = {mo->P0, mo->P1}, *A[2] = {mo->A0, mo->A1};
        for (int h = 0; h < 2; h++) {
            spmv(p, A[h], vm, mo->u);        /* column m: V^T (A vm) */
            for (int a = 0; a <= m; a++) P[h][a + (size_t)m * MOR_CAP] = dot(mo->V + (size_t)a * n, mo->u, n);
            spmv_t(p, A[h], vm, mo->u);      /* row m: (A^T vm)^T V */
            for (int a = 0; a < m; a++) P[h][m + (size_t)a * MOR_CAP] = dot(mo->V + (size_t)a * n, mo->u, n);
        }
    }
    mo->m++;
    sa->mor_vectors++;
}

static void add_complex(struct ms_mor *mo, const ms_pattern *p, const double complex *x, ms_stats *sa)
{
    for (int part = 0; part < 2; part++) {
        for (int i = 0; i < mo->n; i++) mo->vr[i] = part ? cimag(x[i]) : creal(x[i]);
        add_real(mo, p, sa);
    }
}

/* Point k, loaded in w->st, factored afresh and solved into w->x (*berr,
 * *row its backward error); its solution and nmom derivative vectors
 * (A^-1 (db - dA x), then A^-1 dA of the last) join the basis. first: the
 * segment's expansion point, which sets the affine split A0 + omega A1.
 * The factorization, NULL if the matrix is singular. */
static klu_numeric *expand(struct ms_mor *mo, const ms_topo *t, const ms_values *v, int k, ms_ac_work *w, int first,
                           double *berr, int *row)
{
    const ms_pattern *p = &t->pat;
    ms_stats *sa = &w->st_;
    double omega = 2 * M_PI * v->sweep.f[k];
    klu_numeric *num = ms_ac_factor(p, (double *)w->st.Ax, t->sym, &w->kc);
    sa->factor++;
    if (!num) return NULL;
    memcpy(w->x, w->st.b, (size_t)t->n * sizeof *w->x);
    if (!ms_ac_ksolve(t, num, w->x, &w->kc)) { klu_z_free_numeric(&num, &w->kc); return NULL; }
    *berr = ms_ac_berr(p, (const double *)w->st.Ax, (const double *)w->x, (const double *)w->st.b, (double *)w->r,
                       w->den, row);
    int which, dA = !ms_ac_dload(v, &w->dst, omega, k, &which);
    if (first) {
        mo->m = 0;
        mo->affine = dA;
        if (dA)
            for (int q = 0; q < p->nnz; q++) {
                mo->A1[q] = w->dst.Ax[q];
                mo->A0[q] = w->st.Ax[q] - omega * w->dst.Ax[q];
            }
    }
    add_complex(mo, p, w->x, sa);
    /* the first: dx/domega; then rational Arnoldi: A^-1 dA of the newest basis vector */
    double complex *u = w->dx;
    for (int j = 0; dA && j < (first ? MOR_MOMENTS : MOR_GREEDY); j++) {
        int m0 = mo->m;
        if (j == 0) {
            memcpy(u, w->dst.b, (size_t)t->n * sizeof *u);
            for (int jj = 0; jj < t->n; jj++)
                for (int q = p->Ap[jj]; q < p->Ap[jj + 1]; q++) u[p->Ai[q]] -= w->dst.Ax[q] * w->x[jj];
        } else {
            if (m0 == 0) break;
            spmv(p, w->dst.Ax, mo->V + (size_t)(m0 - 1) * t->n, u);
        }
        if (!ms_ac_ksolve(t, num, u, &w->kc)) break;
        add_complex(mo, p, u, sa);
        if (mo->m == m0) break;
    }
    return num;
}

/* The projected solution of the point loaded in w->st, into w->x; -1 if
 * the reduced system is empty or singular. */
static int reduced(struct ms_mor *mo, const ms_pattern *p, double omega, ms_ac_work *w)
{
    int n = mo->n, m = mo->m, ne = 0;
    const double complex *A = w->st.Ax, *b = w->st.b;
    double complex *M = mo->M;
    if (m == 0) return -1;
    int generic = !mo->affine;
    if (mo->affine) {
        /* A(s) = A0 + omega A1 + E: E's entries (those of elements not
         * affine in omega) go in as outer products unless they are many */
        for (int q = 0; q < p->nnz; q++) {
            double complex e = A[q] - mo->A0[q] - omega * mo->A1[q];
            if (cabs1(e) > MOR_ESIG * (cabs1(A[q]) + cabs1(mo->A0[q]) + fabs(omega) * cabs1(mo->A1[q])))
                mo->eq[ne++] = q;
        }
        generic = (double)ne * m > (double)p->nnz + (double)n * m;
    }
    if (!generic) {
        for (int c = 0; c < m; c++)
            for (int a = 0; a < m; a++)
                M[a + c * m] = mo->P0[a + (size_t)c * MOR_CAP] + omega * mo->P1[a + (size_t)c * MOR_CAP];
        for (int h = 0; h < ne; h++) {
            int q = mo->eq[h], i = p->Ai[q], j = mo->col[q];
            double complex e = A[q] - mo->A0[q] - omega * mo->A1[q];
            for (int c = 0; c < m; c++) {
                double complex ec = e * mo->V[j + (size_t)c * n];
                for (int a = 0; a < m; a++) M[a + c * m] += mo->V[i + (size_t)a * n] * ec;
            }
        }
    } else
        for (int c = 0; c < m; c++) {
            spmv(p, A, mo->V + (size_t)c * n, mo->u);
            for (int a = 0; a < m; a++) M[a + c * m] = dot(mo->V + (size_t)a * n, mo->u, n);
        }
    for (int a = 0; a < m; a++) mo->y[a] = dot(mo->V + (size_t)a * n, b, n);
    int one = 1, info = 0;
    MS_LAPACK(zgesv_(&m, &one, M, &m, mo->ipiv, mo->y, &m, &info));
    if (info) return -1;
    for (int i = 0; i < n; i++) w->x[i] = 0;
    for (int a = 0; a < m; a++) {
        const double *va = mo->V + (size_t)a * n;
        double complex ya = mo->y[a];
        for (int i = 0; i < n; i++) w->x[i] += ya * va[i];
    }
    return 0;
}

/* Point k: projected and certified, or solved directly; recorded in r if emit. */
static void mor_point(struct ms_mor *mo, const ms_topo *t, const ms_values *v, int k, ms_ac_work *w, ms_result *r,
                      int emit)
{
    const ms_pattern *p = &t->pat;
    ms_stats *sa = &w->st_;
    double omega = 2 * M_PI * v->sweep.f[k], t0 = w->timing ? ms_now() : 0;
    int row = -1, dcbad = ms_ac_load(v, &w->st, omega, k);
    double t1 = w->timing ? ms_now() : 0, berr = INFINITY;
    sa->t_load += t1 - t0;
    sa->points++;
    if (dcbad >= 0) {
        if (emit) { r->flag[k] |= MS_PT_SINGULAR | MS_PT_DC; r->where[k] = dcbad; }
        return;
    }
    /* a point the projection leaves above the tolerance (its componentwise
     * error, which the basis's roundoff bounds where x is small against
     * its largest entries) is refined with the expansion point's
     * factorization, a solve instead of a factorization; the correction
     * joins the basis and the point is projected again */
    for (int it = 0; it <= MOR_ENRICH; it++) {
        if (reduced(mo, p, omega, w)) break;
        berr = ms_ac_berr(p, (const double *)w->st.Ax, (const double *)w->x, (const double *)w->st.b,
                          (double *)w->r, w->den, &row);
        if (berr <= MS_MOR_TOL || !mo->fe) break;
        /* x += F^-1 (b - A x), MOR_REFINE times */
        double complex *d = w->dx;
        memset(mo->z, 0, (size_t)t->n * sizeof *mo->z);
        for (int j = 0; j < MOR_REFINE && !(berr <= MS_MOR_TOL); j++) {
            for (int i = 0; i < t->n; i++) d[i] = -w->r[i];
            if (!ms_ac_ksolve(t, mo->fe, d, &w->kc)) break;
            for (int i = 0; i < t->n; i++) w->x[i] += d[i], mo->z[i] += d[i];
            berr = ms_ac_berr(p, (const double *)w->st.Ax, (const double *)w->x, (const double *)w->st.b,
                              (double *)w->r, w->den, &row);
        }
        if (berr <= MS_MOR_TOL || it == MOR_ENRICH || mo->m == MOR_CAP) break;
        int m0 = mo->m;
        add_complex(mo, p, mo->z, sa);
        if (mo->m == m0) break;
    }
    if (berr <= MS_MOR_TOL) {
        sa->mor_certified++;
        if (w->timing) sa->t_factor += ms_now() - t1;
        if (emit) ms_ac_emit(t, v, k, w, NULL, berr, row, r);
        return;
    }
    sa->mor_fallback++;
    klu_numeric *num = expand(mo, t, v, k, w, 0, &berr, &row);
    if (w->timing) sa->t_factor += ms_now() - t1;
    if (!num) { if (emit) r->flag[k] |= MS_PT_SINGULAR; return; }
    if (emit) ms_ac_emit(t, v, k, w, num, berr, row, r);
    klu_z_free_numeric(&num, &w->kc);
}

/* A new basis for the segment of point k: from its middle point. */
static void segment(struct ms_mor *mo, const ms_topo *t, const ms_values *v, int k, ms_ac_work *w)
{
    int s0 = k - k % MS_AC_SEGMENT, len = v->sweep.n - s0 < MS_AC_SEGMENT ? v->sweep.n - s0 : MS_AC_SEGMENT;
    int e = s0 + (len - 1) / 2, row;
    double berr, omega = 2 * M_PI * v->sweep.f[e], t0 = w->timing ? ms_now() : 0;
    mo->m = 0;
    mo->affine = 0;
    if (mo->fe) klu_z_free_numeric(&mo->fe, &w->kc);
    int dcbad = ms_ac_load(v, &w->st, omega, e);
    double t1 = w->timing ? ms_now() : 0;
    w->st_.t_load += t1 - t0;
    if (dcbad >= 0) return;   /* no basis: the segment's points start it */
    mo->fe = expand(mo, t, v, e, w, 1, &berr, &row);
    if (mo->fe) {   /* the worst rcond of the run's factorizations, this one's too */
        if (!klu_z_rcond(t->sym, mo->fe, &w->kc)) w->kc.rcond = 0;
        if (w->kc.rcond < w->st_.rcond_min) w->st_.rcond_min = w->kc.rcond;
    }
    if (w->timing) w->st_.t_factor += ms_now() - t1;
}

void ms_mor_block(const ms_topo *t, const ms_values *v, int k0, int k1, ms_ac_work *w, ms_result *r)
{
    struct ms_mor *mo = mor_get(t, w);
    w->pt_dense = 0;   /* its points are KLU's factors or none (core/dense.h is the KLU loop's) */
    /* a block that starts inside a segment builds the basis its earlier
     * points leave, so that each point sees the same basis in any blocking */
    segment(mo, t, v, k0, w);
    for (int k = k0 - k0 % MS_AC_SEGMENT; k < k0; k++) mor_point(mo, t, v, k, w, r, 0);
    for (int k = k0; k < k1; k++) {
        if (k > k0 && k % MS_AC_SEGMENT == 0) segment(mo, t, v, k, w);
        mor_point(mo, t, v, k, w, r, 1);
    }
    if (mo->fe) klu_z_free_numeric(&mo->fe, &w->kc);
}
