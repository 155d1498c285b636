/* Facet integrals of the BEM (formulas in bemint.h). */
#include "bemint.h"
#include "vec.h"
#include <math.h>
#include "field.h"


/* F(r) = (e^{-jkr} - 1)/(4 pi r) and F'(r) = (1 - (1 + jkr) e^{-jkr})/(4 pi r^2), by their series
 * where kr is small (no cancellation) */
static void fdyn(double k, double r, double complex *F, double complex *dF)
{
    double x = k * r;
    if (x < 0.5) {
        /* e^{-jx} - 1 = sum_{m>=1} (-jx)^m/m!; 1 - (1 + jx) e^{-jx} = sum_{m>=2} (m-1) (-jx)^m/m! */
        double complex t = 1, f = 0, d = 0;
        for (int m = 1; m <= 14; m++) {
            t *= -I * x / m;
            f += t;
            if (m >= 2) d += (m - 1) * t;
        }
        *F = k * f / x / (4 * M_PI);
        *dF = k * k * d / (x * x) / (4 * M_PI);
        return;
    }
    double s, c;
    sincos(x, &s, &c);
    double complex e = c - I * s;
    *F = (e - 1) / (4 * M_PI * r);
    *dF = (1 - (1 + I * x) * e) / (4 * M_PI * r * r);
}

void fld_bemint_far(const fld_qp *q, int nq, const double *n, const double *x, const double *nx, double k,
                    fld_bemint *out)
{
    double complex S = 0, K = 0, Kt = 0, H = 0;
    double nn = fld_dot3(nx, n);
    for (int i = 0; i < nq; i++) {
        double d[3] = {x[0] - q[i].x[0], x[1] - q[i].x[1], x[2] - q[i].x[2]};
        double r2 = fld_dot3(d, d), r = sqrt(r2), ri = 1 / r;
        double a = fld_dot3(d, nx) * ri, b = fld_dot3(d, n) * ri;      /* r^.nx, r^.ny */
        double complex G = q[i].w * fld_expmj(k * r) * ri / (4 * M_PI), jk = I * k * r;
        S += G;
        K += G * (1 + jk) * b * ri;
        Kt -= G * (1 + jk) * a * ri;
        H += G * ri * ri * ((1 + jk) * nn - (3 + 3 * jk - k * k * r2) * a * b);
    }
    out->S = S;
    out->K = K;
    out->Kt = Kt;
    out->H = H;
}

void fld_bemint_far_sk(const fld_qp *q, int nq, const double *n, const double *x, double k, double complex *S,
                       double complex *K)
{
    double complex s = 0, kk = 0;
    for (int i = 0; i < nq; i++) {
        double d[3] = {x[0] - q[i].x[0], x[1] - q[i].x[1], x[2] - q[i].x[2]};
        double r2 = fld_dot3(d, d), r = sqrt(r2), ri = 1 / r;
        double b = fld_dot3(d, n) * ri;
        double complex G = q[i].w * fld_expmj(k * r) * ri / (4 * M_PI), jk = I * k * r;
        s += G;
        kk += G * (1 + jk) * b * ri;
    }
    *S = s;
    *K = kk;
}

/* The closed forms of the static kernel over the polygon (bemint.h), from x
 * at signed height h (0 for the facet's own collocation point): the
 * integral of 1/r (I1), the sum of the edges' angles b_e (the solid angle is
 * sign(h) times it), the in-plane part sum m L_e of the integral of
 * (x - y)/r^3, and, when nx is given, the sum over the edges of
 * (E_e x nx) . t of Maue's line integral. */
typedef struct statics {
    double h, I1, beta, Vp[3], Hline;
} statics;

static void poly_statics(const fld_facet *f, const double *x, const double *nx, int self, statics *st)
{
    const double *n = f->n;
    double h = (x[0] - f->v[0][0]) * n[0] + (x[1] - f->v[0][1]) * n[1] + (x[2] - f->v[0][2]) * n[2];
    if (self) h = 0;
    double x0[3] = {x[0] - h * n[0], x[1] - h * n[1], x[2] - h * n[2]}, ha = fabs(h);
    st->h = h;
    st->I1 = st->beta = st->Hline = 0;
    st->Vp[0] = st->Vp[1] = st->Vp[2] = 0;
    for (int e = 0; e < f->nv; e++) {
        const double *pa = f->v[e], *pb = f->v[(e + 1) % f->nv];
        double t[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]}, L = sqrt(fld_dot3(t, t));
        for (int c = 0; c < 3; c++) t[c] /= L;
        double m[3];
        fld_cross3(t, n, m);
        double w0[3] = {pa[0] - x0[0], pa[1] - x0[1], pa[2] - x0[2]};
        double sa = fld_dot3(w0, t), sb = sa + L, d = fld_dot3(w0, m);
        double xa[3] = {x[0] - pa[0], x[1] - pa[1], x[2] - pa[2]}, xb[3] = {x[0] - pb[0], x[1] - pb[1], x[2] - pb[2]};
        double Ra = sqrt(fld_dot3(xa, xa)), Rb = sqrt(fld_dot3(xb, xb)), R02 = d * d + h * h;
        /* integral of 1/r along the edge, from the end that keeps R + s away from cancellation */
        double Le = sa + sb >= 0 ? log((Rb + sb) / (Ra + sa)) : log((Ra - sa) / (Rb - sb));
        double be = R02 > 1e-28 * L * L ? atan(d * sb / (R02 + ha * Rb)) - atan(d * sa / (R02 + ha * Ra)) : 0;
        st->I1 += d * Le - ha * be;
        st->beta += be;
        for (int c = 0; c < 3; c++) st->Vp[c] += m[c] * Le;
        if (!nx) continue;
        /* Maue's static line integral: (E_e x nx) . t, E_e = integral of (x - y)/r^3 dl; only its
         * part along dv (the perpendicular from the edge's line to x) counts */
        double s0 = fld_dot3(xa, t);
        double dv[3] = {xa[0] - s0 * t[0], xa[1] - s0 * t[1], xa[2] - s0 * t[2]}, D2 = fld_dot3(dv, dv);
        double ua = -s0, ub = L - s0, phi;
        if (ua * ub > 0) phi = (ub * ub - ua * ua) / (Ra * Rb * (ub * Ra + ua * Rb));   /* [u/(D^2 R)], stable */
        else phi = (ub / Rb - ua / Ra) / D2;
        double nxt[3];
        fld_cross3(nx, t, nxt);
        st->Hline += fld_dot3(dv, nxt) * phi;                                                /* (dv x nx).t = dv.(nx x t) */
    }
}

double fld_bemint_solid_angle(const fld_facet *f, const double *x)
{
    statics st;
    poly_statics(f, x, NULL, 0, &st);
    return st.h > 0 ? st.beta : st.h < 0 ? -st.beta : 0;
}

void fld_bemint_near(const fld_facet *f, const double *x, const double *nx, double k, int self, fld_bemint *out)
{
    const double *n = f->n;
    statics st;
    poly_statics(f, x, nx, self, &st);
    double h = st.h, I1 = st.I1, beta = st.beta, *Vp = st.Vp, Hline = st.Hline;
    double sgn = h > 0 ? 1 : h < 0 ? -1 : 0, Om = sgn * beta;
    double V[3] = {n[0] * Om + Vp[0], n[1] * Om + Vp[1], n[2] * Om + Vp[2]};
    double complex S = I1 / (4 * M_PI), K = self ? 0 : Om / (4 * M_PI), Kt = self ? 0 : -fld_dot3(nx, V) / (4 * M_PI);
    double complex Hs = -Hline / (4 * M_PI);
    /* the smooth rest by Gauss points: on the facet (F, F' r^.n) and along its edges (F' (r^ x nx).t) */
    fld_qp q[16];
    int nq = fld_facet_gauss(f, 4, q);
    double complex SF = 0, KF = 0, KtF = 0;
    for (int i = 0; i < nq; i++) {
        double d[3] = {x[0] - q[i].x[0], x[1] - q[i].x[1], x[2] - q[i].x[2]}, r = sqrt(fld_dot3(d, d));
        double complex F, dF;
        fdyn(k, r, &F, &dF);
        SF += q[i].w * F;
        if (!self && r > 0) {
            KF -= q[i].w * dF * fld_dot3(d, n) / r;
            KtF += q[i].w * dF * fld_dot3(d, nx) / r;
        }
    }
    double gx[6], gw[6];
    fld_gauss_legendre(6, gx, gw);
    double complex HF = 0;
    for (int e = 0; e < f->nv; e++) {
        const double *pa = f->v[e], *pb = f->v[(e + 1) % f->nv];
        double t[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]}, L = sqrt(fld_dot3(t, t));
        for (int c = 0; c < 3; c++) t[c] /= L;
        double nxt[3];
        fld_cross3(nx, t, nxt);
        for (int i = 0; i < 6; i++) {
            double s = 0.5 * L * (gx[i] + 1), y[3] = {pa[0] + s * t[0], pa[1] + s * t[1], pa[2] + s * t[2]};
            double d[3] = {x[0] - y[0], x[1] - y[1], x[2] - y[2]}, r = sqrt(fld_dot3(d, d));
            double complex F, dF;
            fdyn(k, r, &F, &dF);
            /* + integral of F'(r) (r^ x nx) . t dl, (r^ x nx) . t = r^ . (nx x t) */
            HF += 0.5 * L * gw[i] * dF * fld_dot3(d, nxt) / r;
        }
    }
    out->S = S + SF;
    out->K = K + KF;
    out->Kt = Kt + KtF;
    out->H = k * k * fld_dot3(nx, n) * (S + SF) + Hs + HF;
}
