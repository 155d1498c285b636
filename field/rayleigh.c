/* The Rayleigh integral on a plane mesh (formulas in rayleigh.h). */
#include "rayleigh.h"
#include "vec.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"
#include "quad.h"

#define NOUT 2              /* outer Gauss points per direction (Z) */

typedef struct rfacet {
    fld_facet f;
    fld_qp far2[4], far3[9], far4[16];
    int n2, n3, n4;
    int uniform;            /* every source's velocity is one value on this facet */
    /* the shape functions in the facet's plane: 2D basis, and for a quad
     * p(xi, eta) = a0 + a1 xi + a2 eta + a3 xi eta; for a triangle the
     * inverse of [p1 - p0, p2 - p0] */
    double o[3], e1[3], e2[3];
    double a[4][2], tinv[2][2];
} rfacet;

static void plane_setup(rfacet *rf)
{
    const fld_facet *f = &rf->f;
    double d[3] = {f->v[1][0] - f->v[0][0], f->v[1][1] - f->v[0][1], f->v[1][2] - f->v[0][2]};
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int c = 0; c < 3; c++) { rf->o[c] = f->v[0][c]; rf->e1[c] = d[c] / l; }
    rf->e2[0] = f->n[1] * rf->e1[2] - f->n[2] * rf->e1[1];
    rf->e2[1] = f->n[2] * rf->e1[0] - f->n[0] * rf->e1[2];
    rf->e2[2] = f->n[0] * rf->e1[1] - f->n[1] * rf->e1[0];
    double p[4][2];
    for (int i = 0; i < f->nv; i++) {
        double r[3] = {f->v[i][0] - rf->o[0], f->v[i][1] - rf->o[1], f->v[i][2] - rf->o[2]};
        p[i][0] = r[0] * rf->e1[0] + r[1] * rf->e1[1] + r[2] * rf->e1[2];
        p[i][1] = r[0] * rf->e2[0] + r[1] * rf->e2[1] + r[2] * rf->e2[2];
    }
    if (f->nv == 3) {
        double m00 = p[1][0] - p[0][0], m01 = p[2][0] - p[0][0], m10 = p[1][1] - p[0][1], m11 = p[2][1] - p[0][1];
        double det = m00 * m11 - m01 * m10;
        rf->tinv[0][0] = m11 / det;
        rf->tinv[0][1] = -m01 / det;
        rf->tinv[1][0] = -m10 / det;
        rf->tinv[1][1] = m00 / det;
        rf->a[0][0] = p[0][0];
        rf->a[0][1] = p[0][1];
        return;
    }
    for (int c = 0; c < 2; c++) {
        rf->a[0][c] = 0.25 * (p[0][c] + p[1][c] + p[2][c] + p[3][c]);
        rf->a[1][c] = 0.25 * (-p[0][c] + p[1][c] + p[2][c] - p[3][c]);
        rf->a[2][c] = 0.25 * (-p[0][c] - p[1][c] + p[2][c] + p[3][c]);
        rf->a[3][c] = 0.25 * (p[0][c] - p[1][c] + p[2][c] - p[3][c]);
    }
}

static double cross2(const double *a, const double *b) { return a[0] * b[1] - a[1] * b[0]; }

/* shape functions at a point y of the facet's plane: the bilinear map
 * inverted in closed form, (a2 x a3) eta^2 + (a2 x a1 - d x a3) eta - d x a1 = 0 */
static void shape_at(const rfacet *rf, const double *y, double *N)
{
    double r[3] = {y[0] - rf->o[0], y[1] - rf->o[1], y[2] - rf->o[2]};
    double q[2] = {r[0] * rf->e1[0] + r[1] * rf->e1[1] + r[2] * rf->e1[2], r[0] * rf->e2[0] + r[1] * rf->e2[1] + r[2] * rf->e2[2]};
    if (rf->f.nv == 3) {
        double dx = q[0] - rf->a[0][0], dy = q[1] - rf->a[0][1];
        double b = rf->tinv[0][0] * dx + rf->tinv[0][1] * dy, c = rf->tinv[1][0] * dx + rf->tinv[1][1] * dy;
        N[0] = 1 - b - c;
        N[1] = b;
        N[2] = c;
        N[3] = 0;
        return;
    }
    const double(*a)[2] = rf->a;
    double d[2] = {q[0] - a[0][0], q[1] - a[0][1]};
    double A = cross2(a[2], a[3]), B = cross2(a[2], a[1]) - cross2(d, a[3]), C = -cross2(d, a[1]);
    double eta;
    double scale = fabs(B) + fabs(C) + 1e-300;
    if (fabs(A) < 1e-12 * scale) eta = -C / B;
    else {
        double disc = sqrt(fmax(0, B * B - 4 * A * C));
        /* the root by the stable formula; the one nearer the square [-1, 1] */
        double q1 = -0.5 * (B + (B >= 0 ? disc : -disc)), r1 = q1 / A, r2 = q1 != 0 ? C / q1 : r1;
        eta = fabs(r1) <= fabs(r2) ? r1 : r2;
    }
    double g[2] = {a[1][0] + a[3][0] * eta, a[1][1] + a[3][1] * eta};
    double xi = ((d[0] - a[2][0] * eta) * g[0] + (d[1] - a[2][1] * eta) * g[1]) / (g[0] * g[0] + g[1] * g[1]);
    N[0] = 0.25 * (1 - xi) * (1 - eta);
    N[1] = 0.25 * (1 + xi) * (1 - eta);
    N[2] = 0.25 * (1 + xi) * (1 + eta);
    N[3] = 0.25 * (1 - xi) * (1 + eta);
}

typedef struct rayleigh {
    fld_model base;
    int nf;                 /* facets that radiate (the union of the sources') */
    rfacet *fc;
    double complex *v;      /* v[(j nf + e) 4 + a]: source j's velocity at node a of facet e */
    unsigned char *has;     /* has[j nf + e]: facet e belongs to source j */
} rayleigh;

typedef struct rsol {
    fld_sol base;
    double complex *Z;      /* computed when first asked for */
} rsol;

static void compute_z(rsol *s);

/* ---- the inner integral over one facet ---------------------------------------- */

/* out[a] = integral over the facet of N_a(y) e^{-jkR}/R dS, R = |x - y|, x
 * near the facet: polar coordinates about the foot x0 of x (see rayleigh.h). */
static void near_green(const rfacet *rf, const double *x, double k, double complex *out)
{
    const fld_facet *f = &rf->f;
    const double *n = f->n;
    double h = (x[0] - f->v[0][0]) * n[0] + (x[1] - f->v[0][1]) * n[1] + (x[2] - f->v[0][2]) * n[2];
    double x0[3] = {x[0] - h * n[0], x[1] - h * n[1], x[2] - h * n[2]}, ha = fabs(h);
    enum { NS = 10, NR = 8 };
    double sx[NS], sw[NS], rx[NR], rw[NR];
    fld_gauss_legendre(NS, sx, sw);
    fld_gauss_legendre(NR, rx, rw);
    for (int a = 0; a < 4; a++) out[a] = 0;
    for (int ed = 0; ed < f->nv; ed++) {
        const double *Va = f->v[ed], *Vb = f->v[(ed + 1) % f->nv];
        double e[3] = {Vb[0] - Va[0], Vb[1] - Va[1], Vb[2] - Va[2]}, w0[3] = {Va[0] - x0[0], Va[1] - x0[1], Va[2] - x0[2]};
        double L2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2], L = sqrt(L2);
        double cr[3] = {w0[1] * e[2] - w0[2] * e[1], w0[2] * e[0] - w0[0] * e[2], w0[0] * e[1] - w0[1] * e[0]};
        double A2 = cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2];     /* twice the signed area */
        if (fabs(A2) <= 1e-14 * L2) continue;                       /* the foot on this edge's line */
        double s0 = -(w0[0] * e[0] + w0[1] * e[1] + w0[2] * e[2]) / L2, d = fabs(A2) / L, de = hypot(d, h);
        /* s nodes: a sinh map about the foot when it is close to the edge's line */
        double s[NS], ws[NS];
        if (de < 0.5 * L) {
            double c = de / L, ta = asinh((0 - s0) / c), tb = asinh((1 - s0) / c);
            for (int i = 0; i < NS; i++) {
                double t = ta + (tb - ta) * 0.5 * (sx[i] + 1);
                s[i] = s0 + c * sinh(t);
                ws[i] = sw[i] * 0.5 * (tb - ta) * c * cosh(t);
            }
        } else
            for (int i = 0; i < NS; i++) {
                s[i] = 0.5 * (sx[i] + 1);
                ws[i] = 0.5 * sw[i];
            }
        for (int i = 0; i < NS; i++) {
            double wv[3] = {w0[0] + s[i] * e[0], w0[1] + s[i] * e[1], w0[2] + s[i] * e[2]};
            double W2 = wv[0] * wv[0] + wv[1] * wv[1] + wv[2] * wv[2], W = sqrt(W2);
            double rmax = sqrt(h * h + W2), span = rmax - ha;
            double complex acc[4] = {0, 0, 0, 0};
            for (int j = 0; j < NR; j++) {
                /* R = ha + span (1 - cos t)/2, t in [0, pi]: smooth where u = sqrt(R^2 - h^2) starts */
                double t = M_PI / 2 * (rx[j] + 1), R = ha + span * (1 - cos(t)) / 2;
                double wR = rw[j] * M_PI / 2 * span * sin(t) / 2;
                double u = sqrt(fmax(0, R * R - h * h)) / W;
                double complex g = wR * fld_expmj(k * R);
                if (rf->uniform) {
                    acc[0] += g;
                    continue;
                }
                double y[3] = {x0[0] + u * wv[0], x0[1] + u * wv[1], x0[2] + u * wv[2]}, N[4];
                shape_at(rf, y, N);
                for (int a = 0; a < f->nv; a++) acc[a] += g * N[a];
            }
            for (int a = 0; a < f->nv; a++) out[a] += A2 * ws[i] / W2 * acc[a];
        }
    }
    /* uniform velocities: the whole integral, shared equally (sum_a N_a = 1) */
    if (rf->uniform) {
        double complex t = out[0] / f->nv;
        for (int a = 0; a < f->nv; a++) out[a] = t;
    }
}

/* out[a] for a point anywhere: Gauss where the facet is far, the polar rule near */
static void facet_green(const rfacet *rf, const double *x, double k, double complex *out)
{
    const fld_facet *f = &rf->f;
    double dx = x[0] - f->c[0], dy = x[1] - f->c[1], dz = x[2] - f->c[2], r = sqrt(dx * dx + dy * dy + dz * dz);
    if (r < 2 * f->size) {
        near_green(rf, x, k, out);
        return;
    }
    const fld_qp *q = r < 4 * f->size ? rf->far4 : r < 8 * f->size ? rf->far3 : rf->far2;
    int nq = r < 4 * f->size ? rf->n4 : r < 8 * f->size ? rf->n3 : rf->n2;
    for (int a = 0; a < 4; a++) out[a] = 0;
    for (int i = 0; i < nq; i++) {
        double ex = x[0] - q[i].x[0], ey = x[1] - q[i].x[1], ez = x[2] - q[i].x[2], R = sqrt(ex * ex + ey * ey + ez * ez);
        double complex g = q[i].w * fld_expmj(k * R) / R;
        for (int a = 0; a < f->nv; a++) out[a] += g * q[i].N[a];
    }
}

/* pressure of every source at x */
static void pressure_at(const rayleigh *m, const double *x, double k, double omega, double complex *p)
{
    int ns = m->base.nsrc;
    for (int j = 0; j < ns; j++) p[j] = 0;
    for (int e = 0; e < m->nf; e++) {
        double complex I4[4];
        facet_green(&m->fc[e], x, k, I4);
        for (int j = 0; j < ns; j++) {
            if (!m->has[(size_t)j * m->nf + e]) continue;
            const double complex *v = m->v + 4 * ((size_t)j * m->nf + e);
            p[j] += v[0] * I4[0] + v[1] * I4[1] + v[2] * I4[2] + v[3] * I4[3];
        }
    }
    double complex c = I * omega * m->base.med.rho / (2 * M_PI);
    for (int j = 0; j < ns; j++) p[j] *= c;
}

/* (a solution serves one thread at a time: Z is filled in on the first call) */
static void ray_z(const fld_sol *s, double complex *Z)
{
    rsol *r = (rsol *)s;
    int n = s->model->nsrc;
    if (!r->Z) compute_z(r);
    memcpy(Z, r->Z, sizeof *Z * (size_t)n * (size_t)n);
}

static int ray_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    const rayleigh *m = (const rayleigh *)s->model;
    for (int q = 0; q < np; q++) {
        const double *x = xyz + 3 * q;
        if (x[2] < 0) {
            snprintf(err, errlen, "point (%g, %g, %g) m is behind the baffle (z < 0)", x[0], x[1], x[2]);
            return -1;
        }
        pressure_at(m, x, s->k, s->omega, p + (size_t)q * m->base.nsrc);
    }
    return 0;
}

static void ray_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    const rayleigh *m = (const rayleigh *)s->model;
    int ns = m->base.nsrc;
    double complex c = I * s->omega * m->base.med.rho / (2 * M_PI);
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        double complex *pq = p + (size_t)q * ns;
        for (int j = 0; j < ns; j++) pq[j] = 0;
        if (d[2] < 0) continue;
        for (int e = 0; e < m->nf; e++) {
            const rfacet *rf = &m->fc[e];
            double complex I4[4] = {0, 0, 0, 0};
            for (int i = 0; i < rf->n4; i++) {
                const fld_qp *g = &rf->far4[i];
                double complex ph = g->w * conj(fld_expmj(s->k * (d[0] * g->x[0] + d[1] * g->x[1] + d[2] * g->x[2])));
                for (int a = 0; a < rf->f.nv; a++) I4[a] += ph * g->N[a];
            }
            for (int j = 0; j < ns; j++) {
                if (!m->has[(size_t)j * m->nf + e]) continue;
                const double complex *v = m->v + 4 * ((size_t)j * m->nf + e);
                pq[j] += v[0] * I4[0] + v[1] * I4[1] + v[2] * I4[2] + v[3] * I4[3];
            }
        }
        for (int j = 0; j < ns; j++) pq[j] *= c;
    }
}

static void ray_sol_free(fld_sol *s)
{
    rsol *r = (rsol *)s;
    ms_free(r->Z);
    ms_free(r);
}

static const fld_sol_ops sol_ops = {ray_z, ray_pressure, ray_far, ray_sol_free};

static fld_sol *ray_solve(const fld_model *mb, double f, char *err, size_t errlen)
{
    rsol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(&s->base, &sol_ops, mb, f);
    return &s->base;
}

/* Z_ij = integral of conj(v_i) p_j: the outer integral at each facet's Gauss points */
static void compute_z(rsol *s)
{
    const rayleigh *m = (const rayleigh *)s->base.model;
    int ns = m->base.nsrc;
    s->Z = ms_xcalloc((size_t)ns * (size_t)ns, sizeof *s->Z);
    double complex *p = ms_xmalloc(sizeof *p * (size_t)ns);
    for (int e = 0; e < m->nf; e++) {
        const rfacet *rf = &m->fc[e];
        fld_qp q[NOUT * NOUT];
        int nq = fld_facet_gauss(&rf->f, NOUT, q);
        for (int g = 0; g < nq; g++) {
            pressure_at(m, q[g].x, s->base.k, s->base.omega, p);
            for (int i = 0; i < ns; i++) {
                if (!m->has[(size_t)i * m->nf + e]) continue;
                const double complex *v = m->v + 4 * ((size_t)i * m->nf + e);
                double complex vi = 0;
                for (int a = 0; a < rf->f.nv; a++) vi += v[a] * q[g].N[a];
                for (int j = 0; j < ns; j++) s->Z[(size_t)i * ns + j] += q[g].w * conj(vi) * p[j];
            }
        }
    }
    ms_free(p);
}

static void ray_free(fld_model *mb)
{
    rayleigh *m = (rayleigh *)mb;
    ms_free(m->fc);
    ms_free(m->v);
    ms_free(m->has);
    ms_free(m);
}

static const fld_model_ops model_ops = {ray_solve, ray_free};

fld_model *fld_rayleigh_new(const fld_mesh *mesh, const fld_source *src, int n, fld_medium med, char *err, size_t errlen)
{
    if (n < 1) {
        snprintf(err, errlen, "a Rayleigh model needs at least one source");
        return NULL;
    }
    if (fld_mesh_check_facets(mesh, err, errlen)) return NULL;
    /* the facets of the sources' groups */
    int *idx = ms_xmalloc(sizeof(int) * (size_t)(mesh->ne > 0 ? mesh->ne : 1)), nf = 0;
    for (int e = 0; e < mesh->ne; e++) {
        int used = 0;
        for (int j = 0; j < n; j++) used |= mesh->group[e] == src[j].group;
        if (used) idx[nf++] = e;
    }
    rayleigh *m = ms_xcalloc(1, sizeof *m);
    m->base.ops = &model_ops;
    m->base.med = med;
    m->base.nsrc = n;
    m->base.half_space = 1;
    m->nf = nf;
    m->fc = ms_xcalloc((size_t)(nf > 0 ? nf : 1), sizeof *m->fc);
    m->v = ms_xcalloc((size_t)n * (size_t)(nf > 0 ? nf : 1) * 4, sizeof *m->v);
    m->has = ms_xcalloc((size_t)n * (size_t)(nf > 0 ? nf : 1), 1);
    double ext = 0;
    for (int i = 0; i < nf; i++) {
        rfacet *rf = &m->fc[i];
        fld_mesh_facet(mesh, idx[i], &rf->f);
        if (fabs(rf->f.n[2] - 1) > 1e-9 || fabs(rf->f.c[2]) > 1e-9 * rf->f.size) {
            snprintf(err, errlen, "facet %d is not in the baffle plane z = 0 with its normal along +z", idx[i] + 1);
            ray_free(&m->base);
            ms_free(idx);
            return NULL;
        }
        plane_setup(rf);
        rf->n2 = fld_facet_gauss(&rf->f, 2, rf->far2);
        rf->n3 = fld_facet_gauss(&rf->f, 3, rf->far3);
        rf->n4 = fld_facet_gauss(&rf->f, 4, rf->far4);
        for (int a = 0; a < rf->f.nv; a++) ext = fmax(ext, hypot(rf->f.v[a][0], rf->f.v[a][1]));
    }
    m->base.radius = ext;
    for (int j = 0; j < n; j++) {
        double S = fld_mesh_group_area(mesh, src[j].group);
        if (!(S > 0)) {
            snprintf(err, errlen, "source %d: group %d has no facets", j + 1, src[j].group);
            ray_free(&m->base);
            ms_free(idx);
            return NULL;
        }
        for (int i = 0; i < nf; i++) {
            int e = idx[i];
            if (mesh->group[e] != src[j].group) continue;
            m->has[(size_t)j * nf + i] = 1;
            double complex *v = m->v + 4 * ((size_t)j * nf + i);
            for (int a = 0; a < m->fc[i].f.nv; a++) v[a] = src[j].vn ? src[j].vn[mesh->conn[4 * e + a]] : 1 / S;
        }
    }
    for (int i = 0; i < nf; i++) {
        m->fc[i].uniform = 1;
        for (int j = 0; j < n; j++) {
            const double complex *v = m->v + 4 * ((size_t)j * nf + i);
            for (int a = 1; a < m->fc[i].f.nv; a++) m->fc[i].uniform &= v[a] == v[0];
        }
    }
    ms_free(idx);
    return &m->base;
}
