/* The solver-independent half of field.h: dispatch, power and directivity,
 * and the sweep over frequencies. */
#include "field.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

fld_sol *fld_solve(const fld_model *m, double f, char *err, size_t errlen)
{
    if (!(f > 0) || !isfinite(f)) {
        snprintf(err, errlen, "frequency %g Hz: must be positive", f);
        return NULL;
    }
    return m->ops->solve(m, f, err, errlen);
}

int fld_can_save(const fld_model *m) { return m->ops->load != NULL; }

size_t fld_sol_save(const fld_sol *s, void *b) { return s->ops->save ? s->ops->save(s, b) : 0; }

size_t fld_model_save_built(const fld_model *m, void *b) { return m->ops->save_built ? m->ops->save_built(m, b) : 0; }

int fld_model_load_built(fld_model *m, const void *b, size_t n, int threads, char *err, size_t errlen)
{
    if (!m->ops->load_built) {
        if (n == 0) return 0;
        snprintf(err, errlen, "this model keeps nothing built");
        return -1;
    }
    return m->ops->load_built(m, b, n, threads, err, errlen);
}

fld_sol *fld_sol_load(const fld_model *m, double f, const void *b, size_t n, int borrow, char *err, size_t errlen)
{
    if (!m->ops->load || !(f > 0) || !isfinite(f)) {
        snprintf(err, errlen, "%g Hz: no solution to load", f);
        return NULL;
    }
    return m->ops->load(m, f, b, n, borrow, err, errlen);
}

void fld_sol_init(fld_sol *s, const fld_sol_ops *ops, const fld_model *m, double f)
{
    s->ops = ops;
    s->model = m;
    s->f = f;
    s->omega = 2 * M_PI * f;
    s->k = s->omega / m->med.c;
}

void fld_sol_free(fld_sol *s)
{
    if (s) s->ops->free(s);
}

void fld_model_free(fld_model *m)
{
    if (m) m->ops->free(m);
}

void fld_z(const fld_sol *s, double complex *Z) { s->ops->z(s, Z); }

int fld_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    return s->ops->pressure(s, np, xyz, p, err, errlen);
}

void fld_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    double *u = ms_xmalloc(sizeof(double) * 3 * (size_t)(nd > 0 ? nd : 1));
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; c++) u[3 * q + c] = n > 0 ? d[c] / n : 0;
    }
    s->ops->far(s, nd, u, p);
    ms_free(u);
}

void fld_point(double r, double theta_deg, double phi_deg, double xyz[3])
{
    double t = theta_deg * M_PI / 180, p = phi_deg * M_PI / 180;
    xyz[0] = r * sin(t) * cos(p);
    xyz[1] = r * sin(t) * sin(p);
    xyz[2] = r * cos(t);
}

double fld_power(const fld_sol *s, const double complex *a)
{
    int n = s->model->nsrc;
    double complex *Z = ms_xmalloc(sizeof *Z * (size_t)n * (size_t)n), acc = 0;
    fld_z(s, Z);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) acc += conj(a[i]) * Z[(size_t)i * n + j] * a[j];
    ms_free(Z);
    return 0.5 * creal(acc);
}

void fld_gauss_legendre(int n, double *x, double *w)
{
    for (int i = 0; i < (n + 1) / 2; i++) {
        double z = cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1;
        for (int it = 0; it < 100; it++) {
            double p0 = 1, p1 = z;       /* P_{k-1}, P_k up to k = n */
            for (int k = 2; k <= n; k++) {
                double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (z * p1 - p0) / (z * z - 1);
            double dz = p1 / dp;
            z -= dz;
            if (fabs(dz) < 1e-15) break;
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
    }
}

double fld_power_far(const fld_sol *s, const double complex *a, int nt)
{
    const fld_model *m = s->model;
    int n = m->nsrc;
    if (nt <= 0) nt = (int)ceil(s->k * m->radius) + 12;
    int nphi = 2 * nt, nd = nt * nphi;
    double *x = ms_xmalloc(sizeof(double) * (size_t)nt), *w = ms_xmalloc(sizeof(double) * (size_t)nt);
    double *dir = ms_xmalloc(sizeof(double) * 3 * (size_t)nd), *wd = ms_xmalloc(sizeof(double) * (size_t)nd);
    fld_gauss_legendre(nt, x, w);
    for (int i = 0; i < nt; i++) {
        /* cos(theta) over [-1, 1], or [0, 1] for the half space */
        double mu = m->half_space ? 0.5 * (x[i] + 1) : x[i], wm = m->half_space ? 0.5 * w[i] : w[i];
        double st = sqrt(fmax(0, 1 - mu * mu));
        for (int j = 0; j < nphi; j++) {
            double ph = 2 * M_PI * j / nphi;
            double *d = dir + 3 * ((size_t)i * nphi + j);
            d[0] = st * cos(ph);
            d[1] = st * sin(ph);
            d[2] = mu;
            wd[(size_t)i * nphi + j] = wm * 2 * M_PI / nphi;
        }
    }
    double complex *F = ms_xmalloc(sizeof *F * (size_t)nd * (size_t)n);
    s->ops->far(s, nd, dir, F);
    double P = 0;
    for (int q = 0; q < nd; q++) {
        double complex v = 0;
        for (int j = 0; j < n; j++) v += a[j] * F[(size_t)q * n + j];
        P += wd[q] * (creal(v) * creal(v) + cimag(v) * cimag(v));
    }
    ms_free(x);
    ms_free(w);
    ms_free(dir);
    ms_free(wd);
    ms_free(F);
    return P / (2 * m->med.rho * m->med.c);
}

double fld_di(const fld_sol *s, const double complex *a, const double dir[3], double P)
{
    int n = s->model->nsrc;
    double complex *F = ms_xmalloc(sizeof *F * (size_t)n), v = 0;
    fld_far(s, 1, dir, F);
    for (int j = 0; j < n; j++) v += a[j] * F[j];
    ms_free(F);
    double inten = (creal(v) * creal(v) + cimag(v) * cimag(v)) / (2 * s->model->med.rho * s->model->med.c);
    return 10 * log10(4 * M_PI * inten / P);
}

static int by_f_desc(const void *a, const void *b, void *ctx)
{
    const double *f = ctx;
    int i = *(const int *)a, j = *(const int *)b;
    if (f[i] != f[j]) return f[i] < f[j] ? 1 : -1;
    return i - j;
}

int fld_sweep(const fld_model *m, const double *f, int nf, int threads,
              void (*each)(const fld_sol *s, int k, void *ctx), void *ctx, char *err, size_t errlen)
{
    return fld_sweep_keep(m, f, nf, threads, each, ctx, NULL, err, errlen);
}

/* Frequency k of a sweep: solved, handed to each, kept or freed. */
static void sweep_one(const fld_model *m, const double *f, int k, void (*each)(const fld_sol *, int, void *), void *ctx,
                      fld_sol **keep, int *bad, char (*msg)[256])
{
    fld_sol *s = fld_solve(m, f[k], msg[k], sizeof msg[k]);
    if (!s) { bad[k] = 1; return; }
    if (each) each(s, k, ctx);
    if (keep) keep[k] = s;
    else fld_sol_free(s);
}

int fld_sweep_keep(const fld_model *m, const double *f, int nf, int threads,
                   void (*each)(const fld_sol *s, int k, void *ctx), void *ctx, fld_sol **keep, char *err,
                   size_t errlen)
{
    if (nf <= 0) return 0;
    int *order = ms_xmalloc(sizeof(int) * (size_t)nf), *bad = ms_xcalloc((size_t)nf, sizeof(int));
    char (*msg)[256] = ms_xcalloc((size_t)nf, sizeof *msg);
    for (int k = 0; k < nf; k++) order[k] = k;
    /* the highest frequencies (the finest meshes) first: the threads end together */
    qsort_r(order, (size_t)nf, sizeof(int), by_f_desc, (void *)f);
    if (threads <= 1)   /* no OpenMP region: a library call's out of memory unwinds through its frames only */
        for (int i = 0; i < nf; i++) sweep_one(m, f, order[i], each, ctx, keep, bad, msg);
    else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (int i = 0; i < nf; i++) sweep_one(m, f, order[i], each, ctx, keep, bad, msg);
    }
    int rc = 0;
    for (int k = 0; k < nf; k++)
        if (bad[k]) {
            snprintf(err, errlen, "%s", msg[k]);
            rc = -1;
            break;
        }
    ms_free(order);
    ms_free(bad);
    ms_free(msg);
    return rc;
}
