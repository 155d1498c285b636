#include "solve_mumps.h"
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <zmumps_c.h>
#include "../util/numlib.h"
#include "../util/xalloc.h"
#include "design.h"

#define ICNTL(k) icntl[(k) - 1]
#define INFOG(k) infog[(k) - 1]

enum { SYM, UNSYM };   /* the two routes */

typedef struct route {
    ZMUMPS_STRUC_C id;
    int *irn, *jcn;              /* 1-based coordinates of the entries given */
    int *from;                   /* entry q given = Ax[from[q]] */
    int nz;
    int state;                   /* 0 not begun, 1 analysed, -1 the analysis failed */
    long count;
} route;

struct ms_mumps {
    const ms_pattern *p;
    int *tr;                     /* per entry: the index of its transpose in Ax, -1 if not in the pattern */
    route r[2];
    double complex *a, *v, *y;   /* the values given; the estimator's vectors */
    int cur;                     /* the route of the last factors, -1 none */
};

/* The library's module variables are shared by its instances: one call
 * at a time. A mutex, which puts a waiting thread to sleep (OpenMP's
 * critical spins, taking the core from the thread that holds it). */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static void call(ZMUMPS_STRUC_C *id, int job)
{
    pthread_mutex_lock(&lock);
    id->job = job;
    zmumps_c(id);
    /* a workspace estimate too small (-8, -9): again with a larger margin */
    for (int tries = 0; job != -2 && (id->INFOG(1) == -8 || id->INFOG(1) == -9) && tries < 4; tries++) {
        id->ICNTL(14) = id->ICNTL(14) * 2 + 20;
        zmumps_c(id);
    }
    pthread_mutex_unlock(&lock);
    int e = id->INFOG(1);
    if (e == -5 || e == -7 || e == -13) ms_oom();   /* MUMPS's failed allocations */
}

static void route_init(route *r, const ms_pattern *p, int sym)
{
    int nnz = p->nnz;
    r->irn = ms_xmalloc((size_t)nnz * sizeof(int));
    r->jcn = ms_xmalloc((size_t)nnz * sizeof(int));
    r->from = ms_xmalloc((size_t)nnz * sizeof(int));
    r->nz = 0;
    for (int j = 0; j < p->n; j++)
        for (int k = p->Ap[j]; k < p->Ap[j + 1]; k++) {
            int i = p->Ai[k];
            if (sym && i < j) continue;   /* L D L^T from the lower triangle */
            r->irn[r->nz] = i + 1;
            r->jcn[r->nz] = j + 1;
            r->from[r->nz++] = k;
        }
}

static void route_free(route *r)
{
    if (r->state) call(&r->id, -2);
    ms_free(r->irn); ms_free(r->jcn); ms_free(r->from);
}

/* The analysis, on the first factorization by this route. */
static int route_begin(route *r, int n, int sym)
{
    if (r->state) return r->state;
    ZMUMPS_STRUC_C *id = &r->id;
    memset(id, 0, sizeof *id);
    id->sym = sym ? 2 : 0;
    id->par = 1;
    id->comm_fortran = -987654;   /* MUMPS's USE_COMM_WORLD: the sequential library ignores it */
    call(id, -1);
    r->state = -1;
    if (id->INFOG(1) < 0) return -1;
    id->ICNTL(1) = id->ICNTL(2) = id->ICNTL(3) = -1;   /* no printing: errors come back as codes */
    id->ICNTL(4) = 0;
    id->ICNTL(6) = 0;    /* no permutation from the values: the analysis holds for every point */
    /* PORD: nested dissection of the pattern, deterministic (the build has
     * no METIS; SCOTCH threads its ordering); on a small pattern, where PORD
     * finds no separator and ends the process (2 unknowns do), AMD */
    id->ICNTL(7) = n >= MS_MUMPS_PORD_N ? 4 : 0;
    id->ICNTL(8) = 7;    /* scaling computed at each factorization, from its own values */
    id->ICNTL(12) = 1;   /* the ordering from the pattern alone */
    id->ICNTL(28) = 1;   /* sequential analysis */
    id->n = n;
    id->nnz = r->nz;
    id->irn = r->irn;
    id->jcn = r->jcn;
    call(id, 1);
    r->state = id->INFOG(1) < 0 ? -1 : 1;
    return r->state;
}

ms_mumps *ms_mumps_new(const ms_pattern *p)
{
    ms_mumps *m = ms_xcalloc(1, sizeof *m);
    m->p = p;
    m->cur = -1;
    int n = p->n, nnz = p->nnz;
    m->tr = ms_xmalloc((size_t)(nnz ? nnz : 1) * sizeof(int));
    for (int j = 0; j < n; j++)
        for (int k = p->Ap[j]; k < p->Ap[j + 1]; k++) {   /* (i, j) -> (j, i): a search of column i's rows */
            int i = p->Ai[k], lo = p->Ap[i], hi = p->Ap[i + 1] - 1, at = -1;
            while (lo <= hi) {
                int mid = (lo + hi) / 2;
                if (p->Ai[mid] == j) { at = mid; break; }
                if (p->Ai[mid] < j) lo = mid + 1; else hi = mid - 1;
            }
            m->tr[k] = at;
        }
    route_init(&m->r[SYM], p, 1);
    route_init(&m->r[UNSYM], p, 0);
    size_t sz = (size_t)(nnz > n ? nnz : n) + 1;
    m->a = ms_xmalloc(sz * sizeof *m->a);
    m->v = ms_xmalloc(2 * sz * sizeof *m->v);
    m->y = ms_xmalloc(sz * sizeof *m->y);
    return m;
}

void ms_mumps_free(ms_mumps **m)
{
    if (!m || !*m) return;
    route_free(&(*m)->r[SYM]);
    route_free(&(*m)->r[UNSYM]);
    ms_free((*m)->tr); ms_free((*m)->a); ms_free((*m)->v); ms_free((*m)->y);
    ms_free(*m);
    *m = NULL;
}

/* Whether A equals its transpose entry for entry (an entry whose
 * transpose is outside the pattern must be zero). */
static int symmetric(const ms_mumps *m, const double complex *Ax)
{
    for (int k = 0; k < m->p->nnz; k++) {
        int t = m->tr[k];
        if (t < 0 ? Ax[k] != 0 : Ax[k] != Ax[t]) return 0;
    }
    return 1;
}

int ms_mumps_factor(ms_mumps *m, const double complex *Ax)
{
    int which = symmetric(m, Ax) ? SYM : UNSYM;
    route *r = &m->r[which];
    m->cur = -1;
    if (route_begin(r, m->p->n, which == SYM) < 0) return -1;
    for (int q = 0; q < r->nz; q++) m->a[q] = Ax[r->from[q]];
    r->id.a = (ZMUMPS_COMPLEX *)m->a;
    call(&r->id, 2);
    if (r->id.INFOG(1) < 0) return -1;   /* -10: numerically singular */
    r->count++;
    m->cur = which;
    return 0;
}

/* X = A^-1 X (trans: A^-T X) with the last factors, nrhs columns of n. */
static int solve_t(ms_mumps *m, double complex *x, int nrhs, int trans)
{
    if (m->cur < 0) return -1;
    ZMUMPS_STRUC_C *id = &m->r[m->cur].id;
    id->ICNTL(9) = trans && m->cur == UNSYM ? 2 : 1;   /* A^T = A on the symmetric route */
    id->rhs = (ZMUMPS_COMPLEX *)x;
    id->nrhs = nrhs;
    id->lrhs = m->p->n;
    call(id, 3);
    return id->INFOG(1) < 0 ? -1 : 0;
}

int ms_mumps_solve(ms_mumps *m, double complex *x) { return solve_t(m, x, 1, 0); }

static double norm1(const double complex *x, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += cabs(x[i]);
    return s;
}

static int argmax(const double complex *x, int n)
{
    int j = 0;
    for (int i = 1; i < n; i++) if (cabs(x[i]) > cabs(x[j])) j = i;
    return j;
}

/* A^-H x = conj(A^-T conj(x)) */
static int solve_h(ms_mumps *m, double complex *x)
{
    int n = m->p->n;
    for (int i = 0; i < n; i++) x[i] = conj(x[i]);
    int rc = solve_t(m, x, 1, 1);
    for (int i = 0; i < n; i++) x[i] = conj(x[i]);
    return rc;
}

#define EST_STEPS 2   /* steps of the ascent: a MUMPS solve costs as much as a tenth of a factorization */

double ms_mumps_rcond(ms_mumps *m, const double complex *Ax, int *where)
{
    const ms_pattern *p = m->p;
    int n = p->n;
    *where = -1;
    double anorm = 0;
    for (int j = 0; j < n; j++) {
        double s = 0;
        for (int k = p->Ap[j]; k < p->Ap[j + 1]; k++) s += cabs(Ax[k]);
        if (s > anorm) anorm = s;
    }
    if (n == 0 || m->cur < 0 || !(anorm > 0)) return 0;
    /* Hager and Higham: the largest ||A^-1 v||_1 over the unit 1-norm
     * ball, by steps of a gradient ascent from v = (1/n, ...), beside
     * Higham's alternating vector against the ascent's worst cases; the
     * two solved in one call */
    double complex *v = m->v, *y = m->y;
    for (int i = 0; i < n; i++) {
        v[i] = 1.0 / n;
        v[n + i] = (i % 2 ? -1 : 1) * (1 + (n > 1 ? (double)i / (n - 1) : 0));
    }
    if (solve_t(m, v, 2, 0)) return 0;
    double alt = 2 * norm1(v + n, n) / (3.0 * n), est = norm1(v, n);
    *where = argmax(v, n);
    for (int it = 0, jlast = -1; it < EST_STEPS; it++) {
        for (int i = 0; i < n; i++) { double a = cabs(v[i]); y[i] = a > 0 ? v[i] / a : 1; }
        if (solve_h(m, y)) return 0;
        int j = argmax(y, n);
        if (j == jlast) break;
        jlast = j;
        memset(v, 0, (size_t)n * sizeof *v);
        v[j] = 1;
        if (solve_t(m, v, 1, 0)) return 0;
        double e = norm1(v, n);
        if (!(e > est)) break;
        est = e;
        *where = argmax(v, n);
    }
    if (alt > est) est = alt;
    return est > 0 && isfinite(est) ? 1 / (anorm * est) : 0;
}

void ms_mumps_counts(const ms_mumps *m, long *sym, long *unsym)
{
    *sym = m->r[SYM].count;
    *unsym = m->r[UNSYM].count;
}
