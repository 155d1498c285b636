/* The sphere's series (formulas in sphere.h). */
#include "sphere.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "../util/xalloc.h"
#include "sphfun.h"

#define TOL 1e-12
#define NMAX 16000000

typedef struct sphere {
    fld_model base;
    double R;
    double (*ax)[3];
    double *alpha, *S;      /* half-angle, area */
} sphere;

typedef struct sphere_sol {
    fld_sol base;
} sphere_sol;

static const fld_sol_ops sol_ops;

double fld_cap_alpha(double R, double a) { return asin(fmin(1.0, a / R)); }

/* I_n = integral of P_n over [cos alpha, 1], from (1 - mu^2) P_n' = n (n+1) / (2n+1) (P_{n-1} - P_{n+1}):
 * I_n = sin^2(alpha) P_n'(mu) / (n (n+1)), I_0 = 2 sin^2(alpha/2), free of the
 * cancellation of P_{n-1} - P_{n+1} near mu = 1 (a small cap); P_n' by
 * P'_{n+1} = P'_{n-1} + (2n+1) P_n. */
typedef struct capcoef {
    fld_legendre l;
    double d1, d;           /* P'_{n-1}, P'_n */
    double s2, i0;
} capcoef;

static void cap_start(capcoef *c, double alpha)
{
    fld_legendre_start(&c->l, cos(alpha));
    c->d1 = 0;
    c->d = 0;
    c->s2 = sin(alpha) * sin(alpha);
    c->i0 = 2 * sin(alpha / 2) * sin(alpha / 2);
}

static double cap_In(const capcoef *c)
{
    int n = c->l.n;
    return n == 0 ? c->i0 : c->s2 * c->d / ((double)n * (n + 1));
}

static void cap_next(capcoef *c)
{
    int n = c->l.n;
    double dn = n == 0 ? 1 : c->d1 + (2 * n + 1) * c->l.p;   /* P'_{n+1} */
    c->d1 = c->d;
    c->d = dn;
    fld_legendre_next(&c->l);
}

/* The pressure's series falls geometrically off the surface (as (R/r)^n):
 * stop when the tail, estimated from the last block of 64 terms as if they
 * fell as n^-2 (a safe bound), is below TOL of the sum. */
typedef struct tail {
    double block;
    int count;
} tail;

static int tail_done(tail *t, double term_abs, double sum_abs, int n, int nmin)
{
    t->block += term_abs;
    if (++t->count < 64) return 0;
    int done = n > nmin && t->block * n / 64 <= TOL * sum_abs;
    t->block = 0;
    t->count = 0;
    return done;
}

/* The impedance series: its terms fall as n^-3 (a cap's I_n ~ n^-3/2 beyond
 * n ~ 1/alpha), the tail as N^-2. Partial sums S(N) at N, 2N, 4N, ... and the
 * remainder fitted as a/N^2 + b/N^3 through three of them (Richardson); the
 * oscillating part of the terms leaves an error ~ 1/(alpha N^3). Stops when
 * two successive extrapolations agree to TOL. */
static double complex z_series(const sphere *m, int i, int j, double x)
{
    double cg = m->ax[i][0] * m->ax[j][0] + m->ax[i][1] * m->ax[j][1] + m->ax[i][2] * m->ax[j][2];
    capcoef li, lj;
    fld_legendre lg;
    fld_hankel h;
    cap_start(&li, m->alpha[i]);
    cap_start(&lj, m->alpha[j]);
    fld_legendre_start(&lg, fmax(-1, fmin(1, cg)));
    fld_hankel_start(&h, x);
    double re = 0, im = 0;
    double amin = fmin(m->alpha[i], m->alpha[j]);
    long next = (long)(2 * x + 64 + fmin(64 / amin, 1e6));
    double complex S[3] = {0, 0, 0}, E = 0, Eprev = 0;
    int ncheck = 0;
    for (long n = 0; n < NMAX; n++) {
        if (n == next) {
            S[0] = S[1];
            S[1] = S[2];
            S[2] = re + I * im;
            if (++ncheck >= 3) {
                double complex D1 = S[1] - S[0], D2 = S[2] - S[1];
                double complex b = 16.0 / 7 * (D1 - 4 * D2), a = 4.0 / 3 * (D1 - 7.0 / 8 * b);
                E = S[2] + a / 16 + b / 64;
                if (ncheck >= 4 && cabs(E - Eprev) <= TOL * cabs(E)) return E;
                Eprev = E;
            }
            next *= 2;
        }
        double complex hd = fld_hankel_h_over_dh(&h);
        double c = (2 * n + 1) * 0.5 * cap_In(&li) * cap_In(&lj) * lg.p;
        double a2 = creal(hd) * creal(hd) + cimag(hd) * cimag(hd);
        re += c * a2 * h.q;     /* -j hd = Im hd - j Re hd, Im hd = |hd|^2 q exactly */
        im -= c * creal(hd);
        cap_next(&li);
        cap_next(&lj);
        fld_legendre_next(&lg);
        fld_hankel_next(&h);
    }
    return ncheck >= 3 ? E : re + I * im;
}

static void sph_z(const fld_sol *s, double complex *Z)
{
    const sphere *m = (const sphere *)s->model;
    int n = m->base.nsrc;
    double x = s->k * m->R, rho_c = m->base.med.rho * m->base.med.c;
    for (int i = 0; i < n; i++)
        for (int j = i; j < n; j++) {
            double f = rho_c * 2 * M_PI * m->R * m->R / (m->S[i] * m->S[j]);
            Z[(size_t)i * n + j] = Z[(size_t)j * n + i] = f * z_series(m, i, j, x);
        }
}

static int sph_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    const sphere *m = (const sphere *)s->model;
    int n = m->base.nsrc;
    double R = m->R, k = s->k, rho_c = m->base.med.rho * m->base.med.c;
    for (int q = 0; q < np; q++) {
        double d[3] = {xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2] + R};
        double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(r >= R * (1 - 1e-12))) {
            snprintf(err, errlen, "point (%g, %g, %g) m is inside the sphere (radius %g m, centre (0, 0, %g))",
                     xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2], R, -R);
            return -1;
        }
        r = fmax(r, R);
        for (int j = 0; j < n; j++) {
            double cg = (d[0] * m->ax[j][0] + d[1] * m->ax[j][1] + d[2] * m->ax[j][2]) / r;
            capcoef lc;
            fld_legendre lg;
            fld_hankel hR, hr;
            cap_start(&lc, m->alpha[j]);
            fld_legendre_start(&lg, fmax(-1, fmin(1, cg)));
            fld_hankel_start(&hR, k * R);
            fld_hankel_start(&hr, k * r);
            double complex g = R / r * cexp(-I * k * (r - R)), sum = 0;   /* h_n(kr)/h_n(kR) */
            tail t = {0, 0};
            for (int nn = 0; nn < NMAX / 16; nn++) {
                double complex term = (2 * nn + 1) * 0.5 * cap_In(&lc) * lg.p * fld_hankel_h_over_dh(&hR) * g;
                sum += term;
                if (tail_done(&t, cabs(term), cabs(sum), nn, (int)(2 * k * R) + 20)) break;
                cap_next(&lc);
                fld_legendre_next(&lg);
                fld_hankel_next(&hR);
                fld_hankel_next(&hr);
                g *= hr.rho / hR.rho;
            }
            p[(size_t)q * n + j] = -I * rho_c / m->S[j] * sum;
        }
    }
    return 0;
}

static void sph_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    const sphere *m = (const sphere *)s->model;
    int n = m->base.nsrc;
    double R = m->R, k = s->k, x = k * R, rho_c = m->base.med.rho * m->base.med.c;
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        /* phase reference moved from the centre (0, 0, -R) to the origin */
        double complex shift = cexp(-I * k * R * d[2]);
        for (int j = 0; j < n; j++) {
            double cg = d[0] * m->ax[j][0] + d[1] * m->ax[j][1] + d[2] * m->ax[j][2];
            capcoef lc;
            fld_legendre lg;
            fld_hankel h;
            cap_start(&lc, m->alpha[j]);
            fld_legendre_start(&lg, fmax(-1, fmin(1, cg)));
            fld_hankel_start(&h, x);
            double complex sum = 0, jn = I;     /* j^{n+1} */
            for (int nn = 0; nn < NMAX; nn++) {
                double complex hd = fld_hankel_h_over_dh(&h);
                sum += (2 * nn + 1) * 0.5 * cap_In(&lc) * lg.p * hd * jn * h.inv_h;
                /* beyond n ~ x the terms fall faster than geometrically (1/h_n); bound them by |P| <= 1, |I_n| <= 2/(2n+1) */
                if (nn > x + 5 && cabs(hd * h.inv_h) <= 1e-17 * cabs(sum)) break;
                cap_next(&lc);
                fld_legendre_next(&lg);
                fld_hankel_next(&h);
                jn *= I;
            }
            p[(size_t)q * n + j] = -I * rho_c / (k * m->S[j]) * sum * shift;
        }
    }
}

static void sph_sol_free(fld_sol *s) { ms_free(s); }

static const fld_sol_ops sol_ops = {sph_z, sph_pressure, sph_far, sph_sol_free};

static fld_sol *sph_solve(const fld_model *mb, double f, char *err, size_t errlen)
{
    sphere_sol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(&s->base, &sol_ops, mb, f);
    return &s->base;
}

static void sph_free(fld_model *mb)
{
    sphere *m = (sphere *)mb;
    ms_free(m->ax);
    ms_free(m->alpha);
    ms_free(m->S);
    ms_free(m);
}

static const fld_model_ops model_ops = {sph_solve, sph_free};

fld_model *fld_sphere_new(double R, const fld_cap *cap, int n, fld_medium med, char *err, size_t errlen)
{
    if (!(R > 0) || !isfinite(R)) {
        snprintf(err, errlen, "sphere radius %g m: must be positive", R);
        return NULL;
    }
    if (n < 1) {
        snprintf(err, errlen, "a sphere needs at least one cap");
        return NULL;
    }
    sphere *m = ms_xcalloc(1, sizeof *m);
    m->base.ops = &model_ops;
    m->base.med = med;
    m->base.nsrc = n;
    m->base.radius = 2 * R;     /* the body reaches 2R from the front pole */
    m->R = R;
    m->ax = ms_xmalloc(sizeof *m->ax * (size_t)n);
    m->alpha = ms_xmalloc(sizeof(double) * (size_t)n);
    m->S = ms_xmalloc(sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++) {
        const double *d = cap[i].dir;
        double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(l > 0) || !isfinite(l) || !(cap[i].alpha > 0) || !(cap[i].alpha <= M_PI)) {
            snprintf(err, errlen, "cap %d: needs a nonzero axis and a half-angle in (0, pi] (got %g rad)", i + 1,
                     cap[i].alpha);
            sph_free(&m->base);
            return NULL;
        }
        for (int c = 0; c < 3; c++) m->ax[i][c] = d[c] / l;
        m->alpha[i] = cap[i].alpha;
        /* 1 - cos(alpha) = 2 sin^2(alpha/2): exact for small caps */
        m->S[i] = 4 * M_PI * R * R * sin(cap[i].alpha / 2) * sin(cap[i].alpha / 2);
        for (int j = 0; j < i; j++) {
            double cg = m->ax[i][0] * m->ax[j][0] + m->ax[i][1] * m->ax[j][1] + m->ax[i][2] * m->ax[j][2];
            double gap = acos(fmax(-1, fmin(1, cg))) - cap[i].alpha - cap[j].alpha;
            if (gap < -1e-12) {
                snprintf(err, errlen, "caps %d and %d overlap (%.4g degrees)", j + 1, i + 1, -gap * 180 / M_PI);
                sph_free(&m->base);
                return NULL;
            }
        }
    }
    return &m->base;
}
