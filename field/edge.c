/* Edge diffraction of a flat baffle (formulas in edge.h). */
#include "edge.h"
#include "vec.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

typedef struct edge {
    double a[3], e[3];      /* start, unit direction */
    double L;
    double u0[3];           /* in the face, from the edge into the baffle */
} edge;

typedef struct edgemodel {
    fld_model base;
    fld_model *inf;         /* the pistons in the infinite baffle: Z and the direct field */
    fld_piston *p;
    int ne;
    edge *ed;
    double nu, wedge, ext;
} edgemodel;

typedef struct esol {
    fld_sol base;
    fld_sol *inf;
} esol;


/* cylindrical coordinates of x about edge ed: r, theta in [0, 2 pi), z */
static void cyl(const edge *ed, const double *x, double *r, double *th, double *z)
{
    double q[3] = {x[0] - ed->a[0], x[1] - ed->a[1], x[2] - ed->a[2]};
    *z = fld_dot3(q, ed->e);
    double qp[3] = {q[0] - *z * ed->e[0], q[1] - *z * ed->e[1], q[2] - *z * ed->e[2]};
    *r = sqrt(fld_dot3(qp, qp));
    double t = atan2(qp[2], fld_dot3(qp, ed->u0));     /* the face's normal is +z */
    if (t < 0) t += 2 * M_PI;
    *th = t;
}

/* beta(z) / (m l) and m + l at z, for the terms not left out */
static double beta_ml(double z, double rs, double zs, double rr, double zr, double nu, const double *snf, const double *cnf,
                      const int *use, double *path)
{
    double m = hypot(rs, z - zs), l = hypot(rr, z - zr);
    double y = (m * l + (z - zs) * (z - zr)) / (rs * rr);
    if (y < 1) y = 1;
    double t = y + sqrt(y * y - 1), cnh = 0.5 * (exp(nu * log(t)) + exp(-nu * log(t)));
    double b = 0;
    for (int i = 0; i < 4; i++)
        if (use[i]) b += snf[i] / (cnh - cnf[i]);
    *path = m + l;
    return b / (m * l);
}

/* 8-point Gauss-Legendre over the panel [a0, a1] of the terms in use */
typedef struct egeo {
    double rs, zs, rr, zr, nu;
    const double *snf, *cnf;
} egeo;

static double complex panel(const egeo *g, const int *use, double k, double a0, double a1)
{
    static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                 0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
    static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    double c = 0.5 * (a0 + a1), h = 0.5 * (a1 - a0);
    double complex acc = 0;
    for (int i = 0; i < 8; i++) {
        double path, v = beta_ml(c + h * gx[i], g->rs, g->zs, g->rr, g->zr, g->nu, g->snf, g->cnf, use, &path);
        acc += fabs(h) * gw[i] * v * fld_expmj(k * path);
    }
    return acc;
}

/* The diffracted field of one edge at receiver x from the source point s on
 * the face (free-field amplitude 1: p = e^{-jkr}/r): 0 when x is behind the
 * wedge; *half set when x is on the zone boundary of this edge. */
static double complex edge_tf(const edgemodel *m, const edge *ed, const double *s, const double *x, double k, int *half)
{
    double rs, ts, zs, rr, tr, zr;
    cyl(ed, s, &rs, &ts, &zs);
    cyl(ed, x, &rr, &tr, &zr);
    ts = 0;                                 /* the source lies on the face */
    if (tr > m->wedge + 1e-12 || rr <= 1e-12 * ed->L || rs <= 1e-12 * ed->L) return 0;
    double nu = m->nu, fi[4] = {M_PI + ts + tr, M_PI + ts - tr, M_PI - ts + tr, M_PI - ts - tr};
    double snf[4], cnf[4];
    int use[4], near[4], anynear = 0;
    for (int i = 0; i < 4; i++) {
        double a = nu * fi[i];
        snf[i] = sin(a);
        cnf[i] = cos(a);
        /* on the zone boundary: the term left out (and the direct field halved by the caller) */
        use[i] = !(fabs(a) < 1e-10 || fabs(a - 2 * M_PI) < 1e-10);
        if (!use[i]) *half = 1;
        near[i] = use[i] && (fabs(a) < 0.05 || fabs(a - 2 * M_PI) < 0.05);
        anynear |= near[i];
    }
    /* the apex: the edge point of the shortest path */
    double za = (rs * zr + rr * zs) / (rs + rr), L = ed->L;
    double m0 = hypot(rs, za - zs), l0 = hypot(rr, za - zr), R0 = m0 + l0;
    double dz = 1e-3 * fmin(rs, rr);
    int apex_in = za > 0 && za < L;
    /* panels: graded geometrically from the apex (the integrand peaks there), none longer than
     * half a wavelength of the path's variation; 8 Gauss points each */
    egeo g = {rs, zs, rr, zr, nu, snf, cnf};
    double lmax = k > 0 ? fmin(L, M_PI / k) : L;
    double complex acc = 0;
    for (int side = 0; side < 2; side++) {
        /* from the apex (or the nearer end) outwards: side 0 towards z = 0, side 1 towards z = L */
        double start = apex_in ? za : (za <= 0 ? 0 : L), stop = side ? L : 0;
        if ((side == 0 && start <= 0) || (side == 1 && start >= L)) continue;
        double dir = side ? 1 : -1, len = fabs(stop - start), pos = 0;
        /* the integrand peaks sharply at the apex only near a zone boundary */
        double first = apex_in && anynear ? dz : 0, step = fmax(1e-4 * len, fmin(anynear ? dz : 0.05 * fmin(rs, rr), len));
        if (first > len) first = len;
        pos = first;
        while (pos < len) {
            double hi = fmin(len, pos + fmin(step, lmax));
            acc += panel(&g, use, k, start + dir * pos, start + dir * hi);
            pos = hi;
            step *= 2;
        }
        if (first > 0) {
            /* the apex region [za - dz, za + dz] on this side: the peaking terms in closed form, the others numerically */
            int other[4];
            for (int i = 0; i < 4; i++) other[i] = use[i] && !near[i];
            acc += panel(&g, other, k, start, start + dir * first);
            for (int i = 0; i < 4; i++) {
                if (!near[i]) continue;
                /* sin(nu phi)/(nu^2 eta^2/2 + 1 - cos(nu phi)), eta = R0 (z - za)/(m0 l0), over [0, first]:
                 * the integral times -nu/(4 pi) is added below with that factor */
                double q = sqrt(2 * (1 - cnf[i])), a = nu * R0 / (q * m0 * l0);
                /* integral of sin/(...) dz / (m0 l0) = (2 sin / (q^2)) atan(a first) / a / (m0 l0) */
                acc += 2 * snf[i] / (q * q) * atan(a * first) / a / (m0 * l0) * fld_expmj(k * R0);
            }
        }
    }
    return -nu / (4 * M_PI) * acc;
}

/* the pressure of every piston at x: direct (infinite baffle) plus the edges */
static int point_p(const fld_sol *s, const double *x, double complex *p, char *err, size_t errlen)
{
    const esol *es = (const esol *)s;
    const edgemodel *m = (const edgemodel *)s->model;
    int n = m->base.nsrc;
    double k = s->k;
    double complex *dir = ms_xmalloc(sizeof *dir * (size_t)n);
    int behind = x[2] < 0;
    if (!behind && fld_pressure(es->inf, 1, x, dir, err, errlen)) {
        ms_free(dir);
        return -1;
    }
    for (int j = 0; j < n; j++) {
        const fld_piston *pj = &m->p[j];
        double src[3] = {pj->x, pj->y, 0}, ka = k * pj->a;
        double complex A = I * s->omega * m->base.med.rho / (4 * M_PI) * (ka < 1e-8 ? 1 : 2 * j1(ka) / ka);
        int half = 0;
        double complex d = 0;
        for (int e = 0; e < m->ne; e++) d += edge_tf(m, &m->ed[e], src, x, k, &half);
        double complex direct = behind ? 0 : dir[j];
        /* beyond the baffle's outline in its plane, on a zone boundary: half the geometric field */
        if (half) direct *= 0.5;
        p[j] = direct + A * d;
    }
    ms_free(dir);
    return 0;
}

static void edge_z(const fld_sol *s, double complex *Z) { fld_z(((const esol *)s)->inf, Z); }

static int edge_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    int n = s->model->nsrc;
    for (int q = 0; q < np; q++)
        if (point_p(s, xyz + 3 * q, p + (size_t)q * n, err, errlen)) return -1;
    return 0;
}

/* far field: the field at a distance of 10^4 times the baffle's extent, its e^{-jkr}/r taken out
 * (exact in the limit for the direct part; edges along the direction stay regular at a finite distance) */
static void edge_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    const edgemodel *m = (const edgemodel *)s->model;
    int n = m->base.nsrc;
    double D = 1e4 * m->ext;
    char err[256];
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        double x[3] = {D * d[0], D * d[1], D * d[2]};
        double complex *pq = p + (size_t)q * n;
        if (point_p(s, x, pq, err, sizeof err))
            for (int j = 0; j < n; j++) pq[j] = 0;
        double sn, cs;
        sincos(s->k * D, &sn, &cs);
        for (int j = 0; j < n; j++) pq[j] *= D * (cs + I * sn);
    }
}

static void edge_sol_free(fld_sol *s)
{
    fld_sol_free(((esol *)s)->inf);
    ms_free(s);
}

static const fld_sol_ops sol_ops = {edge_z, edge_pressure, edge_far, edge_sol_free};

static fld_sol *edge_solve(const fld_model *mb, double f, char *err, size_t errlen)
{
    const edgemodel *m = (const edgemodel *)mb;
    fld_sol *inf = fld_solve(m->inf, f, err, errlen);
    if (!inf) return NULL;
    esol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(&s->base, &sol_ops, mb, f);
    s->inf = inf;
    return &s->base;
}

static void edge_free(fld_model *mb)
{
    edgemodel *m = (edgemodel *)mb;
    fld_model_free(m->inf);
    ms_free(m->p);
    ms_free(m->ed);
    ms_free(m);
}

static const fld_model_ops model_ops = {edge_solve, edge_free};

/* a straight edge from a to b of a baffle lying to its left (counter-clockwise outline) */
static void add_edge(edgemodel *m, const double *a, const double *b)
{
    edge *e = &m->ed[m->ne++];
    double d[3] = {b[0] - a[0], b[1] - a[1], 0};
    e->L = hypot(d[0], d[1]);
    memcpy(e->a, a, sizeof e->a);
    e->e[0] = d[0] / e->L;
    e->e[1] = d[1] / e->L;
    e->e[2] = 0;
    /* into the baffle: z x e */
    e->u0[0] = -e->e[1];
    e->u0[1] = e->e[0];
    e->u0[2] = 0;
}

fld_model *fld_edge_new(const fld_baffle *b, const fld_piston *p, int n, fld_medium med, char *err, size_t errlen)
{
    if (!(b->wedge >= M_PI && b->wedge <= 2 * M_PI)) {
        snprintf(err, errlen, "baffle edges: open angle %g rad, must be in [pi, 2 pi] (2 pi: a thin plate; 3 pi/2: a box; pi: no edge)",
                 b->wedge);
        return NULL;
    }
    int rect = b->shape == FLD_BAFFLE_RECT;
    if (rect ? !(b->w > 0 && b->hgt > 0) : !(b->r > 0)) {
        snprintf(err, errlen, "baffle: its dimensions must be positive");
        return NULL;
    }
    for (int i = 0; i < n; i++) {
        double xm = fabs(p[i].x) + p[i].a, ym = fabs(p[i].y) + p[i].a;
        if (rect ? (xm > b->w / 2 || ym > b->hgt / 2) : hypot(p[i].x, p[i].y) + p[i].a > b->r) {
            snprintf(err, errlen, "piston %d (radius %g m at %g, %g m) does not fit on the baffle", i + 1, p[i].a, p[i].x, p[i].y);
            return NULL;
        }
    }
    fld_model *inf = fld_piston_new(p, n, med, err, errlen);
    if (!inf) return NULL;
    edgemodel *m = ms_xcalloc(1, sizeof *m);
    m->base.ops = &model_ops;
    m->base.med = med;
    m->base.nsrc = n;
    m->inf = inf;
    m->p = ms_xmalloc(sizeof *m->p * (size_t)n);
    memcpy(m->p, p, sizeof *m->p * (size_t)n);
    m->wedge = b->wedge;
    m->nu = M_PI / b->wedge;
    if (rect) {
        double c[4][3] = {{-b->w / 2, -b->hgt / 2, 0}, {b->w / 2, -b->hgt / 2, 0}, {b->w / 2, b->hgt / 2, 0}, {-b->w / 2, b->hgt / 2, 0}};
        m->ed = ms_xmalloc(sizeof *m->ed * 4);
        for (int i = 0; i < 4; i++) add_edge(m, c[i], c[(i + 1) % 4]);
        m->ext = hypot(b->w, b->hgt) / 2;
    } else {
        int ns = 256;
        m->ed = ms_xmalloc(sizeof *m->ed * (size_t)ns);
        for (int i = 0; i < ns; i++) {
            double t0 = 2 * M_PI * i / ns, t1 = 2 * M_PI * (i + 1) / ns;
            double a[3] = {b->r * cos(t0), b->r * sin(t0), 0}, c[3] = {b->r * cos(t1), b->r * sin(t1), 0};
            add_edge(m, a, c);
        }
        m->ext = b->r;
    }
    m->base.radius = m->ext;
    return &m->base;
}
