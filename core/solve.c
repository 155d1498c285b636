#include "solve.h"
#include "solve_int.h"
#include "mor.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"
#include "common.h"
#include "quantity.h"
#include "solve_mumps.h"
#ifdef _OPENMP
#include <omp.h>
#endif

#define RCOND_WARN 1e-14     /* KLU's pivot-ratio estimate below this: warn */
#define DEN_FLOOR 1e-8       /* rows below this share of the largest: measured normwise */
#define REFINE_TOL 1e-15     /* MUMPS's route: a backward error above this is refined */
#define REFINE_STEPS 3


void ms_result_init(ms_result *r, const ms_design *dsn, const ms_topo *t, const ms_values *v, int want_x)
{
    r->npts = v->sweep.n;
    r->ncols = ms_design_ncols(dsn);
    r->nfail = 0;
    r->noderiv = -1;
    size_t np = (size_t)(r->npts ? r->npts : 1), nv = np * (size_t)(r->ncols ? r->ncols : 1);
    size_t nx = want_x ? np * (size_t)(t->n ? t->n : 1) : 0;
    if (nv > r->cap_val) { ms_free(r->val); r->val = ms_xmalloc(nv * sizeof(double)); r->cap_val = nv; }
    if (np > r->cap_pts) {
        ms_free(r->flag); ms_free(r->rcond); ms_free(r->berr); ms_free(r->where);
        r->flag = ms_xmalloc(np);
        r->where = ms_xmalloc(np * sizeof(int));
        r->rcond = ms_xmalloc(np * sizeof(double));
        r->berr = ms_xmalloc(np * sizeof(double));
        r->cap_pts = np;
    }
    if (nx > r->cap_x) { ms_free(r->x); r->x = ms_xmalloc(nx * sizeof *r->x); r->cap_x = nx; }
    memset(r->val, 0, nv * sizeof(double));
    memset(r->flag, 0, np);
    memset(r->rcond, 0, np * sizeof(double));
    memset(r->berr, 0, np * sizeof(double));
    if (!want_x && r->x) { ms_free(r->x); r->x = NULL; r->cap_x = 0; }
    else if (want_x) memset(r->x, 0, nx * sizeof *r->x);
}

void ms_result_free(ms_result *r)
{
    ms_free(r->val); ms_free(r->flag); ms_free(r->rcond); ms_free(r->berr); ms_free(r->where); ms_free(r->x);
    memset(r, 0, sizeof *r);
}

ms_ac_work *ms_ac_work_new(const ms_topo *t, const ms_common *cm)
{
    ms_ac_work *w = ms_xcalloc(1, sizeof *w);
    klu_defaults(&w->kc);
    w->kc.halt_if_singular = 1;
    if (t->mumps) w->mm = ms_mumps_new(&t->pat);
    ms_stamp_alloc(&w->st, (ms_pattern *)&t->pat);
    size_t n = (size_t)(t->n ? t->n : 1);
    w->dx = ms_xmalloc(n * sizeof *w->dx);
    w->scratch = ms_xmalloc(2 * n * sizeof *w->scratch);
    w->x = ms_xmalloc(n * sizeof *w->x);
    w->r = ms_xmalloc(n * sizeof *w->r);
    w->den = ms_xmalloc(n * sizeof *w->den);
    w->timing = cm->timing;
    w->dense = t->dense;
    if (w->dense) ms_dense_init(&w->dn, t->n, t->pat.Ap, t->pat.Ai, cm->dense_envelope);
    w->pair = w->dense && !w->mm && !cm->dense_single;
    w->keep_order = !cm->dense_single;
    if (w->pair) {
        ms_stamp_alloc(&w->st2, (ms_pattern *)&t->pat);
        w->x2 = ms_xmalloc(n * sizeof *w->x2);
        w->r2 = ms_xmalloc(n * sizeof *w->r2);
        w->den2 = ms_xmalloc(2 * n * sizeof *w->den2);   /* the pair's denominators, as pairs */
    }
    w->st_.rcond_min = 1;
    return w;
}

void ms_ac_work_free(ms_ac_work **w)
{
    if (!w || !*w) return;
    ms_mumps_free(&(*w)->mm);
    ms_stamp_release(&(*w)->st);
    ms_stamp_release(&(*w)->st2);
    ms_stamp_release(&(*w)->dst);
    ms_stamp_release(&(*w)->tmp);
    if ((*w)->dense) ms_dense_free(&(*w)->dn);
    ms_free((*w)->x); ms_free((*w)->r); ms_free((*w)->den); ms_free((*w)->dx); ms_free((*w)->scratch);
    ms_free((*w)->x2); ms_free((*w)->r2); ms_free((*w)->den2);
    ms_mor_free(&(*w)->mor);
    ms_free(*w);
    *w = NULL;
}

void ms_ac_work_stats(const ms_ac_work *w, ms_common *cm)
{
    ms_stats *s = &cm->st;
    const ms_stats *a = &w->st_;
    s->points += a->points;
    s->dense += a->dense;
    s->factor += a->factor;
    s->refactor += a->refactor;
    s->repivot += a->repivot;
    s->mor_certified += a->mor_certified;
    s->mor_fallback += a->mor_fallback;
    s->mor_vectors += a->mor_vectors;
    if (w->mm) {
        long ldlt, lu;
        ms_mumps_counts(w->mm, &ldlt, &lu);
        s->mumps_ldlt += ldlt;
        s->mumps_lu += lu;
    }
    if (a->rcond_min < s->rcond_min) s->rcond_min = a->rcond_min;
    if (a->berr_max > s->berr_max) s->berr_max = a->berr_max;
    s->t_load += a->t_load;
    s->t_factor += a->t_factor;
    s->t_quant += a->t_quant;
}

/* Loads every element; returns -1, or at 0 Hz the first element whose
 * values there are not finite (an impedance singular at DC). */
int ms_ac_load(const ms_values *v, ms_stamp *st, double omega, int k)
{
    ms_stamp_clear(st);
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        if (e->type->ac_load) e->type->ac_load(e, st, omega, k);
        if (omega != 0) continue;
        for (int q = 0; q < e->type->nslot; q++) {
            int s = e->slot[q];
            if (s >= 0 && !(isfinite(creal(st->Ax[st->pat->pos[s]])) && isfinite(cimag(st->Ax[st->pat->pos[s]]))))
                return i;
        }
    }
    return -1;
}

static double berr_rows(int n, const double *r, const double *den, int *row);

/* max_i |(Ax - b)_i| / (|A||x| + |b|)_i: the componentwise backward error,
 * in the |re| + |im| norm (within a factor sqrt(2) of the modulus; a
 * number needs no hypot). Complex values as (re, im) pairs of doubles, so
 * that the loop is plain arithmetic; the value decides re-pivoting and
 * warnings only, never an output digit. */
double ms_ac_berr(const ms_pattern *p, const double *A, const double *x, const double *b, double *r,
                             double *den, int *row)
{
    int n = p->n;
    const int *Rp = p->Rp, *Rj = p->Rj, *Rq = p->Rq;
    /* row by row, its terms in column order: each row's sums in registers */
    for (int i = 0; i < n; i++) {
        double rr = -b[2 * i], ri = -b[2 * i + 1], dn = fabs(b[2 * i]) + fabs(b[2 * i + 1]);
        for (int u = Rp[i]; u < Rp[i + 1]; u++) {
            int j = Rj[u], k = Rq[u];
            double xr = x[2 * j], xi = x[2 * j + 1], ar = A[2 * k], ai = A[2 * k + 1];
            rr += ar * xr - ai * xi;
            ri += ar * xi + ai * xr;
            dn += (fabs(ar) + fabs(ai)) * (fabs(xr) + fabs(xi));
        }
        r[2 * i] = rr;
        r[2 * i + 1] = ri;
        den[i] = dn;
    }
    return berr_rows(n, r, den, row);
}

/* The largest of the rows' |r_i| / den_i (their residuals and
 * denominators): the backward error. */
static double berr_rows(int n, const double *r, const double *den, int *row)
{
    /* A row whose terms all vanish against the rest of the system (the
     * current of an element left open, zero but for roundoff) is measured
     * against DEN_FLOOR times the largest row instead: relative to zero,
     * any roundoff would count as a total loss of accuracy. */
    double dmax = 0;
    for (int i = 0; i < n; i++) if (den[i] > dmax) dmax = den[i];
    double floor_ = DEN_FLOOR * dmax;
    double w = 0;
    *row = -1;
    for (int i = 0; i < n; i++) {
        double e = fabs(r[2 * i]) + fabs(r[2 * i + 1]);
        double dd = den[i] > floor_ ? den[i] : floor_;
        /* no division where e / dd cannot exceed w: e at most t = w dd
         * (1 - 2^-50), two roundings of normal numbers included, puts the
         * exact quotient below w and so its rounding at most w */
        double t = w * dd * (1 - 0x1p-50);
        if (e > 0 && !(t >= DBL_MIN && e <= t)) {
            double q = dd > 0 ? e / dd : INFINITY;
            if (q > w) w = q, *row = i;
        }
    }
    return w;
}

typedef double v2d __attribute__((vector_size(16)));
typedef long long v2l __attribute__((vector_size(16)));

/* ms_ac_berr of two points at once (A0 x0 = b0, A1 x1 = b1 on the same
 * pattern): each lane's operations those of the one point's in the same
 * order (the same bits: the residuals, denominators, largest quotient and
 * its row); a row's division where either lane's quotient may exceed its
 * largest so far, lane by lane. rr, ri, dn: scratch of n pairs. */
static void ac_berr2(const ms_pattern *p, const double *A0, const double *A1, const double *x0, const double *x1,
                     const double *b0, const double *b1, v2d *rr, v2d *ri, v2d *dn, double berr[2], int row[2])
{
    int n = p->n;
    const int *Rp = p->Rp, *Rj = p->Rj, *Rq = p->Rq;
    const v2l mag = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
#define VABS(v) ((v2d)((v2l)(v) & mag))
    for (int i = 0; i < n; i++) {
        v2d br = {b0[2 * i], b1[2 * i]}, bi = {b0[2 * i + 1], b1[2 * i + 1]};
        v2d sr = -br, si = -bi, sd = VABS(br) + VABS(bi);
        for (int u = Rp[i]; u < Rp[i + 1]; u++) {
            int j = Rj[u], k = Rq[u];
            v2d xr = {x0[2 * j], x1[2 * j]}, xi = {x0[2 * j + 1], x1[2 * j + 1]};
            v2d ar = {A0[2 * k], A1[2 * k]}, ai = {A0[2 * k + 1], A1[2 * k + 1]};
            sr += ar * xr - ai * xi;
            si += ar * xi + ai * xr;
            sd += (VABS(ar) + VABS(ai)) * (VABS(xr) + VABS(xi));
        }
        rr[i] = sr;
        ri[i] = si;
        dn[i] = sd;
    }
    /* berr_rows, both lanes: the largest denominator, the floor, the test
     * that skips a division (a mask lane by lane, NaNs as the scalar
     * comparisons take them) */
    v2d dmax = {0, 0};
    for (int i = 0; i < n; i++) {
        v2l m = dn[i] > dmax;
        dmax = (v2d)(((v2l)dn[i] & m) | ((v2l)dmax & ~m));
    }
    const v2d zero = {0, 0}, lo = {DBL_MIN, DBL_MIN}, shrink = {1 - 0x1p-50, 1 - 0x1p-50};
    v2d floor_ = DEN_FLOOR * dmax, w = zero;
    row[0] = row[1] = -1;
    for (int i = 0; i < n; i++) {
        v2d e = VABS(rr[i]) + VABS(ri[i]);
        v2l m = dn[i] > floor_;
        v2d dd = (v2d)(((v2l)dn[i] & m) | ((v2l)floor_ & ~m));
        v2d t = w * dd * shrink;
        v2l need = (e > zero) & ~((t >= lo) & (e <= t));
        if (!(need[0] | need[1])) continue;
        for (int l = 0; l < 2; l++)
            if (need[l]) {
                double q = dd[l] > 0 ? e[l] / dd[l] : INFINITY;
                if (q > w[l]) w[l] = q, row[l] = i;
            }
    }
#undef VABS
    berr[0] = w[0];
    berr[1] = w[1];
}

/* The unknown (a column of A) of the smallest pivot of U: where a nearly
 * singular matrix loses its rank. U is of P A Q, so pivot k is column Q[k]. */
static int weakest_pivot(const ms_topo *t, const klu_numeric *num)
{
    const double *u = (const double *)num->Udiag;
    int best = -1;
    double m = INFINITY;
    for (int k = 0; k < t->n; k++) {
        double a = hypot(u[2 * k], u[2 * k + 1]);
        if (a < m) m = a, best = k;
    }
    return best < 0 ? -1 : t->sym->Q[best];
}

/* Full factorization with pivoting; NULL if the matrix is singular. */
klu_numeric *ms_ac_factor(const ms_pattern *p, double *Ax, klu_symbolic *sym, klu_common *kc)
{
    klu_numeric *num = klu_z_factor(p->Ap, p->Ai, Ax, sym, kc);
    ms_klu_check(kc);
    if (num && kc->status == KLU_SINGULAR) klu_z_free_numeric(&num, kc);
    return num;
}

/* x = A^-1 x; 0 if KLU refused (a status other than out of memory, which ends the run). */
int ms_ac_ksolve(const ms_topo *t, klu_numeric *num, double complex *x, klu_common *kc)
{
    int ok = klu_z_solve(t->sym, num, t->n, 1, (double *)x, kc);
    ms_klu_check(kc);
    return ok;
}

/* x = A^-1 x with the point's factors: MUMPS's, dense or KLU's. */
static int point_solve(const ms_topo *t, ms_ac_work *w, klu_numeric *num, double complex *x)
{
    if (w->mm) return !ms_mumps_solve(w->mm, x);
    if (w->pt_dense) { ms_dense_solve(&w->dn, x); return 1; }
    return ms_ac_ksolve(t, num, x, &w->kc);
}

ms_stamp *ms_ac_dstamp(ms_ac_work *w)
{
    if (!w->dst.Ax) {
        ms_stamp_alloc(&w->dst, w->st.pat);
        ms_stamp_alloc(&w->tmp, w->st.pat);
        w->dst.scratch = &w->tmp;
    }
    return &w->dst;
}

int ms_ac_dload(const ms_values *v, ms_stamp *d, double omega, int k, int *which)
{
    ms_stamp_clear(d);
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        if (!e->type->ac_dload || e->type->ac_dload(e, d, omega, k)) { *which = i; return -1; }
    }
    return 0;
}

/* dx/domega at a solved point: A dx = db - dA x, the derivatives of the
 * elements' stamps (ac_dload) with the same factorization. -1 and the
 * element in *which if one gives none. */
int ms_ac_derivative(const ms_topo *t, const ms_values *v, klu_numeric *num, double omega, int k, ms_ac_work *w,
                      int *which)
{
    ms_stamp *d = ms_ac_dstamp(w);
    if (ms_ac_dload(v, d, omega, k, which)) return -1;
    const ms_pattern *p = &t->pat;
    memcpy(w->dx, d->b, (size_t)t->n * sizeof *w->dx);
    for (int j = 0; j < t->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) w->dx[p->Ai[q]] -= d->Ax[q] * w->x[j];
    return point_solve(t, w, num, w->dx) ? 0 : -1;
}

/* Point k loaded, factored and solved (into w->x) with the pivot order
 * *num carried from the segment's earlier points: refactored with it; a
 * point it fails (singular, or a backward error above RESID_TOL) factors
 * afresh, and its pivots go on to the next points. 0 solved (*berr and
 * *row set), 1 a DC point an element cannot load (*row: the element), -1
 * singular. */
static int factor_solve(const ms_topo *t, ms_ac_work *w, klu_numeric **num, double *berr, int *row)
{
    const ms_pattern *p = &t->pat;
    klu_common *kc = &w->kc;
    ms_stats *sa = &w->st_;
    double *Ax = (double *)w->st.Ax;
    if (w->mm) {   /* no pivots carried from point to point: each factors afresh */
        sa->factor++;
        if (ms_mumps_factor(w->mm, w->st.Ax)) return -1;
        memcpy(w->x, w->st.b, (size_t)t->n * sizeof *w->x);
        if (!point_solve(t, w, NULL, w->x)) return -1;
        *berr = ms_ac_berr(p, Ax, (const double *)w->x, (const double *)w->st.b, (double *)w->r, w->den, row);
        /* L D L^T's pivots come from blocks fixed by the analysis: where
         * they are poor (an inductor's branch at low frequency), steps of
         * iterative refinement, x -= A^-1 (A x - b), while they help */
        for (int it = 0; it < REFINE_STEPS && *berr > REFINE_TOL; it++) {
            double complex *keep = w->dx;   /* free until the derivative */
            int krow = *row;
            memcpy(keep, w->x, (size_t)t->n * sizeof *w->x);
            if (!point_solve(t, w, NULL, w->r)) break;
            for (int i = 0; i < t->n; i++) w->x[i] -= w->r[i];
            double b2 = ms_ac_berr(p, Ax, (const double *)w->x, (const double *)w->st.b, (double *)w->r, w->den, row);
            if (!(b2 < *berr)) { memcpy(w->x, keep, (size_t)t->n * sizeof *w->x); *row = krow; break; }
            *berr = b2;
        }
        return 0;
    }
    int fresh = 0;
    for (int tries = 0; tries < 2; tries++) {
        w->pt_dense = 0;
        if (*num && w->dense) {   /* a small system: the refactorization dense, in KLU's pivot order */
            if (!ms_dense_factor(&w->dn, Ax)) sa->refactor++, sa->dense++, w->pt_dense = 1;
            else klu_z_free_numeric(num, kc);
        } else if (*num) {
            if (klu_z_refactor(p->Ap, p->Ai, Ax, t->sym, *num, kc)) sa->refactor++;
            else { ms_klu_check(kc); klu_z_free_numeric(num, kc); }
        }
        if (!*num) {
            *num = ms_ac_factor(p, Ax, t->sym, kc);
            sa->factor++;
            sa->repivot += tries;
            fresh = 1;
            /* the order rebuilt unless it is the one held (a segment's pivots are often the last one's) */
            if (*num && w->dense && !(w->keep_order && ms_dense_same_order(&w->dn, (*num)->Pnum, t->sym->Q)))
                ms_dense_order(&w->dn, (*num)->Pnum, t->sym->Q);
        }
        if (!*num) return -1;
        memcpy(w->x, w->st.b, (size_t)t->n * sizeof *w->x);
        if (!point_solve(t, w, *num, w->x)) return -1;
        *berr = ms_ac_berr(p, Ax, (const double *)w->x, (const double *)w->st.b, (double *)w->r, w->den, row);
        if (*berr <= RESID_TOL || fresh) break;
        klu_z_free_numeric(num, kc);   /* stale pivots: factor this point afresh */
    }
    return 0;
}

/* Point k loaded into st: -1, or at 0 Hz the element that cannot load there. */
static int load_at(const ms_values *v, int k, ms_ac_work *w, ms_stamp *st)
{
    double t0 = w->timing ? ms_now() : 0;
    int dcbad = ms_ac_load(v, st, 2 * M_PI * v->sweep.f[k], k);
    if (w->timing) w->st_.t_load += ms_now() - t0;
    w->st_.points++;
    return dcbad;
}

/* The point loaded into w->st (dcbad: load_at's), factored and solved: point()'s result. */
static int solve_loaded(const ms_topo *t, ms_ac_work *w, int dcbad, klu_numeric **num, double *berr, int *row)
{
    if (dcbad >= 0) { *row = dcbad; return 1; }
    double t0 = w->timing ? ms_now() : 0;
    int rc = factor_solve(t, w, num, berr, row);
    if (w->timing) w->st_.t_factor += ms_now() - t0;
    return rc;
}

static int point(const ms_topo *t, const ms_values *v, int k, ms_ac_work *w, klu_numeric **num, double *berr, int *row)
{
    return solve_loaded(t, w, load_at(v, k, w, &w->st), num, berr, row);
}

static void swap_stamps(ms_ac_work *w) { ms_stamp s = w->st; w->st = w->st2; w->st2 = s; }

/* The points loaded into st and st2 factored, solved and checked together
 * in the order the work holds (core/dense.h's pair): 2 if both are what
 * the one-point path gives them (their backward errors within RESID_TOL:
 * the order serves both), 1 if the first alone is (the second then takes
 * the one-point path from its start: a fresh factorization after the
 * first), 0 if neither counts (the first takes the one-point path, the
 * second after it). Solutions in x and x2. */
static int pair_solve(const ms_topo *t, ms_ac_work *w, double berr[2], int row[2])
{
    const ms_pattern *p = &t->pat;
    ms_stats *sa = &w->st_;
    double t0 = w->timing ? ms_now() : 0;
    int served = 0;
    if (!ms_dense_factor2(&w->dn, (const double *)w->st.Ax, (const double *)w->st2.Ax)) {
        memcpy(w->x, w->st.b, (size_t)t->n * sizeof *w->x);
        memcpy(w->x2, w->st2.b, (size_t)t->n * sizeof *w->x2);
        ms_dense_solve2(&w->dn, w->x, w->x2);
        ac_berr2(p, (const double *)w->st.Ax, (const double *)w->st2.Ax, (const double *)w->x, (const double *)w->x2,
                 (const double *)w->st.b, (const double *)w->st2.b, (v2d *)w->r, (v2d *)w->r2, (v2d *)w->den2, berr, row);
        served = !(berr[0] <= RESID_TOL) ? 0 : !(berr[1] <= RESID_TOL) ? 1 : 2;
        sa->refactor += served;
        sa->dense += served;
    }
    if (w->timing) sa->t_factor += ms_now() - t0;
    return served;
}

void ms_ac_emit(const ms_topo *t, const ms_values *v, int k, ms_ac_work *w, klu_numeric *num, double berr, int row,
                ms_result *r)
{
    int n = t->n, ncols = r->ncols;
    klu_common *kc = &w->kc;
    ms_stats *sa = &w->st_;
    double complex *x = w->x;
    double omega = 2 * M_PI * v->sweep.f[k], t0 = 0, t1 = w->timing ? ms_now() : 0;
    r->berr[k] = berr;
    r->where[k] = row;
    if (num || w->mm) {
        int weak = -1;
        double rc = w->mm ? ms_mumps_rcond(w->mm, w->st.Ax, &weak) : w->pt_dense ? w->dn.rcond
                  : klu_z_rcond(t->sym, num, kc) ? kc->rcond : 0;
        r->rcond[k] = rc;
        if (rc < RCOND_WARN) {
            r->flag[k] |= MS_PT_NEARSING;
            r->where[k] = w->mm ? weak : w->pt_dense ? w->dn.weakest : weakest_pivot(t, num);
        }
        if (rc < sa->rcond_min) sa->rcond_min = rc;
    } else
        r->rcond[k] = NAN;   /* no factorization at this point */
    if (!(berr <= RESID_TOL)) r->flag[k] |= MS_PT_INACCURATE;
    if (berr > sa->berr_max) sa->berr_max = berr;
    const double complex *dx = NULL;
    if (v->d->ngd && !v->impulse) {   /* the impulse grid prints nothing */
        int which = -1;
        if ((num || w->mm) && !ms_ac_derivative(t, v, num, omega, k, w, &which)) dx = w->dx;
        else { r->flag[k] |= MS_PT_NODERIV; r->noderiv = which; }
    }
    if (w->timing) { t0 = ms_now(); sa->t_factor += t0 - t1; }
    ms_sol sol = {v, x, omega, k, dx, n, w->scratch};
    if (!v->impulse) ms_print_eval(v->d, &sol, r->val + (size_t)k * (size_t)ncols);   /* the impulse grid: x only */
    else for (int j = 0; j < ncols; j++) r->val[(size_t)k * (size_t)ncols + j] = 0;
    if (r->x) memcpy(r->x + (size_t)k * (size_t)n, x, (size_t)n * sizeof *x);
    if (w->timing) sa->t_quant += ms_now() - t0;
}

void ms_ac_block(const ms_topo *t, const ms_values *v, int k0, int k1, ms_ac_work *w, ms_result *r)
{
    if (ms_mor_chosen(t, v)) { ms_mor_block(t, v, k0, k1, w, r); return; }
    klu_numeric *num = NULL;
    double berr = 0;
    int row = -1;
    /* a block that starts inside a segment takes the pivots that the
     * segment's earlier points leave, so that its points' results are
     * those of any other blocking */
    for (int k = w->mm ? k0 : k0 - k0 % MS_AC_SEGMENT; k < k0; k++) point(t, v, k, w, &num, &berr, &row);
    /* Dense points of one order two at a time (w->pair): k and k+1 loaded,
     * factored and solved together; where the pair's second point does not
     * follow from the first (the first re-pivots, or is refused), it waits
     * in st2 (held) and takes the one-point path after it. */
    int held = 0, held_dc = -1, lanes = v->d->ngd && !v->impulse;   /* lanes: a derivative solve wants the factors */
    for (int k = k0; k < k1; k++) {
        if (k % MS_AC_SEGMENT == 0 && num) klu_z_free_numeric(&num, &w->kc);
        row = -1;
        int st;
        if (held) {
            swap_stamps(w);
            held = 0;
            st = solve_loaded(t, w, held_dc, &num, &berr, &row);
        } else if (w->pair && num && k + 1 < k1 && (k + 1) % MS_AC_SEGMENT != 0) {
            int dc0 = load_at(v, k, w, &w->st), dc1 = load_at(v, k + 1, w, &w->st2), row2[2];
            double berr2[2];
            int served = dc0 < 0 && dc1 < 0 ? pair_solve(t, w, berr2, row2) : 0;
            if (!served) {
                held = 1;
                held_dc = dc1;
                st = solve_loaded(t, w, dc0, &num, &berr, &row);
            } else {
                w->pt_dense = 1;
                ms_dense_lane(&w->dn, 0, lanes);
                ms_ac_emit(t, v, k, w, num, berr2[0], row2[0], r);
                k++;
                if (served == 2) {
                    double complex *x = w->x;
                    w->x = w->x2;
                    w->x2 = x;
                    ms_dense_lane(&w->dn, 1, lanes);
                    ms_ac_emit(t, v, k, w, num, berr2[1], row2[1], r);
                    continue;
                }
                swap_stamps(w);
                row = -1;
                st = solve_loaded(t, w, -1, &num, &berr, &row);
            }
        } else
            st = point(t, v, k, w, &num, &berr, &row);
        if (st == 1) { r->flag[k] |= MS_PT_SINGULAR | MS_PT_DC; r->where[k] = row; continue; }
        if (st < 0) { r->flag[k] |= MS_PT_SINGULAR; continue; }
        ms_ac_emit(t, v, k, w, num, berr, row, r);
    }
    if (num) klu_z_free_numeric(&num, &w->kc);
}

void ms_ac_finish(const ms_values *v, ms_result *r)
{
    /* egd always; gd where an element gave no derivative (neighbouring points) */
    if (!v->impulse) ms_print_post(v->d, &v->sweep, r->val, r->npts, r->noderiv >= 0);
    r->nfail = 0;
    for (int k = 0; k < r->npts; k++)
        if (r->flag[k] & MS_PT_SINGULAR) {
            r->nfail++;
            for (int j = 0; j < r->ncols; j++) r->val[(size_t)k * (size_t)r->ncols + j] = NAN;
        }
}

/* ", at node 'o'" or ", in the branch of port 'duct'": where unknown u lives. */
static void where_name(const ms_values *v, int u, char *buf, size_t cap)
{
    buf[0] = 0;
    if (u < 0) return;
    if (u < v->d->nnodes - 1) { snprintf(buf, cap, ", at node '%s'", (const char *)v->d->nodes.v[u + 1]); return; }
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        for (int j = 0; j < e->type->nbr; j++)
            if (e->br[j] == u) { snprintf(buf, cap, ", in the branch of %s '%s'", e->type->name, e->name); return; }
    }
}

/* The peak air speed in each port against .options vport: once per port and run. */
static void port_speed(const ms_values *v, const ms_result *r, const char *variant, ms_diag *dg, unsigned char *told)
{
    const ms_design *ds = v->d;
    for (int j = 0; j < ds->portwatch.n; j++) {
        const ms_print *p = ds->portwatch.v[j];
        if (told && told[j]) continue;
        double m = 0;
        int at = -1;
        for (int k = 0; k < r->npts; k++) {
            double u = r->val[(size_t)k * (size_t)r->ncols + p->col0];
            if (u > m) m = u, at = k;
        }
        if (at < 0 || !(M_SQRT2 * m > ds->vport)) continue;
        const ms_elem *e = &v->el[p->elem];
        ms_warning(dg, &e->loc, "port '%s': the air speed reaches %.3g m/s peak at %.6g Hz%s%s, above vport=%g m/s, "
                   "where ports are heard (chuffing): a larger port area, or a lower drive", e->name, M_SQRT2 * m,
                   v->sweep.f[at], variant ? " in variant " : "", variant ? variant : "", ds->vport);
        if (told) told[j] = 1;
    }
}

void ms_ac_report(const ms_values *v, const ms_result *r, const char *variant, ms_diag *dg, unsigned char *told)
{
    port_speed(v, r, variant, dg, told);
    if (r->noderiv >= 0) {   /* once a run: the message is the same for every variant */
        const ms_elem *e = &v->el[r->noderiv];
        ms_warning(dg, &e->loc, "%s '%s' gives no frequency derivative (its values are a table of the sweep's points): "
                   "the group delays gd() of this deck come from neighbouring points of the sweep and depend on its "
                   "spacing, not exact", e->type->name, e->name);
    }
    const ms_loc *loc = &ms_design_sweep(v->d, v->ac)->loc;
    const char *in = variant ? " in variant " : "", *vn = variant ? variant : "";
    int nfail = 0, nnear = 0, ninacc = 0;
    for (int k = 0; k < r->npts; k++) {
        double f = v->sweep.f[k];
        if ((r->flag[k] & MS_PT_DC) && ++nfail <= 5) {
            const ms_elem *e = &v->el[r->where[k]];
            ms_error(dg, &e->loc, "%s '%s' has no finite value at 0 Hz%s%s: its impedance is singular at DC (start the "
                     "sweep above 0 Hz)", e->type->name, e->name, in, vn);
        } else if ((r->flag[k] & MS_PT_SINGULAR) && ++nfail <= 5)
            ms_error(dg, loc, "singular matrix at %.6g Hz%s%s: no solution printed for this point", f, in, vn);
        char at[160];
        if ((r->flag[k] & MS_PT_NEARSING) && ++nnear <= 5) {
            where_name(v, r->where[k], at, sizeof at);
            ms_warning(dg, loc, "matrix is nearly singular at %.6g Hz%s%s (rcond %.2g%s): results there are unreliable",
                       f, in, vn, r->rcond[k], at);
        }
        if ((r->flag[k] & MS_PT_INACCURATE) && !(r->flag[k] & MS_PT_SINGULAR) && ++ninacc <= 5) {
            where_name(v, (r->flag[k] & MS_PT_NEARSING) ? -1 : r->where[k], at, sizeof at);
            ms_warning(dg, loc, "inaccurate solution at %.6g Hz%s%s (backward error %.2g%s)", f, in, vn, r->berr[k], at);
        }
    }
    if (nfail > 5) ms_error(dg, loc, "%d more singular points%s%s", nfail - 5, in, vn);
    if (nnear > 5) ms_warning(dg, loc, "%d more nearly singular points%s%s", nnear - 5, in, vn);
    if (ninacc > 5) ms_warning(dg, loc, "%d more inaccurate points%s%s", ninacc - 5, in, vn);
}

int ms_ac_block_size(const ms_common *cm)
{
    return cm->block >= 1 && cm->block <= 1024 ? cm->block : MS_AC_BLOCK;
}

int ms_ac_solve(const ms_topo *t, ms_values *v, ms_result *r, int want_x, ms_common *cm)
{
    ms_topo_attach(t, v);
    memset(r, 0, sizeof *r);
    ms_result_init(r, v->d, t, v, want_x);
    int bs = ms_ac_block_size(cm), npts = v->sweep.n, nblocks = (npts + bs - 1) / bs;
#pragma omp parallel num_threads(ms_common_threads(cm))
    {
        ms_ac_work *w = ms_ac_work_new(t, cm);
#pragma omp for schedule(dynamic, 1)
        for (int b = 0; b < nblocks; b++) {
            int k1 = (b + 1) * bs;
            ms_ac_block(t, v, b * bs, k1 < npts ? k1 : npts, w, r);
        }
#pragma omp critical
        ms_ac_work_stats(w, cm);
        ms_ac_work_free(&w);
    }
    cm->st.variants++;
    ms_ac_finish(v, r);
    ms_ac_report(v, r, NULL, cm->d, NULL);
    return 0;
}
