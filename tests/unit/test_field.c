/* The sound-field solvers (field/) against closed forms, each reference
 * written here independently of the code under test: its own Legendre
 * polynomials, spherical Hankel functions from their explicit finite sums,
 * quadrature from tabulated Gauss-Legendre points, the Struve function from
 * its integral. The long studies (the BEM to ka = 10, convergence, speed)
 * are in bench/field; docs/radiation.md has their figures. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../../field/bem.h"
#include "../../field/edge.h"
#include "../../field/mesher.h"
#include "../../field/piston.h"
#include "../../field/rayleigh.h"
#include "../../field/sphere.h"
#include "../../field/spin.h"
#include "unit.h"

static const fld_medium AIR = {1.2041, 343.21};

/* ---- references --------------------------------------------------------- */

/* 8-point Gauss-Legendre (Abramowitz & Stegun, Table 25.4), composite over n panels of [a, b] */
static const double GL8X[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
static const double GL8W[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

typedef double (*realfn)(double t, const void *ctx);
static double quad(realfn f, const void *ctx, double a, double b, int panels)
{
    double s = 0, h = (b - a) / panels;
    for (int p = 0; p < panels; p++) {
        double m = a + (p + 0.5) * h;
        for (int i = 0; i < 4; i++)
            s += GL8W[i] * (f(m - GL8X[i] * h / 2, ctx) + f(m + GL8X[i] * h / 2, ctx));
    }
    return s * h / 2;
}

static double legendre(int n, double x)
{
    double p0 = 1, p1 = x;
    if (n == 0) return 1;
    for (int k = 1; k < n; k++) {
        double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
        p0 = p1;
        p1 = p2;
    }
    return p1;
}

/* h_n(x) = j^{n+1} (e^{-jx}/x) sum_{m=0}^{n} (n+m)! / (m! (n-m)!) (1/(2jx))^m  (h = j_n - j y_n),
 * in long double: in range up to n = 400 for x >= 0.3 */
static long double complex hankel2l(int n, long double x)
{
    long double complex s = 0, t = 1;
    for (int m = 0; m <= n; m++) {
        s += t;
        t *= (long double)(n + m + 1) * (n - m) / (m + 1) / (2 * I * x);
    }
    return cpowl(I, n + 1) * cexpl(-I * x) / x * s;
}
static double complex hankel2(int n, double x) { return (double complex)hankel2l(n, x); }
static double complex dhankel2(int n, double x)
{
    long double complex d = n == 0 ? -hankel2l(1, x) : hankel2l(n - 1, x) - (n + 1) / (long double)x * hankel2l(n, x);
    return (double complex)d;
}
/* h_n(x)/h_n'(x) */
static double complex hd_ratio(int n, double x)
{
    long double complex h = hankel2l(n, x);
    long double complex d = n == 0 ? -hankel2l(1, x) : hankel2l(n - 1, x) - (n + 1) / (long double)x * h;
    return (double complex)(h / d);
}

/* I_n = integral of P_n(mu) over mu in [cos alpha, 1], as an integral over the polar angle, n = 0..N:
 * 80 panels of 8 Gauss points, every P_n at each point by its recurrence */
static void cap_In(double alpha, int N, double *In)
{
    const int panels = 80;
    double h = alpha / panels;
    for (int n = 0; n <= N; n++) In[n] = 0;
    for (int p = 0; p < panels; p++)
        for (int g = 0; g < 8; g++) {
            double t = (p + 0.5) * h + (g < 4 ? -GL8X[g] : GL8X[g - 4]) * h / 2, w = GL8W[g % 4] * h / 2 * sin(t);
            double x = cos(t), p0 = 1, p1 = x;
            In[0] += w;
            for (int n = 1; n <= N; n++) {
                In[n] += w * p1;
                double p2 = ((2 * n + 1) * x * p1 - n * p0) / (n + 1);
                p0 = p1;
                p1 = p2;
            }
        }
}

/* Pressure of a cap (half-angle alpha, on the z axis of a sphere centred at 0) at (r, theta) per unit
 * volume velocity: -j rho c sum u_n P_n(cos theta) h_n(kr)/h_n'(kR), u_n = (2n+1)/2 I_n / S. */
static double complex ref_cap_p(double R, double alpha, double k, double r, double theta, int N)
{
    double S = 2 * M_PI * R * R * (1 - cos(alpha)), In[401];
    double complex s = 0;
    cap_In(alpha, N, In);
    for (int n = 0; n <= N; n++)
        s += (2 * n + 1) / 2.0 * In[n] / S * legendre(n, cos(theta)) * hankel2(n, k * r) / dhankel2(n, k * R);
    return -I * AIR.rho * AIR.c * s;
}
/* r e^{jkr} p, the phase referred to the sphere's centre */
static double complex ref_cap_far(double R, double alpha, double k, double theta, int N)
{
    double S = 2 * M_PI * R * R * (1 - cos(alpha)), In[401];
    double complex s = 0;
    cap_In(alpha, N, In);
    for (int n = 0; n <= N; n++)
        s += (2 * n + 1) / 2.0 * In[n] / S * legendre(n, cos(theta)) * cpow(I, n + 1) / k / dhankel2(n, k * R);
    return -I * AIR.rho * AIR.c * s;
}
/* Z_ij of two caps whose axes make the angle gamma: the series to N = 200 and N = 400, its
 * remainder (~ N^-2 for a self term) removed by Richardson's extrapolation */
static double complex ref_cap_z(double R, double ai, double aj, double gamma, double k)
{
    double Si = 2 * M_PI * R * R * (1 - cos(ai)), Sj = 2 * M_PI * R * R * (1 - cos(aj));
    double Ii[401], Ij[401];
    cap_In(ai, 400, Ii);
    cap_In(aj, 400, Ij);
    double complex s = 0, s200 = 0;
    for (int n = 0; n <= 400; n++) {
        s += (2 * n + 1) / 2.0 * Ii[n] * Ij[n] * legendre(n, cos(gamma)) * hd_ratio(n, k * R);
        if (n == 200) s200 = s;
    }
    s += (s - s200) / 3;
    return -I * AIR.rho * AIR.c * 2 * M_PI * R * R / (Si * Sj) * s;
}

/* the larger of two errors, NaN counting as infinitely large */
static double worse(double w, double e) { return isnan(e) ? INFINITY : fmax(w, e); }
static double cerr(double complex got, double complex want) { return cabs(got - want) / cabs(want); }

/* ---- 1. the sphere's series ---------------------------------------------- */
static void test_sphere(void)
{
    char err[256] = "";
    const double R = 0.1, rc = AIR.rho * AIR.c;

    /* pulsating sphere (cap of half-angle pi): p = rho c u (R/r) jkR/(1 + jkR) e^{-jk(r-R)},
     * Z = rho c/(4 pi R^2) jkR/(1 + jkR) */
    {
        fld_cap cap = {{0, 0, 1}, M_PI};
        fld_model *m = fld_sphere_new(R, &cap, 1, AIR, err, sizeof err);
        CHECK("sph.pulsating.model", m != NULL, "%s", err);
        static const double kR[4] = {0.01, 1, 5, 40};
        double worst_p = 0, worst_z = 0, worst_f = 0;
        for (int i = 0; m && i < 4; i++) {
            double k = kR[i] / R, f = k * AIR.c / (2 * M_PI), S = 4 * M_PI * R * R;
            fld_sol *s = fld_solve(m, f, err, sizeof err);
            double complex Z, want = rc / S * I * k * R / (1 + I * k * R);
            fld_z(s, &Z);
            worst_z = worse(worst_z, cerr(Z, want));
            double xyz[3][3] = {{0, 0, 0.05}, {0.3, 0.2, -0.1}, {0, 0, -1.2}};   /* from the pole: centre at (0,0,-R) */
            double complex p[3];
            if (fld_pressure(s, 3, &xyz[0][0], p, err, sizeof err)) worst_p = INFINITY;
            for (int q = 0; q < 3; q++) {
                double r = sqrt(xyz[q][0] * xyz[q][0] + xyz[q][1] * xyz[q][1] + (xyz[q][2] + R) * (xyz[q][2] + R));
                double complex w = rc / S * (R / r) * I * k * R / (1 + I * k * R) * cexp(-I * k * (r - R));
                worst_p = worse(worst_p, cerr(p[q], w));
            }
            double dir[3] = {0.6, 0, 0.8};
            double complex F, wf = rc / S * R * I * k * R / (1 + I * k * R) * cexp(I * k * R) * cexp(-I * k * R * 0.8);
            fld_far(s, 1, dir, &F);
            worst_f = worse(worst_f, cerr(F, wf));
            fld_sol_free(s);
        }
        CHECK("sph.pulsating.z", worst_z < 1e-12, "worst relative error %g", worst_z);
        CHECK("sph.pulsating.p", worst_p < 1e-12, "worst relative error %g", worst_p);
        CHECK("sph.pulsating.far", worst_f < 1e-12, "worst relative error %g", worst_f);
        fld_model_free(m);
    }

    /* point source on a sphere (Morse & Ingard 7.2): p = -j rho c U/(4 pi R^2) sum (2n+1) P_n h_n(kr)/h_n'(kR),
     * the limit of a cap of vanishing size at fixed volume velocity */
    {
        fld_cap cap = {{0, 0, 1}, 1e-5};
        fld_model *m = fld_sphere_new(R, &cap, 1, AIR, err, sizeof err);
        static const double kR[3] = {0.5, 3, 10};
        double worst = 0;
        for (int i = 0; i < 3; i++) {
            double k = kR[i] / R, r = 2 * R;
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            for (int t = 0; t <= 180; t += 45) {
                double th = t * M_PI / 180, xyz[3] = {r * sin(th), 0, r * cos(th) - R};
                double complex p, want = 0;
                fld_pressure(s, 1, xyz, &p, err, sizeof err);
                for (int n = 0; n <= 60; n++)
                    want += (2 * n + 1) * legendre(n, cos(th)) * hankel2(n, k * r) / dhankel2(n, k * R);
                want *= -I * rc / (4 * M_PI * R * R);
                worst = worse(worst, cerr(p, want));
            }
            fld_sol_free(s);
        }
        CHECK("sph.point.p", worst < 1e-7, "worst relative error %g", worst);
        fld_model_free(m);
    }

    /* a cap of 40 degrees: pressure on and off axis at r = 3R, far field, self impedance */
    {
        double alpha = 40 * M_PI / 180;
        fld_cap cap = {{0, 0, 1}, alpha};
        fld_model *m = fld_sphere_new(R, &cap, 1, AIR, err, sizeof err);
        static const double kR[4] = {0.3, 1, 3, 8};
        double wp = 0, wf = 0, wz = 0;
        for (int i = 0; i < 4; i++) {
            double k = kR[i] / R, r = 3 * R;
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            for (int t = 0; t <= 180; t += 30) {
                double th = t * M_PI / 180, xyz[3] = {0, r * sin(th), r * cos(th) - R}, d[3] = {0, sin(th), cos(th)};
                double complex p, F;
                fld_pressure(s, 1, xyz, &p, err, sizeof err);
                wp = worse(wp, cerr(p, ref_cap_p(R, alpha, k, r, th, 60)));
                fld_far(s, 1, d, &F);
                wf = worse(wf, cerr(F, ref_cap_far(R, alpha, k, th, 60) * cexp(-I * k * R * cos(th))));
            }
            double complex Z;
            fld_z(s, &Z);
            wz = worse(wz, cerr(Z, ref_cap_z(R, alpha, alpha, 0, k)));
            fld_sol_free(s);
        }
        CHECK("sph.cap.p", wp < 1e-9, "worst relative error %g", wp);
        CHECK("sph.cap.far", wf < 1e-9, "worst relative error %g", wf);
        CHECK("sph.cap.z", wz < 1e-6, "worst relative error %g", wz);
        fld_model_free(m);
    }

    /* the cap's self impedance at the limits: kR -> 0, a monopole (Re Z = rho c k^2 / (4 pi));
     * ka -> infinity, rho c / S */
    {
        double alpha = 0.3, S = 2 * M_PI * R * R * (1 - cos(alpha));
        fld_cap cap = {{0, 0, 1}, alpha};
        fld_model *m = fld_sphere_new(R, &cap, 1, AIR, err, sizeof err);
        double k = 1e-3 / R;
        fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
        double complex Z;
        fld_z(s, &Z);
        CHECK_CLOSE("sph.cap.z.lowka", creal(Z), rc * k * k / (4 * M_PI), 1e-5);
        fld_sol_free(s);
        k = 3000 / R;
        s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
        fld_z(s, &Z);
        CHECK("sph.cap.z.highka", cabs(Z * S / rc - 1) < 0.02, "Z S / rho c = %g %+gj at ka = %g", creal(Z * S / rc),
              cimag(Z * S / rc), k * R * sin(alpha));
        fld_sol_free(s);
        fld_model_free(m);
    }

    /* two caps at 90 degrees: the mutual impedance, and the power of the pair from Z against the
     * power through a sphere far away (the test's own quadrature over the far field) */
    {
        fld_cap cap[2] = {{{0, 0, 1}, 0.5}, {{1, 0, 0}, 0.25}};
        fld_model *m = fld_sphere_new(R, cap, 2, AIR, err, sizeof err);
        double worst = 0, wpow = 0;
        for (int i = 0; i < 3; i++) {
            double k = (i == 0 ? 0.5 : i == 1 ? 2 : 6) / R;
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            double complex Z[4];
            fld_z(s, Z);
            worst = worse(worst, cerr(Z[1], ref_cap_z(R, 0.5, 0.25, M_PI / 2, k)));
            worst = worse(worst, cerr(Z[2], Z[1]));
            double complex a[2] = {1, 0.7 * cexp(0.4 * I)};
            double P = 0;
            const int nph = 96;
            /* theta by composite Gauss (12 panels of 8), phi by the trapezoidal rule */
            for (int pnl = 0; pnl < 12; pnl++)
                for (int g = 0; g < 8; g++) {
                    double h = M_PI / 12, mid = (pnl + 0.5) * h, xg = g < 4 ? -GL8X[g] : GL8X[g - 4];
                    double wg = GL8W[g < 4 ? g : g - 4] * h / 2, th = mid + xg * h / 2;
                    for (int ip = 0; ip < nph; ip++) {
                        double ph = 2 * M_PI * ip / nph, d[3] = {sin(th) * cos(ph), sin(th) * sin(ph), cos(th)};
                        double complex F[2];
                        fld_far(s, 1, d, F);
                        double complex v = a[0] * F[0] + a[1] * F[1];
                        P += wg * sin(th) * 2 * M_PI / nph * (creal(v) * creal(v) + cimag(v) * cimag(v));
                    }
                }
            P /= 2 * rc;
            wpow = worse(wpow, fabs(fld_power(s, a) / P - 1));
            fld_sol_free(s);
        }
        CHECK("sph.mutual.z", worst < 1e-6, "worst relative error %g", worst);
        CHECK("sph.mutual.power", wpow < 1e-9, "worst relative error %g", wpow);
        fld_model_free(m);
    }

    /* bad input */
    {
        fld_cap cap[2] = {{{0, 0, 1}, 0.5}, {{0, 0.3, 1}, 0.25}};
        CHECK("sph.overlap", fld_sphere_new(R, cap, 2, AIR, err, sizeof err) == NULL && strstr(err, "overlap"), "%s",
              err);
        fld_cap one = {{0, 0, 1}, 0.5};
        fld_model *m = fld_sphere_new(R, &one, 1, AIR, err, sizeof err);
        fld_sol *s = fld_solve(m, 1000, err, sizeof err);
        double in[3] = {0, 0, -0.05};
        double complex p;
        CHECK("sph.inside", fld_pressure(s, 1, in, &p, err, sizeof err) == -1 && strstr(err, "inside"), "%s", err);
        fld_sol_free(s);
        fld_model_free(m);
    }
}

/* ---- 2. baffled pistons ----------------------------------------------------- */

/* Struve H1(x) = (2x/pi) integral_0^1 sqrt(1 - t^2) sin(xt) dt, t = sin u (Abramowitz & Stegun 12.1.7) */
typedef struct { double x; } xctx;
static double struve_integrand(double u, const void *c)
{
    double x = ((const xctx *)c)->x;
    return cos(u) * cos(u) * sin(x * sin(u));
}
static double struve_h1(double x)
{
    xctx c = {x};
    return 2 * x / M_PI * quad(struve_integrand, &c, 0, M_PI / 2, 40 + (int)x);
}

/* Mutual impedance of two baffled pistons, centres d apart, per unit volume velocities, from the
 * plane-wave (Sommerfeld) form of the Rayleigh kernel at z = 0,
 * e^{-jkr}/r = integral_0^inf J0(kappa r) kappa/mu d kappa, mu = sqrt(kappa^2 - k^2) (= j sqrt(k^2 - kappa^2)
 * below k), averaged over both discs by Graf's theorem:
 * Z12 = j w rho/(2 pi) integral_0^inf [2 J1(kappa a)/(kappa a)] [2 J1(kappa b)/(kappa b)] J0(kappa d) kappa/mu d kappa. */
typedef struct { double a, b, d, k; int part; } mctx;
static double jinc(double x) { return x < 1e-8 ? 1 : 2 * j1(x) / x; }
static double mut_re(double t, const void *v)
{
    const mctx *m = v;
    double kap, w;
    if (m->part == 0) { kap = m->k * sin(t); w = m->k * sin(t); }     /* kappa dkappa/mu = -j k sin t dt */
    else if (m->part == 1) { kap = m->k * cosh(t); w = m->k * cosh(t); } /* = k cosh u du */
    else { kap = t; w = t / sqrt(t * t - m->k * m->k); }
    return jinc(kap * m->a) * jinc(kap * m->b) * j0(kap * m->d) * w;
}
static double complex ref_mutual(double a, double b, double d, double k)
{
    mctx m = {a, b, d, k, 0};
    double below = quad(mut_re, &m, 0, M_PI / 2, 64);
    m.part = 1;
    double near = quad(mut_re, &m, 0, acosh(2.0), 64);
    m.part = 2;
    double kmax = 4000 / fmin(a, b), far = 0, step = M_PI / (d + a + b);
    /* panels growing geometrically from 2k (the kernel's square root at k), then by half a period */
    for (double lo = 2 * k; lo < kmax;) {
        double hi = lo + fmin(step, lo);
        far += quad(mut_re, &m, lo, hi, 1);
        lo = hi;
    }
    return I * k * AIR.c * AIR.rho / (2 * M_PI) * (-I * below + near + far);
}

/* near field of a piston by brute force: the Rayleigh integral in polar coordinates on the disc */
static double complex ref_piston_p(double a, double px, double pz, double k)
{
    double complex s = 0;
    const int nt = 256;
    for (int pr = 0; pr < 8; pr++)
        for (int g = 0; g < 8; g++) {
            double h = a / 8, r = (pr + 0.5) * h + (g < 4 ? -GL8X[g] : GL8X[g - 4]) * h / 2, wr = GL8W[g % 4] * h / 2;
            for (int it = 0; it < nt; it++) {
                double t = 2 * M_PI * it / nt, dx = px - r * cos(t), dy = -r * sin(t), R = sqrt(dx * dx + dy * dy + pz * pz);
                s += wr * r * 2 * M_PI / nt * cexp(-I * k * R) / R;
            }
        }
    return I * k * AIR.c * AIR.rho / (2 * M_PI * M_PI * a * a) * s;
}

static void test_piston(void)
{
    char err[256] = "";
    const double rc = AIR.rho * AIR.c;
    /* self impedance: rho c/S [1 - J1(2ka)/(ka) + j H1(2ka)/(ka)] (Kinsler 7.5.11) */
    {
        double a = 0.05, worst = 0, S = M_PI * a * a;
        fld_piston p = {0.01, -0.02, a};
        fld_model *m = fld_piston_new(&p, 1, AIR, err, sizeof err);
        static const double ka[5] = {0.01, 0.5, 2, 10, 50};
        double wdi = 0, wfar = 0;
        for (int i = 0; i < 5; i++) {
            double k = ka[i] / a;
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            double complex Z, want = rc / S * (1 - j1(2 * ka[i]) / ka[i] + I * struve_h1(2 * ka[i]) / ka[i]);
            fld_z(s, &Z);
            worst = worse(worst, cerr(Z, want));
            /* DI on the axis from the power 1/2 Re Z: 10 log10((ka)^3 / (ka - J1(2ka))) */
            double complex one = 1;
            double P = fld_power(s, &one), ax[3] = {0, 0, 1};
            double di = fld_di(s, &one, ax, P), diw = 10 * log10(pow(ka[i], 3) / (ka[i] - j1(2 * ka[i])));
            wdi = worse(wdi, fabs(di - diw));
            /* the power through the far hemisphere (quadrature of the 2 J1(x)/x pattern) */
            wfar = worse(wfar, fabs(fld_power_far(s, &one, 0) / P - 1));
            fld_sol_free(s);
        }
        CHECK("piston.z", worst < 1e-9, "worst relative error %g", worst);
        CHECK("piston.di", wdi < 1e-8, "worst error %g dB", wdi);
        CHECK("piston.power.far", wfar < 1e-9, "worst relative error %g", wfar);
        fld_sol *s = fld_solve(m, 1e-3 / a * AIR.c / (2 * M_PI), err, sizeof err);
        double complex one = 1;
        double ax[3] = {0, 0, 1};
        CHECK("piston.di.lowka", fabs(fld_di(s, &one, ax, fld_power(s, &one)) - 10 * log10(2.0)) < 1e-5,
              "DI %.8g dB at ka = 1e-3", fld_di(s, &one, ax, fld_power(s, &one)));
        fld_sol_free(s);
        fld_model_free(m);
    }
    /* near field: on the axis exactly (rho c/S (e^{-jkz} - e^{-jk sqrt(z^2+a^2)})), off it against the
     * Rayleigh integral by brute force */
    {
        double a = 0.04, S = M_PI * a * a;
        fld_piston p = {0, 0, a};
        fld_model *m = fld_piston_new(&p, 1, AIR, err, sizeof err);
        double wax = 0, woff = 0;
        for (int i = 0; i < 3; i++) {
            double k = (i == 0 ? 0.3 : i == 1 ? 3 : 12) / a;
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            for (int q = 0; q < 4; q++) {
                double z = (0.05 + q) * a, x[3] = {0, 0, z};
                double complex pp;
                fld_pressure(s, 1, x, &pp, err, sizeof err);
                wax = worse(wax, cerr(pp, rc / S * (cexp(-I * k * z) - cexp(-I * k * sqrt(z * z + a * a)))));
                double y[3] = {(0.3 + 0.6 * q) * a, 0, (0.4 + 0.5 * q) * a};
                fld_pressure(s, 1, y, &pp, err, sizeof err);
                woff = worse(woff, cerr(pp, ref_piston_p(a, y[0], y[2], k)));
            }
            fld_sol_free(s);
        }
        CHECK("piston.p.axis", wax < 1e-12, "worst relative error %g", wax);
        CHECK("piston.p.near", woff < 1e-7, "worst relative error %g", woff);
        fld_model_free(m);
    }
    /* two pistons: the mutual impedance against its plane-wave integral, and the pair's power from Z
     * against the far field */
    {
        fld_piston p[2] = {{0, 0, 0.08}, {0.03, 0.15, 0.025}};
        fld_model *m = fld_piston_new(p, 2, AIR, err, sizeof err);
        double worst = 0, wpow = 0, d = hypot(0.03, 0.15);
        for (int i = 0; i < 4; i++) {
            double k = (i == 0 ? 0.2 : i == 1 ? 5 : i == 2 ? 30 : 120);
            fld_sol *s = fld_solve(m, k * AIR.c / (2 * M_PI), err, sizeof err);
            double complex Z[4], a[2] = {1, -0.6 + 0.3 * I};
            fld_z(s, Z);
            worst = worse(worst, cerr(Z[1], ref_mutual(0.08, 0.025, d, k)));
            wpow = worse(wpow, fabs(fld_power_far(s, a, 0) / fld_power(s, a) - 1));
            fld_sol_free(s);
        }
        CHECK("piston.mutual", worst < 1e-8, "worst relative error %g", worst);
        CHECK("piston.mutual.power", wpow < 1e-8, "worst relative error %g", wpow);
        fld_model_free(m);
        fld_piston q[2] = {{0, 0, 0.08}, {0.1, 0, 0.025}};
        CHECK("piston.overlap", fld_piston_new(q, 2, AIR, err, sizeof err) == NULL && strstr(err, "overlap"), "%s", err);
    }
}

/* ---- 3. surface meshes ------------------------------------------------------ */

/* the largest facet relative to the target size, and whether the mesh is closed */
static double mesh_ratio(const fld_mesh *m, double h) { return fld_mesh_max_size(m, NULL) / h; }

static void test_mesh(void)
{
    char err[256] = "";
    fld_mesh m;
    /* a 20 litre box with a woofer, a tweeter and a port on the front, a patch on a side */
    const double w = 0.2, hg = 0.35, d = 0.29;
    fld_patch p[4] = {{FLD_FRONT, 0, -0.06, 0.08}, {FLD_FRONT, 0.03, 0.09, 0.013}, {FLD_FRONT, -0.06, 0.12, 0.025},
                      {FLD_RIGHT, 0.05, 0, 0.04}};
    double worst_area = 0, worst_ratio = 0;
    int closed = 1;
    for (double h = 0.1; h > 0.005; h /= 2) {
        if (fld_mesh_box(&m, w, hg, d, p, 4, h, err, sizeof err) || fld_mesh_check_closed(&m, err, sizeof err)) {
            closed = 0;
            break;
        }
        worst_area = worse(worst_area, fabs(fld_mesh_volume(&m) / (w * hg * d) - 1));
        double total = 2 * (w * hg + w * d + hg * d), rest = total;
        for (int i = 0; i < 4; i++) {
            double S = M_PI * p[i].a * p[i].a;
            worst_area = worse(worst_area, fabs(fld_mesh_group_area(&m, i + 1) / S - 1));
            rest -= S;
        }
        worst_area = worse(worst_area, fabs(fld_mesh_group_area(&m, 0) / rest - 1));
        worst_ratio = worse(worst_ratio, mesh_ratio(&m, h));
        fld_mesh_free(&m);
    }
    CHECK("mesh.box.closed", closed, "%s", err);
    CHECK("mesh.box.areas", worst_area < 1e-12, "volume or area off by %g", worst_area);
    CHECK("mesh.box.size", worst_ratio < 1.25, "largest facet %.3g of the target size", worst_ratio);

    /* one patch placed all over boxes of many sizes, at the element sizes of the
     * BEM's frequency ladder (a quarter of the smallest side, down by 2^(1/8)):
     * centred (its rim on the grid lines of a face with an even number of cells),
     * on an axis, near a corner, anywhere; on the front and on a side */
    {
        int cases = 0, bad = 0;
        double worst_total = 0, worst_patch = 0;
        char first[512] = "";
        const double ws[] = {0.1, 0.14, 0.2, 0.24, 0.25, 0.3, 0.37}, ar[] = {1, 1.37};
        const double fa[] = {0.03, 0.0975, 0.3}, fx[] = {0, 0.5, -0.97, 0.31}, fy[] = {0, 0, 0.97, -0.73};
        for (int iw = 0; iw < 7; iw++)
            for (int ia = 0; ia < 2; ia++) {
                double bw = ws[iw], bh = ws[iw] * ar[ia], bd = ws[iw] / 2, h0 = fmin(bw, fmin(bh, bd)) / 4;
                for (int L = 0; L < 6; L++) {
                    double h = h0 * pow(2, -L / 8.0);
                    for (int ir = 0; ir < 3; ir++)
                        for (int io = 0; io < 4; io++)
                            for (int side = 0; side < 2; side++) {
                                double su = side ? bd : bw, a = fa[ir] * fmin(su, bh);
                                fld_patch q = {side ? FLD_RIGHT : FLD_FRONT, fx[io] * (su / 2 - 1.01 * a),
                                               fy[io] * (bh / 2 - 1.01 * a), a};
                                cases++;
                                if (fld_mesh_box(&m, bw, bh, bd, &q, 1, h, err, sizeof err) ||
                                    fld_mesh_check_closed(&m, err, sizeof err)) {
                                    if (!bad++)
                                        snprintf(first, sizeof first, "box %g x %g x %g, h %g, radius %g at %g, %g: %s", bw, bh,
                                                 bd, h, a, q.x, q.y, err);
                                    continue;
                                }
                                double S = 2 * (bw * bh + bw * bd + bh * bd);
                                worst_total = worse(worst_total, fabs((fld_mesh_group_area(&m, 0) + fld_mesh_group_area(&m, 1)) / S - 1));
                                worst_total = worse(worst_total, fabs(fld_mesh_volume(&m) / (bw * bh * bd) - 1));
                                worst_patch = worse(worst_patch, fabs(fld_mesh_group_area(&m, 1) / (M_PI * a * a) - 1));
                                fld_mesh_free(&m);
                            }
                }
            }
        CHECK("mesh.box.sweep", bad == 0, "%d of %d placements failed, the first: %s", bad, cases, first);
        CHECK("mesh.box.sweep.areas", worst_total < 1e-9 && worst_patch < 1e-12,
              "surface or volume off by %g, a patch's area by %g", worst_total, worst_patch);
    }

    /* cylinder: patches on both ends; the polygon keeps the circle's area, so the volume is pi r^2 l */
    fld_patch pc[2] = {{FLD_FRONT, 0.02, 0, 0.05}, {FLD_BACK, -0.01, 0.03, 0.03}};
    closed = 1;
    worst_area = 0;
    for (double h = 0.1; h > 0.01; h /= 2) {
        if (fld_mesh_cylinder(&m, 0.1, 0.3, pc, 2, h, err, sizeof err) || fld_mesh_check_closed(&m, err, sizeof err)) {
            closed = 0;
            break;
        }
        worst_area = worse(worst_area, fabs(fld_mesh_volume(&m) / (M_PI * 0.01 * 0.3) - 1));
        worst_area = worse(worst_area, fabs(fld_mesh_group_area(&m, 1) / (M_PI * 0.05 * 0.05) - 1));
        worst_area = worse(worst_area, fabs(fld_mesh_group_area(&m, 2) / (M_PI * 0.03 * 0.03) - 1));
        fld_mesh_free(&m);
    }
    /* the same on the cylinder's ends: a patch centred, on an axis and anywhere, of several radii,
     * on cylinders of several radii at six sizes of the ladder */
    {
        int cases = 0, bad = 0;
        double worst = 0;
        char first[512] = "";
        for (int ir = 0; ir < 4; ir++)
            for (int L = 0; L < 6; L++)
                for (int ia = 0; ia < 3; ia++)
                    for (int io = 0; io < 3; io++) {
                        double r = 0.05 + 0.045 * ir, h = fmin(r, 0.2) / 4 * pow(2, -L / 8.0), a = r * (0.08 + 0.25 * ia);
                        double room = r - 1.01 * a;
                        fld_patch q = {io == 2 ? FLD_BACK : FLD_FRONT, (io == 0 ? 0 : io == 1 ? 0.5 : -0.3) * room,
                                       (io == 2 ? 0.6 : 0) * room, a};
                        cases++;
                        if (fld_mesh_cylinder(&m, r, 0.2, &q, 1, h, err, sizeof err) || fld_mesh_check_closed(&m, err, sizeof err)) {
                            if (!bad++)
                                snprintf(first, sizeof first, "radius %g, h %g, patch %g at %g, %g: %s", r, h, a, q.x, q.y, err);
                            continue;
                        }
                        worst = worse(worst, fabs(fld_mesh_volume(&m) / (M_PI * r * r * 0.2) - 1));
                        worst = worse(worst, fabs(fld_mesh_group_area(&m, 1) / (M_PI * a * a) - 1));
                        fld_mesh_free(&m);
                    }
        CHECK("mesh.cylinder.sweep", bad == 0, "%d of %d placements failed, the first: %s", bad, cases, first);
        CHECK("mesh.cylinder.sweep.areas", worst < 1e-9, "volume or a patch's area off by %g", worst);
    }
    CHECK("mesh.cylinder.closed", closed, "%s", err);
    CHECK("mesh.cylinder.areas", worst_area < 1e-12, "volume or area off by %g", worst_area);

    /* sphere with caps at both poles: closed, its facets' area converging to 4 pi R^2 as h^2 */
    fld_cap cp[2] = {{{0, 0, 1}, 0.5}, {{0, 0, -1}, 0.3}};
    double e1 = 0, e2 = 0;
    closed = 1;
    for (int i = 0; i < 2; i++) {
        double h = i ? 0.005 : 0.01;
        if (fld_mesh_sphere(&m, 0.1, cp, 2, h, err, sizeof err) || fld_mesh_check_closed(&m, err, sizeof err)) {
            closed = 0;
            break;
        }
        double A = fld_mesh_group_area(&m, 0) + fld_mesh_group_area(&m, 1) + fld_mesh_group_area(&m, 2);
        *(i ? &e2 : &e1) = 1 - A / (4 * M_PI * 0.01);
        fld_mesh_free(&m);
    }
    CHECK("mesh.sphere.closed", closed, "%s", err);
    CHECK("mesh.sphere.area", e1 > 0 && e1 < 5e-3 && e2 / e1 > 0.2 && e2 / e1 < 0.3,
          "area deficit %g at h = 10 mm, %g at 5 mm (expected to fall as h^2)", e1, e2);

    /* an open plate with patches, and a disc */
    fld_patch pp[2] = {{FLD_FRONT, 0, 0, 0.05}, {FLD_FRONT, 0.09, 0.05, 0.02}};
    int ok = !fld_mesh_plate(&m, 0.3, 0.2, pp, 2, 0.02, err, sizeof err) && !fld_mesh_check_facets(&m, err, sizeof err);
    CHECK("mesh.plate", ok && fabs(fld_mesh_group_area(&m, 1) / (M_PI * 0.0025) - 1) < 1e-12 &&
                            fabs(fld_mesh_group_area(&m, 0) + fld_mesh_group_area(&m, 1) + fld_mesh_group_area(&m, 2) - 0.06) < 1e-14,
          "%s", err);
    fld_mesh_free(&m);
    fld_mesh_disc(&m, 0.05, 0.01, 3);
    CHECK("mesh.disc", fabs(fld_mesh_group_area(&m, 3) / (M_PI * 0.0025) - 1) < 1e-12, "area %g", fld_mesh_group_area(&m, 3));

    /* the element size against a frequency: a message with the numbers */
    char msg[512];
    double fm = fld_mesh_fmax(&m, AIR.c, 6);
    CHECK("mesh.freq.ok", fld_mesh_check_freq(&m, 0.99 * fm, AIR.c, 6, msg, sizeof msg) == 0, "%s", msg);
    CHECK("mesh.freq.coarse", fld_mesh_check_freq(&m, 1.5 * fm, AIR.c, 6, msg, sizeof msg) == 1 && strstr(msg, "too coarse") &&
                                  strstr(msg, "per wavelength"), "%s", msg);
    fld_mesh_free(&m);

    /* bad patches */
    fld_patch off = {FLD_FRONT, 0.08, 0, 0.05}, two[2] = {{FLD_FRONT, 0, 0, 0.05}, {FLD_FRONT, 0.06, 0, 0.02}};
    CHECK("mesh.patch.off", fld_mesh_box(&m, w, hg, d, &off, 1, 0.02, err, sizeof err) == -1 && strstr(err, "does not fit"),
          "%s", err);
    CHECK("mesh.patch.overlap", fld_mesh_box(&m, w, hg, d, two, 2, 0.02, err, sizeof err) == -1 && strstr(err, "overlap"),
          "%s", err);
    fld_cap side = {{1, 0, 0}, 0.3};
    CHECK("mesh.sphere.axis", fld_mesh_sphere(&m, 0.1, &side, 1, 0.02, err, sizeof err) == -1, "accepted a cap off the axis");
}

/* ---- 4. the Rayleigh integral -------------------------------------------------- */

static double bessel_i(int nu, double x)   /* I0, I1 by their series */
{
    double t = nu ? x / 2 : 1, s = 0;
    for (int k = 0; k < 300; k++) {
        s += t;
        t *= (x / 2) * (x / 2) / ((k + 1.0) * (k + 1.0 + nu));
        if (t < 1e-18 * s) break;
    }
    return s;
}

static void test_rayleigh(void)
{
    char err[256] = "";
    const double a = 0.05;
    fld_mesh m;
    fld_mesh_disc(&m, a, 0.01, 1);     /* 160 facets */
    int nn = m.nn;
    double complex *shape[5];
    for (int i = 0; i < 5; i++) shape[i] = malloc(sizeof(double complex) * (size_t)nn);
    /* the rigid disc, the profiles (1 - r^2/a^2)^n of Greenspan (1979), n = 1..3, and the first mode
     * of a clamped plate, w = J0(l r/a) - J0(l)/I0(l) I0(l r/a), J0(l) I1(l) + I0(l) J1(l) = 0 */
    const double lam = 3.19622061918, cpl = j0(lam) / bessel_i(0, lam);
    for (int q = 0; q < nn; q++) {
        double r = fmin(1, hypot(m.xyz[3 * q], m.xyz[3 * q + 1]) / a);
        shape[0][q] = 1;
        for (int n = 1; n <= 3; n++) shape[n][q] = pow(1 - r * r, n);
        shape[4][q] = j0(lam * r) - cpl * bessel_i(0, lam * r);
    }
    fld_source src[5];
    for (int i = 0; i < 5; i++) src[i] = (fld_source){1, shape[i]};
    fld_model *M = fld_rayleigh_new(&m, src, 5, AIR, err, sizeof err);
    CHECK("ray.model", M != NULL, "%s", err);
    double wz = 0, wg = 0, wp = 0, wpow = 0, wsym = 0;
    static const double ka[3] = {0.5, 2, 6};
    for (int i = 0; M && i < 3; i++) {
        double k = ka[i] / a, S = M_PI * a * a, rc = AIR.rho * AIR.c;
        fld_sol *s = fld_solve(M, k * AIR.c / (2 * M_PI), err, sizeof err);
        double complex Z[25];
        fld_z(s, Z);
        /* the rigid disc's modal impedance (N s/m, unit velocity) is S^2 times the piston's acoustic one */
        double complex zp = rc / S * (1 - j1(2 * ka[i]) / ka[i] + I * struve_h1(2 * ka[i]) / ka[i]);
        wz = worse(wz, cerr(Z[0] / (S * S), zp));
        for (int p1 = 0; p1 < 5; p1++)
            for (int p2 = 0; p2 < p1; p2++) wsym = worse(wsym, cabs(Z[p1 * 5 + p2] - Z[p2 * 5 + p1]) / cabs(Z[p1 * 6]));
        for (int t = 0; t <= 80; t += 10) {
            double th = t * M_PI / 180, d[3] = {sin(th), 0, cos(th)}, x = ka[i] * sin(th);
            double complex F[5];
            fld_far(s, 1, d, F);
            /* Greenspan: r e^{jkr} p = j w rho a^2 2^n n! J_{n+1}(x) / x^{n+1} (Sonine's integral) */
            for (int n = 1; n <= 3; n++) {
                double fact = n == 1 ? 1 : n == 2 ? 2 : 6;
                double D = x < 1e-8 ? 1.0 / (pow(2, n + 1) * fact * (n + 1)) : jn(n + 1, x) / pow(x, n + 1);
                double complex want = I * k * AIR.c * AIR.rho * a * a * pow(2, n) * fact * D;
                double complex ax = I * k * AIR.c * AIR.rho * a * a / (2 * (n + 1));
                wg = worse(wg, cabs(F[n] - want) / cabs(ax));
            }
            /* the plate's mode: Lommel's integrals of J0 J0 and I0 J0 over the disc */
            double al = k * sin(th), be = lam / a, jj, ij;
            if (al < 1e-9) {
                jj = a * j1(lam) / be;
                ij = a * bessel_i(1, lam) / be;
            } else {
                jj = a * (al * j0(lam) * j1(al * a) - be * j1(lam) * j0(al * a)) / (al * al - be * be);
                ij = a * (be * bessel_i(1, lam) * j0(al * a) + al * bessel_i(0, lam) * j1(al * a)) / (al * al + be * be);
            }
            double complex wantp = I * k * AIR.c * AIR.rho * (jj - cpl * ij);
            double complex axp = I * k * AIR.c * AIR.rho * a * (j1(lam) - cpl * bessel_i(1, lam)) / be;
            wp = worse(wp, cabs(F[4] - wantp) / cabs(axp));
        }
        /* the power of a combination of the shapes: from Z against the far field */
        double complex c5[5] = {0.3, 1, -0.5 * I, 0.2, 0.7 + 0.1 * I};
        wpow = worse(wpow, fabs(fld_power(s, c5) / fld_power_far(s, c5, 0) - 1));
        fld_sol_free(s);
    }
    CHECK("ray.disc.z", wz < 0.01, "rigid disc against the piston: worst relative error %g", wz);
    CHECK("ray.symmetric", wsym < 1e-3, "modal matrix asymmetry %g", wsym);
    /* the profiles' nodal interpolation converges as h^2: 1.4 % of the axis at h = a/5, 0.37 % at a/10 */
    CHECK("ray.greenspan", wg < 0.02, "worst error %g of the on-axis value", wg);
    CHECK("ray.plate", wp < 0.02, "worst error %g of the on-axis value", wp);
    CHECK("ray.power", wpow < 2e-3, "power from Z against the far field: worst relative error %g", wpow);
    /* the same far fields on the mesh twice as fine */
    fld_model_free(M);
    {
        fld_mesh mf;
        fld_mesh_disc(&mf, a, 0.005, 1);
        double complex *sh[4];
        for (int n = 0; n < 4; n++) sh[n] = malloc(sizeof(double complex) * (size_t)mf.nn);
        for (int q = 0; q < mf.nn; q++) {
            double r = fmin(1, hypot(mf.xyz[3 * q], mf.xyz[3 * q + 1]) / a);
            for (int n = 1; n <= 3; n++) sh[n - 1][q] = pow(1 - r * r, n);
            sh[3][q] = j0(lam * r) - cpl * bessel_i(0, lam * r);
        }
        fld_source sf[4] = {{1, sh[0]}, {1, sh[1]}, {1, sh[2]}, {1, sh[3]}};
        fld_model *Mf = fld_rayleigh_new(&mf, sf, 4, AIR, err, sizeof err);
        double wgf = 0, wpf = 0, k = 6 / a;
        fld_sol *s = fld_solve(Mf, k * AIR.c / (2 * M_PI), err, sizeof err);
        for (int t = 0; t <= 80; t += 10) {
            double th = t * M_PI / 180, d[3] = {0, sin(th), cos(th)}, x = 6 * sin(th);
            double complex F[4];
            fld_far(s, 1, d, F);
            for (int n = 1; n <= 3; n++) {
                double fact = n == 1 ? 1 : n == 2 ? 2 : 6;
                double D = x < 1e-8 ? 1.0 / (pow(2, n + 1) * fact * (n + 1)) : jn(n + 1, x) / pow(x, n + 1);
                wgf = worse(wgf, cabs(F[n - 1] - I * k * AIR.c * AIR.rho * a * a * pow(2, n) * fact * D) /
                                     cabs(I * k * AIR.c * AIR.rho * a * a / (2 * (n + 1))));
            }
            double al = k * sin(th), be = lam / a, jj, ij;
            if (al < 1e-9) { jj = a * j1(lam) / be; ij = a * bessel_i(1, lam) / be; }
            else {
                jj = a * (al * j0(lam) * j1(al * a) - be * j1(lam) * j0(al * a)) / (al * al - be * be);
                ij = a * (be * bessel_i(1, lam) * j0(al * a) + al * bessel_i(0, lam) * j1(al * a)) / (al * al + be * be);
            }
            wpf = worse(wpf, cabs(F[3] - I * k * AIR.c * AIR.rho * (jj - cpl * ij)) /
                                 cabs(I * k * AIR.c * AIR.rho * a * (j1(lam) - cpl * bessel_i(1, lam)) / be));
        }
        CHECK("ray.greenspan.fine", wgf < 5e-3 && wgf < wg / 3, "worst error %g of the on-axis value (%g on the coarser mesh)",
              wgf, wg);
        CHECK("ray.plate.fine", wpf < 5e-3 && wpf < wp / 3, "worst error %g of the on-axis value (%g on the coarser mesh)",
              wpf, wp);
        fld_sol_free(s);
        fld_model_free(Mf);
        for (int n = 0; n < 4; n++) free(sh[n]);
        fld_mesh_free(&mf);
    }
    /* near field of the rigid disc (a piston of unit volume velocity): against the piston's closed forms */
    fld_source pist = {1, NULL};
    fld_piston pp = {0, 0, a};
    M = fld_rayleigh_new(&m, &pist, 1, AIR, err, sizeof err);
    fld_model *P = fld_piston_new(&pp, 1, AIR, err, sizeof err);
    double wn = 0;
    for (int i = 0; i < 3; i++) {
        double k = ka[i] / a, f = k * AIR.c / (2 * M_PI);
        fld_sol *s = fld_solve(M, f, err, sizeof err), *sp = fld_solve(P, f, err, sizeof err);
        double pts[4][3] = {{0, 0, 0.3 * a}, {0.5 * a, 0.2 * a, 0.5 * a}, {1.5 * a, 0, 0.2 * a}, {0.3, 0.2, 1.0}};
        double complex p1[4], p2[4];
        fld_pressure(s, 4, &pts[0][0], p1, err, sizeof err);
        fld_pressure(sp, 4, &pts[0][0], p2, err, sizeof err);
        for (int q = 0; q < 4; q++) wn = worse(wn, cerr(p1[q], p2[q]));
        fld_sol_free(s);
        fld_sol_free(sp);
    }
    CHECK("ray.near", wn < 2e-3, "worst relative error %g", wn);
    fld_model_free(M);
    fld_model_free(P);
    for (int i = 0; i < 5; i++) free(shape[i]);
    fld_mesh_free(&m);
}

/* ---- 5. the BEM (coarse meshes here; the convergence study is bench/field) ----------- */

typedef struct zsweep {
    int n;
    double complex *Z;
} zsweep;
static void keep_z(const fld_sol *s, int k, void *ctx)
{
    zsweep *z = ctx;
    fld_z(s, z->Z + (size_t)k * z->n * z->n);
}

static void test_bem(void)
{
    char err[512] = "";
    const double R = 0.1;
    /* a sphere of 356 facets (h = R/4) at the first interior Dirichlet eigenfrequencies of the sphere,
     * j_n(kR) = 0: kR = pi (n = 0), 4.4934 (n = 1), 5.7635 (n = 2), where the plain collocation fails */
    {
        fld_cap pul = {{0, 0, 1}, M_PI}, cap = {{0, 0, 1}, 40 * M_PI / 180};
        fld_mesh mp, mc;
        fld_mesh_sphere(&mp, R, &pul, 1, R / 4, err, sizeof err);
        fld_mesh_sphere(&mc, R, &cap, 1, R / 4, err, sizeof err);
        fld_source src = {1, NULL};
        fld_model *X = fld_sphere_new(R, &pul, 1, AIR, err, sizeof err), *Xc = fld_sphere_new(R, &cap, 1, AIR, err, sizeof err);
        double zerr[3], ferr[3];
        for (int meth = 0; meth < 3; meth++) {
            fld_bem_opts o = {-1, meth, 0, 1};
            fld_model *M = fld_bem_new(&mp, &src, 1, AIR, &o, err, sizeof err), *Mc = fld_bem_new(&mc, &src, 1, AIR, &o, err, sizeof err);
            double k = M_PI / R, f = k * AIR.c / (2 * M_PI);
            fld_sol *s = fld_solve(M, f, err, sizeof err), *x = fld_solve(X, f, err, sizeof err);
            double complex Z, Zx;
            fld_z(s, &Z);
            fld_z(x, &Zx);
            zerr[meth] = cerr(Z, Zx);
            fld_sol_free(s);
            fld_sol_free(x);
            ferr[meth] = 0;
            for (int r = 0; r < 2; r++) {
                double kr = r ? 5.7635 : 4.4934;
                f = kr / R * AIR.c / (2 * M_PI);
                s = fld_solve(Mc, f, err, sizeof err);
                x = fld_solve(Xc, f, err, sizeof err);
                for (int t = 0; t <= 180; t += 10) {
                    double th = t * M_PI / 180, d[3] = {sin(th), 0, cos(th)};
                    double complex F, Fx;
                    fld_far(s, 1, d, &F);
                    fld_far(x, 1, d, &Fx);
                    ferr[meth] = worse(ferr[meth], fabs(20 * log10(cabs(F) / cabs(Fx))));
                }
                fld_sol_free(s);
                fld_sol_free(x);
            }
            fld_model_free(M);
            fld_model_free(Mc);
        }
        CHECK("bem.resonance.chief", zerr[FLD_BEM_CHIEF] < 0.02 && ferr[FLD_BEM_CHIEF] < 1,
              "pulsating sphere at kR = pi: Z off by %g; cap at kR = 4.49, 5.76: far field off by up to %g dB", zerr[0], ferr[0]);
        CHECK("bem.resonance.bm", zerr[FLD_BEM_BURTON_MILLER] < 0.1 && ferr[FLD_BEM_BURTON_MILLER] < 2,
              "Z off by %g, far field by %g dB", zerr[1], ferr[1]);
        /* the plain equation fails there: the check can tell */
        CHECK("bem.resonance.cbie", zerr[FLD_BEM_CBIE] > 0.1 && ferr[FLD_BEM_CBIE] > 3,
              "the CBIE alone: Z off by %g, far field by %g dB (expected to fail)", zerr[2], ferr[2]);
        /* pressure at points against the series, and a point inside refused */
        fld_model *Mc = fld_bem_new(&mc, &src, 1, AIR, NULL, err, sizeof err);
        double f = 2 / R * AIR.c / (2 * M_PI), wp = 0;
        fld_sol *s = fld_solve(Mc, f, err, sizeof err), *x = fld_solve(Xc, f, err, sizeof err);
        double pts[3][3] = {{0, 0, 0.2}, {0.25, 0, -0.1}, {0, -0.3, -0.4}};
        double complex pb[3], px[3];
        CHECK("bem.points", s && fld_pressure(s, 3, &pts[0][0], pb, err, sizeof err) == 0, "%s", err);
        fld_pressure(x, 3, &pts[0][0], px, err, sizeof err);
        for (int q = 0; q < 3; q++) wp = worse(wp, fabs(20 * log10(cabs(pb[q]) / cabs(px[q]))));
        CHECK("bem.points.series", wp < 0.3, "worst %g dB", wp);
        double in[3] = {0.01, 0.02, -0.1};
        double complex pin;
        CHECK("bem.inside", fld_pressure(s, 1, in, &pin, err, sizeof err) == -1 && strstr(err, "inside"), "%s", err);
        fld_sol_free(s);
        fld_sol_free(x);
        /* the mesh is too coarse for 3 kHz at six facets per wavelength: said with the numbers */
        s = fld_solve(Mc, 3000, err, sizeof err);
        CHECK("bem.coarse", !s && strstr(err, "too coarse") && strstr(err, "per wavelength"), "%s", err);
        fld_model_free(Mc);
        fld_model_free(X);
        fld_model_free(Xc);
        fld_mesh_free(&mp);
        fld_mesh_free(&mc);
    }
    /* velocity shapes at the nodes of an enclosure's mesh: the sphere's breathing (u = 1) and
     * rocking (u = cos theta) modes; their modal impedances int conj(u_m) p_n dS are
     * 4 pi R^2 rho c jkR/(1 + jkR), -j rho c (4 pi R^2/3) h_1(kR)/h_1'(kR), and 0 between them */
    {
        fld_cap pul = {{0, 0, 1}, M_PI};
        fld_mesh m;
        fld_mesh_sphere(&m, R, &pul, 1, R / 5, err, sizeof err);
        double complex *u0 = malloc(sizeof(double complex) * (size_t)m.nn), *u1 = malloc(sizeof(double complex) * (size_t)m.nn);
        for (int q = 0; q < m.nn; q++) {
            u0[q] = 1;
            u1[q] = (m.xyz[3 * q + 2] + R) / R;
        }
        fld_source src[2] = {{1, u0}, {1, u1}};
        fld_model *M = fld_bem_new(&m, src, 2, AIR, NULL, err, sizeof err);
        double wz = 0, wx = 0, rc = AIR.rho * AIR.c, A = 4 * M_PI * R * R;
        for (int i = 0; i < 2; i++) {
            double kR = i ? 2.5 : 1, f = kR / R * AIR.c / (2 * M_PI);
            fld_sol *s = fld_solve(M, f, err, sizeof err);
            double complex Z[4];
            fld_z(s, Z);
            double complex z0 = A * rc * I * kR / (1 + I * kR), z1 = -I * rc * A / 3 * hankel2(1, kR) / dhankel2(1, kR);
            wz = worse(wz, cerr(Z[0], z0));
            wz = worse(wz, cerr(Z[3], z1));
            wx = worse(wx, fmax(cabs(Z[1]), cabs(Z[2])) / cabs(Z[3]));
            fld_sol_free(s);
        }
        CHECK("bem.shapes", wz < 0.03 && wx < 0.01, "modal impedances off by %g, coupling %g of the diagonal", wz, wx);
        fld_model_free(M);
        free(u0);
        free(u1);
        fld_mesh_free(&m);
    }
    /* a body meshed per frequency: the pulsating sphere's Z and far field within 2 % and 0.3 dB */
    {
        fld_cap pul = {{0, 0, 1}, M_PI};
        fld_body b = {FLD_BODY_SPHERE, {R, 0, 0}, NULL, 0, &pul, 1};
        fld_bem_opts o = {0, FLD_BEM_CHIEF, 0, 0, R / 4};     /* coarser than the default R/12 at low frequency: quicker */
        fld_model *M = fld_bem_body_new(&b, AIR, &o, err, sizeof err), *X = fld_sphere_new(R, &pul, 1, AIR, err, sizeof err);
        double wz = 0, wf = 0;
        for (int i = 0; i < 2; i++) {
            double f = (i ? 2.0 : 0.5) / R * AIR.c / (2 * M_PI);
            fld_sol *s = fld_solve(M, f, err, sizeof err), *x = fld_solve(X, f, err, sizeof err);
            double complex Z, Zx, F, Fx;
            fld_z(s, &Z);
            fld_z(x, &Zx);
            wz = worse(wz, cerr(Z, Zx));
            double dir[3] = {0.6, 0, -0.8};
            fld_far(s, 1, dir, &F);
            fld_far(x, 1, dir, &Fx);
            wf = worse(wf, fabs(20 * log10(cabs(F) / cabs(Fx))));
            fld_sol_free(s);
            fld_sol_free(x);
        }
        CHECK("bem.body.sphere", wz < 0.02 && wf < 0.3, "Z off by %g, far field by %g dB", wz, wf);
        fld_model_free(M);
        fld_model_free(X);
    }
    /* a box with a small piston: the full-space level at low frequency, the baffle step above;
     * a sweep on two threads gives the same numbers as on one */
    {
        fld_patch p = {FLD_FRONT, 0, 0, 0.015};
        fld_body b = {FLD_BODY_BOX, {0.2, 0.3, 0.25}, &p, 1, NULL, 0};
        fld_model *M = fld_bem_body_new(&b, AIR, NULL, err, sizeof err);
        static const double f[5] = {50, 150, 300, 450, 600};
        double lvl[5];
        for (int i = 0; i < 5; i++) {
            fld_sol *s = fld_solve(M, f[i], err, sizeof err);
            double d[3] = {0, 0, 1};
            double complex F;
            fld_far(s, 1, d, &F);
            lvl[i] = 20 * log10(cabs(F) / (2 * M_PI * f[i] * AIR.rho / (4 * M_PI)));
            fld_sol_free(s);
        }
        CHECK("bem.box.lowf", fabs(lvl[0]) < 0.3, "%g dB from the full-space monopole at 50 Hz", lvl[0]);
        CHECK("bem.box.step", lvl[1] < lvl[2] && lvl[2] < lvl[3] && lvl[3] < lvl[4] && lvl[4] > 5,
              "on-axis level re full space: %.2f %.2f %.2f %.2f %.2f dB at 50..600 Hz", lvl[0], lvl[1], lvl[2], lvl[3], lvl[4]);
        zsweep z1 = {1, calloc(5, sizeof(double complex))}, z2 = {1, calloc(5, sizeof(double complex))};
        int r1 = fld_sweep(M, f, 5, 1, keep_z, &z1, err, sizeof err), r2 = fld_sweep(M, f, 5, 2, keep_z, &z2, err, sizeof err);
        CHECK("bem.threads", r1 == 0 && r2 == 0 && memcmp(z1.Z, z2.Z, 5 * sizeof(double complex)) == 0,
              "sweeps on one and two threads differ");
        free(z1.Z);
        free(z2.Z);
        fld_model_free(M);
    }
}

/* ---- 6. edge diffraction ---------------------------------------------------------- */

static void test_edge(void)
{
    char err[256] = "";
    /* a point-like piston at the centre of a disc baffle, the receiver on the axis: every edge point is
     * at the same distances b and l, eta = 0, so that the secondary-source integral is
     * p_d = A (-nu/4 pi) beta 2 pi b e^{-jk(b + l)}/(b l), beta = 2 [cot(nu (pi + t)/2) + cot(nu (pi - t)/2)],
     * t = atan(z/b), A = j w rho U/(4 pi); the direct field is the baffled piston's on the axis */
    const double b = 0.15, a = 0.001, z = 1.2;
    fld_piston p = {0, 0, a};
    double worst = 0;
    for (int w = 0; w < 2; w++) {
        double wedge = w ? 1.5 * M_PI : 2 * M_PI, nu = M_PI / wedge, t = atan2(z, b), l = hypot(b, z);
        fld_baffle bf = {FLD_BAFFLE_DISC, 0, 0, b, wedge};
        fld_model *M = fld_edge_new(&bf, &p, 1, AIR, err, sizeof err);
        for (int i = 0; i < 3; i++) {
            double f = i == 0 ? 200 : i == 1 ? 1000 : 4000, k = 2 * M_PI * f / AIR.c, S = M_PI * a * a;
            fld_sol *s = fld_solve(M, f, err, sizeof err);
            double x[3] = {0, 0, z};
            double complex pp, A = I * 2 * M_PI * f * AIR.rho / (4 * M_PI);
            fld_pressure(s, 1, x, &pp, err, sizeof err);
            double beta = 2 * (1 / tan(nu * (M_PI + t) / 2) + 1 / tan(nu * (M_PI - t) / 2));
            double complex want = AIR.rho * AIR.c / S * (cexp(-I * k * z) - cexp(-I * k * sqrt(z * z + a * a))) +
                                  A * (-nu / (4 * M_PI)) * beta * 2 * M_PI * b * cexp(-I * k * (b + l)) / (b * l);
            worst = worse(worst, cerr(pp, want));
            fld_sol_free(s);
        }
        fld_model_free(M);
    }
    CHECK("edge.disc.axis", worst < 2e-3, "worst relative error %g (the disc is a 256-gon)", worst);
    /* open angle pi: no edge, the infinite baffle's field */
    fld_piston q = {0.02, -0.03, 0.01};
    fld_baffle flat = {FLD_BAFFLE_RECT, 0.2, 0.3, 0, M_PI};
    fld_model *M = fld_edge_new(&flat, &q, 1, AIR, err, sizeof err), *P = fld_piston_new(&q, 1, AIR, err, sizeof err);
    fld_sol *s = fld_solve(M, 1500, err, sizeof err), *sp = fld_solve(P, 1500, err, sizeof err);
    double x[2][3] = {{0.3, 0.2, 1.0}, {-0.5, 0, 0.2}};
    double complex p1[2], p2[2];
    fld_pressure(s, 2, &x[0][0], p1, err, sizeof err);
    fld_pressure(sp, 2, &x[0][0], p2, err, sizeof err);
    CHECK("edge.none", cerr(p1[0], p2[0]) < 1e-12 && cerr(p1[1], p2[1]) < 1e-12, "%g, %g", cerr(p1[0], p2[0]),
          cerr(p1[1], p2[1]));
    fld_sol_free(s);
    fld_sol_free(sp);
    fld_model_free(M);
    fld_model_free(P);
    fld_baffle bad = {FLD_BAFFLE_RECT, 0.2, 0.3, 0, 1.5 * M_PI};
    fld_piston off = {0.09, 0, 0.02};
    CHECK("edge.fit", fld_edge_new(&bad, &off, 1, AIR, err, sizeof err) == NULL && strstr(err, "does not fit"), "%s", err);
}

/* ---- 7. CTA-2034-A --------------------------------------------------------------- */

/* area of the directions whose horizontal and vertical angles are both within alpha: in gnomonic
 * coordinates u = x/z, v = y/z, d Omega = du dv / (1 + u^2 + v^2)^{3/2} */
typedef struct { double u; } qctx;
static double quad_in(double v, const void *c)
{
    double u = ((const qctx *)c)->u;
    return 1 / pow(1 + u * u + v * v, 1.5);
}
static double quad_out(double u, const void *c)
{
    (void)c;
    qctx q = {u};
    double t = *(const double *)c;
    return quad(quad_in, &q, -t, t, 64);
}
static double square_area(double alpha_deg)
{
    double t = tan(alpha_deg * M_PI / 180);
    return quad(quad_out, &t, -t, t, 64);
}

static void test_spin(void)
{
    /* the standard's weights: each point stands for the ring of spherical quadrangles about it */
    double q5 = square_area(5), worst = 0;
    for (int i = 1; i <= 9; i++) {
        double ring = i < 9 ? square_area(10 * i + 5) - square_area(10 * i - 5) : 2 * (2 * M_PI - square_area(85));
        worst = worse(worst, fabs(fld_spin_weight(10 * i) / fld_spin_weight(0) / (ring / q5) - 1));
    }
    CHECK("spin.weights", worst < 1e-6, "worst relative error %g against the quadrangles' areas", worst);
    /* an omnidirectional source: every curve the same level, no directivity */
    double complex h[FLD_SPIN_N], v[FLD_SPIN_N];
    for (int a = 0; a < FLD_SPIN_N; a++) h[a] = v[a] = 2e-3 * cexp(I * a);
    fld_spin sp;
    fld_spin_eval(h, v, &sp);
    double l0 = 20 * log10(2e-3 / sqrt(2) / 20e-6);
    CHECK("spin.omni", fabs(sp.on - l0) < 1e-12 && fabs(sp.lw - l0) < 1e-12 && fabs(sp.er - l0) < 1e-12 &&
                           fabs(sp.sp - l0) < 1e-12 && fabs(sp.pir - l0) < 1e-12 && fabs(sp.spdi) < 1e-12 && fabs(sp.erdi) < 1e-12,
          "on %g lw %g er %g sp %g pir %g (want %g)", sp.on, sp.lw, sp.er, sp.sp, sp.pir, l0);
    /* a directional pattern, |p|^2 = 1 + cos(angle) on both orbits, the curves by hand */
    for (int a = 0; a < FLD_SPIN_N; a++) h[a] = v[a] = sqrt(1 + cos(a * M_PI / 18));
    fld_spin_eval(h, v, &sp);
#define E(d) (1 + cos((d) * M_PI / 180))
    double lw = (E(0) + 2 * E(10) + 2 * E(20) + 2 * E(30) + 2 * E(10)) / 9;
    double fl = (E(20) + E(30) + E(40)) / 3, ce = (E(40) + E(50) + E(60)) / 3, fr = (E(0) + 2 * E(10) + 2 * E(20) + 2 * E(30)) / 7;
    double si = 2 * (E(40) + E(50) + E(60) + E(70) + E(80)) / 10, re = (2 * E(90) + E(180)) / 3, er = (fl + ce + fr + si + re) / 5;
    double num = 0, den = 0;
    for (int d = 0; d < 360; d += 10) {
        double w = fld_spin_weight(d);
        num += w * E(d);
        den += w;
        if (d != 0 && d != 180) { num += w * E(d); den += w; }
    }
#undef E
    double spw = num / den, pir = 0.12 * lw + 0.44 * er + 0.44 * spw;
    CHECK("spin.curves", fabs(sp.lw - sp.sp - 10 * log10(lw / spw)) < 1e-12 && fabs(sp.lw - sp.er - 10 * log10(lw / er)) < 1e-12 &&
                             fabs(sp.pir - sp.on - 10 * log10(pir / 2)) < 1e-12 && fabs(sp.rear_b - sp.on - 10 * log10(re / 2)) < 1e-12,
          "spdi %g (want %g), erdi %g (want %g)", sp.spdi, 10 * log10(lw / spw), sp.erdi, 10 * log10(lw / er));
}

int main(void)
{
    test_sphere();
    test_piston();
    test_mesh();
    test_rayleigh();
    test_bem();
    test_edge();
    test_spin();
    return unit_failures != 0;
}
