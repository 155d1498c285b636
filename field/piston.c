/* Baffled circular pistons (formulas in piston.h). */
#include "piston.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "../util/specfun.h"
#include "../util/xalloc.h"

typedef struct pistons {
    fld_model base;
    fld_piston *p;
} pistons;

static const fld_sol_ops sol_ops;

double complex fld_piston_z(double a, double k, fld_medium med)
{
    double ka = k * a, z0 = med.rho * med.c / (M_PI * a * a);
    if (ka < 1e-4) return z0 * (ka * ka / 2 + I * 8 * ka / (3 * M_PI));
    return z0 * (1 - j1(2 * ka) / ka + I * ms_struve_h1(2 * ka) / ka);
}

/* Gauss-Legendre on [0, pi] in u for s = lo + (hi - lo)(1 - cos u)/2: an
 * integrand that behaves as a power (1/2, 3/2) of the distance to either end
 * becomes smooth in u. */
typedef struct cosmap {
    int n;
    double *s, *w;
} cosmap;

static void cosmap_make(cosmap *c, double lo, double hi, int n)
{
    double *x = ms_xmalloc(sizeof(double) * (size_t)n), *w = ms_xmalloc(sizeof(double) * (size_t)n);
    fld_gauss_legendre(n, x, w);
    c->n = n;
    c->s = x;
    c->w = w;
    for (int i = 0; i < n; i++) {
        double u = M_PI / 2 * (x[i] + 1);
        x[i] = lo + (hi - lo) * (1 - cos(u)) / 2;
        w[i] *= M_PI / 2 * (hi - lo) * sin(u) / 2;
    }
}

static void cosmap_free(cosmap *c)
{
    ms_free(c->s);
    ms_free(c->w);
}

/* The integral of e^{-jkR}/R over the disc (radius a, centre at distance rho
 * from the foot of the point, the point at height z): in polar coordinates
 * about the foot, R dR = s ds, and the circle of radius s meets the disc in
 * the angle Theta(s) = 2 acos((s^2 + rho^2 - a^2)/(2 s rho)) (2 pi while it
 * lies inside), so that
 *   integral = 2 pi (e^{-jkz} - e^{-jk R_in})/(jk) + integral over [|rho - a|, rho + a] of e^{-jkR} Theta(s) s/R ds,
 * R_in = sqrt(z^2 + (a - rho)^2) when the foot is inside the disc (else no
 * first term). Exact up to the quadrature of a smooth integrand. */
static double complex disc_green(double a, double rho, double z, double k)
{
    double complex g = 0;
    double lo = fabs(rho - a), hi = rho + a;
    if (rho < a) {
        double rin = hypot(z, a - rho), h = (rin - z) / 2;
        /* (e^{-jkz} - e^{-jk rin})/(jk) = e^{-jk(z + rin)/2} 2 sin(k h)/k: accurate as k -> 0 */
        g += 2 * M_PI * cexp(-I * k * (z + rin) / 2) * 2 * (k * h < 1e-8 ? h : sin(k * h) / k);
    }
    if (rho > 1e-14 * a) {
        int n = 12 + (int)ceil(1.5 * k * (hi - lo));
        cosmap c;
        cosmap_make(&c, lo, hi, n);
        for (int i = 0; i < n; i++) {
            double s = c.s[i], R = hypot(z, s);
            double ca = (s * s + rho * rho - a * a) / (2 * s * rho);
            double th = 2 * acos(fmax(-1, fmin(1, ca)));
            g += c.w[i] * th * s / R * cexp(-I * k * R);
        }
        cosmap_free(&c);
    }
    return g;
}

/* Area of the intersection of two discs of radii a, b whose centres are s apart. */
static double lens(double a, double b, double s)
{
    if (s >= a + b) return 0;
    if (s <= fabs(a - b)) return M_PI * fmin(a, b) * fmin(a, b);
    double ca = (s * s + a * a - b * b) / (2 * s * a), cb = (s * s + b * b - a * a) / (2 * s * b);
    double q = (-s + a + b) * (s + a - b) * (s - a + b) * (s + a + b);
    return a * a * acos(fmax(-1, fmin(1, ca))) + b * b * acos(fmax(-1, fmin(1, cb))) - 0.5 * sqrt(fmax(0, q));
}

/* The double integral of e^{-jk|x-y|}/|x-y| over two discs in one plane,
 * centres d apart (d > a + b): with z = x - y it is the integral of
 * e^{-jk|z|}/|z| times the area of D_a meeting D_b shifted by z, which
 * depends on s = |z - (c_a - c_b)| alone (the lens area):
 *   integral over s in [0, a + b] of lens(s) s ds, times the integral over
 *   the circle z = (c_a - c_b) + s e^{j psi} of e^{-jk|z|}/|z| d psi.
 * The circle integral is periodic and analytic (|z| >= d - s > 0): the
 * trapezoidal rule, with enough points for the strip of analyticity,
 * acosh((d^2 + s^2)/(2 d s)), and for the wave; the s integral by Gauss on
 * [0, |a - b|] (constant lens) and on the rest in the cos map (the lens
 * area meets both ends as a 3/2 power). */
static double complex disc_disc(double a, double b, double d, double k)
{
    double s_hi = a + b, s_mid = fabs(a - b);
    double sig = acosh((d * d + s_hi * s_hi) / (2 * d * s_hi));
    int npsi = 8 + (int)ceil(2 * k * s_hi + 36 / sig);
    double complex total = 0;
    for (int part = 0; part < 2; part++) {
        double lo = part ? s_mid : 0, hi = part ? s_hi : s_mid;
        if (hi <= lo) continue;
        int n = 10 + (int)ceil(1.5 * k * (hi - lo));
        cosmap c;
        if (part) cosmap_make(&c, lo, hi, n);
        else {
            c.n = n;
            c.s = ms_xmalloc(sizeof(double) * (size_t)n);
            c.w = ms_xmalloc(sizeof(double) * (size_t)n);
            fld_gauss_legendre(n, c.s, c.w);
            for (int i = 0; i < n; i++) {
                c.s[i] = lo + (hi - lo) * (c.s[i] + 1) / 2;
                c.w[i] *= (hi - lo) / 2;
            }
        }
        for (int i = 0; i < n; i++) {
            double s = c.s[i];
            double complex circ = 0;
            for (int j = 0; j < npsi; j++) {
                double ps = 2 * M_PI * j / npsi, R = sqrt(d * d + s * s + 2 * d * s * cos(ps));
                circ += cexp(-I * k * R) / R;
            }
            total += c.w[i] * lens(a, b, s) * s * circ * (2 * M_PI / npsi);
        }
        cosmap_free(&c);
    }
    return total;
}

static void ps_z(const fld_sol *s, double complex *Z)
{
    const pistons *m = (const pistons *)s->model;
    int n = m->base.nsrc;
    double k = s->k, rho = m->base.med.rho;
    for (int i = 0; i < n; i++) {
        const fld_piston *pi = &m->p[i];
        Z[(size_t)i * n + i] = fld_piston_z(pi->a, k, m->base.med);
        for (int j = i + 1; j < n; j++) {
            const fld_piston *pj = &m->p[j];
            double d = hypot(pi->x - pj->x, pi->y - pj->y), Si = M_PI * pi->a * pi->a, Sj = M_PI * pj->a * pj->a;
            double complex g = disc_disc(pi->a, pj->a, d, k);
            Z[(size_t)i * n + j] = Z[(size_t)j * n + i] = I * s->omega * rho / (2 * M_PI * Si * Sj) * g;
        }
    }
}

static int ps_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    const pistons *m = (const pistons *)s->model;
    int n = m->base.nsrc;
    double k = s->k, rho = m->base.med.rho;
    for (int q = 0; q < np; q++) {
        const double *x = xyz + 3 * q;
        if (x[2] < 0) {
            snprintf(err, errlen, "point (%g, %g, %g) m is behind the baffle (z < 0)", x[0], x[1], x[2]);
            return -1;
        }
        for (int j = 0; j < n; j++) {
            const fld_piston *pj = &m->p[j];
            double S = M_PI * pj->a * pj->a, rho_ax = hypot(x[0] - pj->x, x[1] - pj->y);
            p[(size_t)q * n + j] = I * s->omega * rho / (2 * M_PI * S) * disc_green(pj->a, rho_ax, x[2], k);
        }
    }
    return 0;
}

static void ps_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    const pistons *m = (const pistons *)s->model;
    int n = m->base.nsrc;
    double k = s->k, rho = m->base.med.rho;
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        double st = hypot(d[0], d[1]);
        for (int j = 0; j < n; j++) {
            const fld_piston *pj = &m->p[j];
            if (d[2] < 0) {
                p[(size_t)q * n + j] = 0;
                continue;
            }
            double u = k * pj->a * st, D = u < 1e-8 ? 1 - u * u / 8 : 2 * j1(u) / u;
            p[(size_t)q * n + j] = I * s->omega * rho / (2 * M_PI) * D * cexp(I * k * (d[0] * pj->x + d[1] * pj->y));
        }
    }
}

static void ps_sol_free(fld_sol *s) { ms_free(s); }

static const fld_sol_ops sol_ops = {ps_z, ps_pressure, ps_far, ps_sol_free};

static fld_sol *ps_solve(const fld_model *mb, double f, char *err, size_t errlen)
{
    fld_sol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(s, &sol_ops, mb, f);
    return s;
}

static void ps_free(fld_model *mb)
{
    pistons *m = (pistons *)mb;
    ms_free(m->p);
    ms_free(m);
}

static const fld_model_ops model_ops = {ps_solve, ps_free};

fld_model *fld_piston_new(const fld_piston *p, int n, fld_medium med, char *err, size_t errlen)
{
    if (n < 1) {
        snprintf(err, errlen, "a baffle needs at least one piston");
        return NULL;
    }
    double ext = 0;
    for (int i = 0; i < n; i++) {
        if (!(p[i].a > 0) || !isfinite(p[i].a) || !isfinite(p[i].x) || !isfinite(p[i].y)) {
            snprintf(err, errlen, "piston %d: radius %g m: must be positive", i + 1, p[i].a);
            return NULL;
        }
        for (int j = 0; j < i; j++)
            if (hypot(p[i].x - p[j].x, p[i].y - p[j].y) <= p[i].a + p[j].a) {
                snprintf(err, errlen, "pistons %d and %d overlap or touch", j + 1, i + 1);
                return NULL;
            }
        ext = fmax(ext, hypot(p[i].x, p[i].y) + p[i].a);
    }
    pistons *m = ms_xcalloc(1, sizeof *m);
    m->base.ops = &model_ops;
    m->base.med = med;
    m->base.nsrc = n;
    m->base.half_space = 1;
    m->base.radius = ext;
    m->p = ms_xmalloc(sizeof *m->p * (size_t)n);
    for (int i = 0; i < n; i++) m->p[i] = p[i];
    return &m->base;
}
