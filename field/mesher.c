/* Surface meshes of boxes, cylinders, spheres and plates with circular
 * patches (see mesher.h). */
#include "mesher.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"
#include "tri2d.h"

double fld_polygon_radius(double a, int n) { return a * sqrt((2 * M_PI / n) / sin(2 * M_PI / n)); }

/* ---- a planar face in its own (u, v) coordinates ---------------------------- */

typedef struct face2d {
    int nn, capn;
    double *uv;
    int ne, cape;
    int *q;                 /* 4 per facet, q[3] = -1 for a triangle; counter-clockwise */
    int *grp;
    unsigned char *dead;    /* taken out of the background */
    unsigned char *disc;    /* part of a patch's disc */
} face2d;

static int f2_node(face2d *F, double u, double v)
{
    if (F->nn == F->capn) {
        F->capn = F->capn ? 2 * F->capn : 256;
        F->uv = ms_xrealloc(F->uv, sizeof(double) * 2 * (size_t)F->capn);
    }
    F->uv[2 * F->nn] = u;
    F->uv[2 * F->nn + 1] = v;
    return F->nn++;
}

static int f2_facet(face2d *F, int a, int b, int c, int d, int grp, int disc)
{
    if (F->ne == F->cape) {
        F->cape = F->cape ? 2 * F->cape : 256;
        F->q = ms_xrealloc(F->q, sizeof(int) * 4 * (size_t)F->cape);
        F->grp = ms_xrealloc(F->grp, sizeof(int) * (size_t)F->cape);
        F->dead = ms_xrealloc(F->dead, (size_t)F->cape);
        F->disc = ms_xrealloc(F->disc, (size_t)F->cape);
    }
    int *q = F->q + 4 * (size_t)F->ne;
    q[0] = a;
    q[1] = b;
    q[2] = c;
    q[3] = d;
    F->grp[F->ne] = grp;
    F->dead[F->ne] = 0;
    F->disc[F->ne] = (unsigned char)disc;
    return F->ne++;
}

static void f2_free(face2d *F)
{
    ms_free(F->uv);
    ms_free(F->q);
    ms_free(F->grp);
    ms_free(F->dead);
    ms_free(F->disc);
}

static void f2_grid(face2d *F, double w, double h, int nu, int nv)
{
    int base = F->nn;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) f2_node(F, -w / 2 + w * i / nu, -h / 2 + h * j / nv);
#define G(i, j) (base + (j) * (nu + 1) + (i))
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) f2_facet(F, G(i, j), G(i + 1, j), G(i + 1, j + 1), G(i, j + 1), 0, 0);
#undef G
}

/* O-grid disc: a core square of nc x nc cells, four blocks of nc x nr cells
 * mapped onto the arcs; ring[] gets the 4 nc boundary nodes, counter-
 * clockwise from the angle -45 degrees. */
static void f2_disc(face2d *F, double cu, double cv, double a, int nc, int nr, int grp, int *ring)
{
    double s = 0.42 * a;
    int nb = 4 * nc;
    int *core = ms_xmalloc(sizeof(int) * (size_t)(nc + 1) * (nc + 1));
    for (int j = 0; j <= nc; j++)
        for (int i = 0; i <= nc; i++) core[j * (nc + 1) + i] = f2_node(F, cu - s + 2 * s * i / nc, cv - s + 2 * s * j / nc);
    for (int j = 0; j < nc; j++)
        for (int i = 0; i < nc; i++)
            f2_facet(F, core[j * (nc + 1) + i], core[j * (nc + 1) + i + 1], core[(j + 1) * (nc + 1) + i + 1],
                     core[(j + 1) * (nc + 1) + i], grp, 1);
    /* the square's boundary, counter-clockwise from its corner at -45 degrees */
    int *sq = ms_xmalloc(sizeof(int) * (size_t)nb);
    for (int k = 0; k < nc; k++) {
        sq[k] = core[k * (nc + 1) + nc];                        /* right side, upwards */
        sq[nc + k] = core[nc * (nc + 1) + nc - k];              /* top, leftwards */
        sq[2 * nc + k] = core[(nc - k) * (nc + 1)];             /* left, downwards */
        sq[3 * nc + k] = core[k];                               /* bottom, rightwards */
    }
    int *prev = sq, *cur = ms_xmalloc(sizeof(int) * (size_t)nb);
    for (int l = 1; l <= nr; l++) {
        double t = (double)l / nr;
        for (int k = 0; k < nb; k++) {
            const double *e = F->uv + 2 * (size_t)sq[k];
            double th = -M_PI / 4 + 2 * M_PI * k / nb;
            double au = cu + a * cos(th), av = cv + a * sin(th);
            cur[k] = f2_node(F, (1 - t) * e[0] + t * au, (1 - t) * e[1] + t * av);
        }
        for (int k = 0; k < nb; k++) f2_facet(F, prev[k], cur[k], cur[(k + 1) % nb], prev[(k + 1) % nb], grp, 1);
        if (prev != sq) ms_free(prev);
        prev = cur;
        cur = ms_xmalloc(sizeof(int) * (size_t)nb);
    }
    memcpy(ring, prev, sizeof(int) * (size_t)nb);
    if (prev != sq) ms_free(prev);
    ms_free(cur);
    ms_free(sq);
    ms_free(core);
}

/* a patch as the face mesher sees it */
typedef struct circ {
    double u, v, a;         /* centre, polygon radius */
    int nc, nr, grp;        /* O-grid: 4 nc boundary points */
    double hc, reach;       /* boundary edge length; the background is taken out within reach */
    int *ring;
} circ;

static void circ_plan(circ *c, double a, double h, int grp)
{
    c->nc = (int)ceil(2 * M_PI * a / (4 * h));
    if (c->nc < 4) c->nc = 4;
    c->a = fld_polygon_radius(a, 4 * c->nc);
    c->hc = 2 * c->a * sin(M_PI / (4 * c->nc));
    c->nr = (int)ceil(0.58 * c->a / c->hc);
    if (c->nr < 1) c->nr = 1;
    c->grp = grp;
    /* room for rings of points growing from hc to h (see ring_points) */
    double r = c->a, hj = c->hc;
    if (hj >= 0.7 * h) c->reach = c->a + 0.35 * h;
    else {
        while (hj < h) {
            hj = fmin(h, 1.5 * hj);
            r += 0.87 * hj;
        }
        c->reach = r + 0.3 * h;
    }
}

/* the points of the rings about a patch, inserted where they fit */
static void ring_points(fld_tri2d *T, const circ *c, double h)
{
    double r = c->a, hj = c->hc;
    for (int ring = 1; r < c->reach + 1.5 * h; ring++) {
        hj = fmin(h, 1.5 * hj);
        r += 0.87 * hj;
        int n = (int)lround(2 * M_PI * r / hj);
        if (n < 6) n = 6;
        for (int k = 0; k < n; k++) {
            double th = 2 * M_PI * (k + 0.5 * (ring % 2)) / n;
            fld_tri2d_insert(T, c->u + r * cos(th), c->v + r * sin(th), 0.55 * hj);
        }
    }
}

/* distance from a point to a facet (0 inside) */
static double facet_dist(const face2d *F, int e, double u, double v)
{
    const int *q = F->q + 4 * (size_t)e;
    int nv = q[3] < 0 ? 3 : 4, inside = 1;
    double d = INFINITY;
    for (int k = 0; k < nv; k++) {
        const double *a = F->uv + 2 * (size_t)q[k], *b = F->uv + 2 * (size_t)q[(k + 1) % nv];
        double ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
        double s = l2 > 0 ? ((u - a[0]) * ex + (v - a[1]) * ey) / l2 : 0;
        s = fmax(0, fmin(1, s));
        d = fmin(d, hypot(u - a[0] - s * ex, v - a[1] - s * ey));
        if (ex * (v - a[1]) - ey * (u - a[0]) < 0) inside = 0;
    }
    return inside ? 0 : d;
}

typedef struct bedge {
    int a, b, used;
} bedge;

static int bedge_cmp(const void *x, const void *y)
{
    const bedge *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return p->b - q->b;
}

/* Directed boundary edges of the taken-out facets (the face's own boundary
 * included): an edge whose reverse is not in another taken-out facet. */
static int zone_edges(const face2d *F, bedge **out)
{
    int n = 0, cap = 64;
    bedge *all = ms_xmalloc(sizeof *all * (size_t)cap);
    for (int e = 0; e < F->ne; e++) {
        if (!F->dead[e] || F->disc[e]) continue;
        const int *q = F->q + 4 * (size_t)e;
        int nv = q[3] < 0 ? 3 : 4;
        for (int k = 0; k < nv; k++) {
            if (n == cap) all = ms_xrealloc(all, sizeof *all * (size_t)(cap *= 2));
            all[n++] = (bedge){q[k], q[(k + 1) % nv], 0};
        }
    }
    qsort(all, (size_t)n, sizeof *all, bedge_cmp);
    int m = 0;
    bedge *res = ms_xmalloc(sizeof *res * (size_t)(n > 0 ? n : 1));
    for (int i = 0; i < n; i++) {
        bedge key = {all[i].b, all[i].a, 0};
        if (!bsearch(&key, all, (size_t)n, sizeof *all, bedge_cmp)) res[m++] = all[i];
    }
    ms_free(all);
    *out = res;
    return m;
}

static double loop_area(const face2d *F, const int *l, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) {
        const double *a = F->uv + 2 * (size_t)l[i], *b = F->uv + 2 * (size_t)l[(i + 1) % n];
        s += a[0] * b[1] - a[1] * b[0];
    }
    return s / 2;
}

static int point_in_loop(const face2d *F, const int *l, int n, double u, double v)
{
    int in = 0;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        const double *a = F->uv + 2 * (size_t)l[i], *b = F->uv + 2 * (size_t)l[j];
        if ((a[1] > v) != (b[1] > v) && u < (b[0] - a[0]) * (v - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
    }
    return in;
}

/* Cut circular patches into a face meshed as a background of facets. */
static int f2_cut(face2d *F, circ *c, int nc, double h, char *err, size_t errlen)
{
    int nbg = F->ne;
    for (int i = 0; i < nc; i++)
        for (int e = 0; e < nbg; e++)
            if (!F->dead[e] && facet_dist(F, e, c[i].u, c[i].v) < c[i].reach) F->dead[e] = 1;
    /* no node where taken-out facets meet only at a corner: take out one more facet there */
    for (int iter = 0; iter < 10000; iter++) {
        bedge *E;
        int ne = zone_edges(F, &E), fix = -1;
        int *cnt = ms_xcalloc((size_t)F->nn, sizeof(int));
        for (int i = 0; i < ne; i++) cnt[E[i].a]++;
        for (int i = 0; i < ne && fix < 0; i++)
            if (cnt[E[i].a] > 1) fix = E[i].a;
        ms_free(cnt);
        ms_free(E);
        if (fix < 0) break;
        for (int e = 0; e < nbg; e++) {
            const int *q = F->q + 4 * (size_t)e;
            if (F->dead[e]) continue;
            if (q[0] == fix || q[1] == fix || q[2] == fix || q[3] == fix) { F->dead[e] = 1; break; }
        }
    }
    /* the patches' discs */
    for (int i = 0; i < nc; i++) {
        c[i].ring = ms_xmalloc(sizeof(int) * 4 * (size_t)c[i].nc);
        f2_disc(F, c[i].u, c[i].v, c[i].a, c[i].nc, c[i].nr, c[i].grp, c[i].ring);
    }
    /* the loops of the taken-out region */
    bedge *E;
    int ne = zone_edges(F, &E), nloop = 0, rc = 0;
    int **loop = NULL, *len = NULL;
    int *next = ms_xmalloc(sizeof(int) * (size_t)F->nn);
    for (int i = 0; i < F->nn; i++) next[i] = -1;
    for (int i = 0; i < ne; i++) next[E[i].a] = i;
    for (int i = 0; i < ne; i++) {
        if (E[i].used) continue;
        int cap = 16, n = 0, *l = ms_xmalloc(sizeof(int) * (size_t)cap), k = i;
        while (!E[k].used) {
            E[k].used = 1;
            if (n == cap) l = ms_xrealloc(l, sizeof(int) * (size_t)(cap *= 2));
            l[n++] = E[k].a;
            k = next[E[k].b];
            if (k < 0) break;
        }
        loop = ms_xrealloc(loop, sizeof(int *) * (size_t)(nloop + 1));
        len = ms_xrealloc(len, sizeof(int) * (size_t)(nloop + 1));
        loop[nloop] = l;
        len[nloop++] = n;
    }
    ms_free(next);
    ms_free(E);
    for (int o = 0; o < nloop && !rc; o++) {
        if (loop_area(F, loop[o], len[o]) <= 0) continue;      /* an island: a hole of its zone */
        /* this zone's holes: islands and patches inside it */
        int nl = 1, capl = 8;
        const int **zl = ms_xmalloc(sizeof(int *) * (size_t)capl);
        int *zlen = ms_xmalloc(sizeof(int) * (size_t)capl), *zc = ms_xmalloc(sizeof(int) * (size_t)(nc + 1)), nzc = 0;
        zl[0] = loop[o];
        zlen[0] = len[o];
        for (int h2 = 0; h2 < nloop; h2++) {
            if (h2 == o || loop_area(F, loop[h2], len[h2]) > 0) continue;
            const double *p = F->uv + 2 * (size_t)loop[h2][0];
            if (!point_in_loop(F, loop[o], len[o], p[0], p[1])) continue;
            if (nl == capl) { zl = ms_xrealloc(zl, sizeof(int *) * (size_t)(capl *= 2)); zlen = ms_xrealloc(zlen, sizeof(int) * (size_t)capl); }
            zl[nl] = loop[h2];
            zlen[nl++] = len[h2];
        }
        for (int i = 0; i < nc; i++) {
            if (!point_in_loop(F, loop[o], len[o], c[i].u, c[i].v)) continue;
            if (nl == capl) { zl = ms_xrealloc(zl, sizeof(int *) * (size_t)(capl *= 2)); zlen = ms_xrealloc(zlen, sizeof(int) * (size_t)capl); }
            zl[nl] = c[i].ring;
            zlen[nl++] = 4 * c[i].nc;
            zc[nzc++] = i;
        }
        /* triangulate in local ids */
        int npts = 0;
        for (int l = 0; l < nl; l++) npts += zlen[l];
        int *gid = ms_xmalloc(sizeof(int) * (size_t)npts), **lid = ms_xmalloc(sizeof(int *) * (size_t)nl);
        double *xy = ms_xmalloc(sizeof(double) * 2 * (size_t)npts);
        int k = 0;
        for (int l = 0; l < nl; l++) {
            lid[l] = ms_xmalloc(sizeof(int) * (size_t)zlen[l]);
            for (int i = 0; i < zlen[l]; i++) {
                gid[k] = zl[l][i];
                xy[2 * k] = F->uv[2 * (size_t)zl[l][i]];
                xy[2 * k + 1] = F->uv[2 * (size_t)zl[l][i] + 1];
                lid[l][i] = k++;
            }
        }
        fld_tri2d *T = fld_tri2d_new(xy, npts, (const int *const *)lid, zlen, nl);
        if (!T) {
            snprintf(err, errlen, "could not mesh the face around its patches (element size %g m)", h);
            rc = -1;
        } else {
            for (int i = 0; i < nzc; i++) ring_points(T, &c[zc[i]], h);
            fld_tri2d_refine(T, 0.98 * h, 0.25 * h);
            int nt = fld_tri2d_npoints(T);
            int *map = ms_xmalloc(sizeof(int) * (size_t)nt);
            for (int i = 0; i < nt; i++)
                map[i] = i < npts ? gid[i] : f2_node(F, fld_tri2d_point(T, i)[0], fld_tri2d_point(T, i)[1]);
            for (int t = 0; t < fld_tri2d_ntri(T); t++) {
                const int *v = fld_tri2d_tri(T, t);
                f2_facet(F, map[v[0]], map[v[1]], map[v[2]], -1, 0, 0);
            }
            ms_free(map);
            fld_tri2d_free(T);
        }
        for (int l = 0; l < nl; l++) ms_free(lid[l]);
        ms_free(lid);
        ms_free(gid);
        ms_free(xy);
        ms_free(zl);
        ms_free(zlen);
        ms_free(zc);
    }
    for (int o = 0; o < nloop; o++) ms_free(loop[o]);
    ms_free(loop);
    ms_free(len);
    for (int i = 0; i < nc; i++) ms_free(c[i].ring);
    return rc;
}

/* Facets of F into m through (u, v) -> o + u U + v V. */
static void f2_emit(const face2d *F, fld_mesh *m, const double *o, const double *U, const double *V)
{
    int base = m->nn;
    for (int i = 0; i < F->nn; i++) {
        double u = F->uv[2 * i], v = F->uv[2 * i + 1];
        fld_mesh_add_node(m, o[0] + u * U[0] + v * V[0], o[1] + u * U[1] + v * V[1], o[2] + u * U[2] + v * V[2]);
    }
    for (int e = 0; e < F->ne; e++) {
        if (F->dead[e]) continue;
        const int *q = F->q + 4 * (size_t)e;
        fld_mesh_add_facet(m, q[0] + base, q[1] + base, q[2] + base, q[3] < 0 ? -1 : q[3] + base, F->grp[e]);
    }
}

/* patches of one face as circles, checked against the face and each other */
typedef int (*inside_fn)(double u, double v, double a, const double *dim);
static int rect_inside(double u, double v, double a, const double *dim)
{
    return fabs(u) + a <= dim[0] / 2 && fabs(v) + a <= dim[1] / 2;
}
static int disc_inside(double u, double v, double a, const double *dim) { return hypot(u, v) + a <= dim[0]; }

static int face_patches(const fld_patch *p, int np, int face, double h, inside_fn inside, const double *dim,
                        const char *fname, circ **out, int *nout, char *err, size_t errlen)
{
    circ *c = ms_xcalloc((size_t)(np > 0 ? np : 1), sizeof *c);
    int n = 0;
    for (int i = 0; i < np; i++) {
        if (p[i].face != face) continue;
        if (!(p[i].a > 0) || !isfinite(p[i].a) || !isfinite(p[i].x) || !isfinite(p[i].y)) {
            snprintf(err, errlen, "patch %d: radius %g m: must be positive", i + 1, p[i].a);
            ms_free(c);
            return -1;
        }
        circ_plan(&c[n], p[i].a, h, i + 1);
        c[n].u = p[i].x;
        c[n].v = p[i].y;
        if (!inside(c[n].u, c[n].v, c[n].a * 1.0001, dim)) {
            snprintf(err, errlen, "patch %d (radius %g m at %g, %g m) does not fit on the %s face", i + 1, p[i].a, p[i].x,
                     p[i].y, fname);
            ms_free(c);
            return -1;
        }
        for (int j = 0; j < n; j++)
            if (hypot(c[n].u - c[j].u, c[n].v - c[j].v) <= 1.0001 * (c[n].a + c[j].a)) {
                snprintf(err, errlen, "patches %d and %d overlap on the %s face", c[j].grp, i + 1, fname);
                ms_free(c);
                return -1;
            }
        n++;
    }
    *out = c;
    *nout = n;
    return 0;
}

static int divisions(double len, double h)
{
    int n = (int)ceil(len / h - 1e-9);
    return n < 2 ? 2 : n;
}

static const char *face_name[6] = {"front", "back", "left", "right", "top", "bottom"};

void fld_box_face_frame(double w, double hgt, double d, int face, double o[3], double U[3], double V[3])
{
    static const double u[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {1, 0, 0}};
    static const double v[6][3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    const double c[6][3] = {{0, 0, 0}, {0, 0, -d}, {-w / 2, 0, -d / 2}, {w / 2, 0, -d / 2}, {0, hgt / 2, -d / 2},
                            {0, -hgt / 2, -d / 2}};
    for (int k = 0; k < 3; k++) o[k] = c[face][k], U[k] = u[face][k], V[k] = v[face][k];
}

int fld_mesh_box(fld_mesh *m, double w, double hgt, double d, const fld_patch *p, int np, double h, char *err,
                 size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!(w > 0 && hgt > 0 && d > 0 && h > 0)) {
        snprintf(err, errlen, "box %g x %g x %g m, element size %g m: must be positive", w, hgt, d, h);
        return -1;
    }
    for (int i = 0; i < np; i++)
        if (p[i].face < 0 || p[i].face > FLD_BOTTOM) {
            snprintf(err, errlen, "patch %d: no face %d on a box", i + 1, p[i].face);
            return -1;
        }
    int nx = divisions(w, h), ny = divisions(hgt, h), nz = divisions(d, h);
    /* origin, u axis, v axis (fld_box_face_frame), size along u and v, divisions */
    struct { double o[3], U[3], V[3], su, sv; int nu, nv; } fc[6] = {
        {{0}, {0}, {0}, w, hgt, nx, ny}, {{0}, {0}, {0}, w, hgt, nx, ny}, {{0}, {0}, {0}, d, hgt, nz, ny},
        {{0}, {0}, {0}, d, hgt, nz, ny}, {{0}, {0}, {0}, w, d, nx, nz}, {{0}, {0}, {0}, w, d, nx, nz},
    };
    for (int f = 0; f < 6; f++) fld_box_face_frame(w, hgt, d, f, fc[f].o, fc[f].U, fc[f].V);
    for (int f = 0; f < 6; f++) {
        face2d F = {0};
        f2_grid(&F, fc[f].su, fc[f].sv, fc[f].nu, fc[f].nv);
        circ *c;
        int nc;
        double dim[2] = {fc[f].su, fc[f].sv};
        if (face_patches(p, np, f, h, rect_inside, dim, face_name[f], &c, &nc, err, errlen)) {
            f2_free(&F);
            fld_mesh_free(m);
            return -1;
        }
        int rc = nc ? f2_cut(&F, c, nc, h, err, errlen) : 0;
        ms_free(c);
        if (rc) {
            f2_free(&F);
            fld_mesh_free(m);
            return -1;
        }
        f2_emit(&F, m, fc[f].o, fc[f].U, fc[f].V);
        f2_free(&F);
    }
    fld_mesh_merge_nodes(m, 1e-9 * fmax(w, fmax(hgt, d)));
    return 0;
}

int fld_mesh_plate(fld_mesh *m, double w, double hgt, const fld_patch *p, int np, double h, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!(w > 0 && hgt > 0 && h > 0)) {
        snprintf(err, errlen, "plate %g x %g m, element size %g m: must be positive", w, hgt, h);
        return -1;
    }
    for (int i = 0; i < np; i++)
        if (p[i].face != FLD_FRONT) {
            snprintf(err, errlen, "patch %d: a plate has its front face only", i + 1);
            return -1;
        }
    face2d F = {0};
    f2_grid(&F, w, hgt, divisions(w, h), divisions(hgt, h));
    circ *c;
    int nc;
    double dim[2] = {w, hgt}, o[3] = {0, 0, 0}, U[3] = {1, 0, 0}, V[3] = {0, 1, 0};
    int rc = face_patches(p, np, FLD_FRONT, h, rect_inside, dim, "plate's", &c, &nc, err, errlen);
    if (!rc && nc) rc = f2_cut(&F, c, nc, h, err, errlen);
    if (!rc) f2_emit(&F, m, o, U, V);
    if (!rc) ms_free(c);
    f2_free(&F);
    if (!rc) fld_mesh_merge_nodes(m, 1e-9 * fmax(w, hgt));
    return rc;
}

/* the O-grid of a whole disc face of radius r: its nc for element size h */
static int disc_nc(double r, double h)
{
    int nc = (int)ceil(2 * M_PI * r / (4 * h));
    return nc < 3 ? 3 : nc;
}

int fld_mesh_disc(fld_mesh *m, double a, double h, int group)
{
    memset(m, 0, sizeof *m);
    face2d F = {0};
    int nc = disc_nc(a, h), *ring = ms_xmalloc(sizeof(int) * 4 * (size_t)nc);
    double ap = fld_polygon_radius(a, 4 * nc), hc = 2 * ap * sin(M_PI / (4 * nc));
    int nr = (int)ceil(0.58 * ap / hc);
    f2_disc(&F, 0, 0, ap, nc, nr < 1 ? 1 : nr, group, ring);
    double o[3] = {0, 0, 0}, U[3] = {1, 0, 0}, V[3] = {0, 1, 0};
    f2_emit(&F, m, o, U, V);
    f2_free(&F);
    ms_free(ring);
    return 0;
}

int fld_mesh_cylinder(fld_mesh *m, double r, double l, const fld_patch *p, int np, double h, char *err,
                      size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!(r > 0 && l > 0 && h > 0)) {
        snprintf(err, errlen, "cylinder of radius %g m, length %g m, element size %g m: must be positive", r, l, h);
        return -1;
    }
    for (int i = 0; i < np; i++)
        if (p[i].face != FLD_FRONT && p[i].face != FLD_BACK) {
            snprintf(err, errlen, "patch %d: a cylinder has patches on its front and back faces only", i + 1);
            return -1;
        }
    int nc = disc_nc(r, h), nb = 4 * nc, nz = divisions(l, h);
    double rp = fld_polygon_radius(r, nb), hc = 2 * rp * sin(M_PI / nb);
    int nr = (int)ceil(0.58 * rp / hc);
    for (int f = 0; f < 2; f++) {
        face2d F = {0};
        int *ring = ms_xmalloc(sizeof(int) * (size_t)nb);
        f2_disc(&F, 0, 0, rp, nc, nr < 1 ? 1 : nr, 0, ring);
        ms_free(ring);
        for (int e = 0; e < F.ne; e++) F.disc[e] = 0;      /* the face's own grid: a background */
        circ *c;
        int ncirc;
        double dim[1] = {rp};
        if (face_patches(p, np, f, h, disc_inside, dim, face_name[f], &c, &ncirc, err, errlen)) {
            f2_free(&F);
            fld_mesh_free(m);
            return -1;
        }
        int rc = ncirc ? f2_cut(&F, c, ncirc, h, err, errlen) : 0;
        ms_free(c);
        if (rc) {
            f2_free(&F);
            fld_mesh_free(m);
            return -1;
        }
        double o[3] = {0, 0, f ? -l : 0}, U[3] = {f ? -1 : 1, 0, 0}, V[3] = {0, 1, 0};
        f2_emit(&F, m, o, U, V);
        f2_free(&F);
    }
    /* the side: rings at the angles of the discs' boundary nodes */
    int base = m->nn;
    for (int i = 0; i <= nz; i++)
        for (int k = 0; k < nb; k++) {
            double th = -M_PI / 4 + 2 * M_PI * k / nb;
            fld_mesh_add_node(m, rp * cos(th), rp * sin(th), -l * i / nz);
        }
    for (int i = 0; i < nz; i++)
        for (int k = 0; k < nb; k++) {
            int k1 = (k + 1) % nb;
            fld_mesh_add_facet(m, base + i * nb + k, base + (i + 1) * nb + k, base + (i + 1) * nb + k1, base + i * nb + k1, 0);
        }
    fld_mesh_merge_nodes(m, 1e-9 * fmax(r, l));
    return 0;
}

int fld_mesh_sphere(fld_mesh *m, double R, const fld_cap *cap, int ncap, double h, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!(R > 0 && h > 0)) {
        snprintf(err, errlen, "sphere of radius %g m, element size %g m: must be positive", R, h);
        return -1;
    }
    /* polar breakpoints: the caps' rims; a cap's group per band */
    double brk[4] = {0, M_PI, 0, 0};
    int nbrk = 2, front = 0, back = 0;
    double af = 0, ab = 0;
    for (int i = 0; i < ncap; i++) {
        const double *d = cap[i].dir;
        double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(l > 0) || hypot(d[0], d[1]) > 1e-12 * l || !(cap[i].alpha > 0 && cap[i].alpha <= M_PI)) {
            snprintf(err, errlen, "cap %d: the sphere mesher places caps about the z axis only, with a half-angle in (0, pi]",
                     i + 1);
            return -1;
        }
        if (d[2] > 0 ? front : back) {
            snprintf(err, errlen, "cap %d: a second cap at the same pole", i + 1);
            return -1;
        }
        if (d[2] > 0) { front = i + 1; af = cap[i].alpha; }
        else { back = i + 1; ab = cap[i].alpha; }
    }
    if (front && back && af + ab > M_PI * (1 + 1e-12)) {
        snprintf(err, errlen, "caps %d and %d overlap", front, back);
        return -1;
    }
    if (front && af < M_PI) brk[nbrk++] = af;
    if (back && ab < M_PI && (!front || fabs(M_PI - ab - af) > 1e-12)) brk[nbrk++] = M_PI - ab;
    for (int i = 0; i < nbrk; i++)
        for (int j = i + 1; j < nbrk; j++)
            if (brk[j] < brk[i]) { double s = brk[i]; brk[i] = brk[j]; brk[j] = s; }
    /* ring angles */
    int cap_t = 16, nt = 0;
    double *th = ms_xmalloc(sizeof(double) * (size_t)cap_t);
    th[nt++] = 0;
    for (int b = 0; b + 1 < nbrk; b++) {
        double span = brk[b + 1] - brk[b];
        int n = (int)ceil(R * span / h - 1e-9);
        if (n < 1) n = 1;
        for (int i = 1; i <= n; i++) {
            if (nt == cap_t) th = ms_xrealloc(th, sizeof(double) * (size_t)(cap_t *= 2));
            th[nt++] = brk[b] + span * i / n;
        }
    }
    /* nodes: the poles and the rings between */
    int *first = ms_xmalloc(sizeof(int) * (size_t)nt), *count = ms_xmalloc(sizeof(int) * (size_t)nt);
    for (int i = 0; i < nt; i++) {
        double st = sin(th[i]), ct = cos(th[i]);
        if (i == 0 || i == nt - 1) {
            first[i] = fld_mesh_add_node(m, 0, 0, -R + R * (i == 0 ? 1 : -1));
            count[i] = 1;
            continue;
        }
        /* counts from a ladder of ratio 1.25, so that neighbouring rings share
         * theirs (and are joined by flat trapezoids) except at its steps */
        double want = 2 * M_PI * R * st / h;
        int n = 8;
        for (double l = 2; n < want; l *= 1.25) n = 4 * (int)ceil(l - 1e-9);
        count[i] = n;
        first[i] = m->nn;
        for (int k = 0; k < n; k++) {
            double ph = 2 * M_PI * k / n;
            fld_mesh_add_node(m, R * st * cos(ph), R * st * sin(ph), -R + R * ct);
        }
    }
    for (int i = 0; i + 1 < nt; i++) {
        double mid = 0.5 * (th[i] + th[i + 1]);
        int grp = front && mid < af ? front : back && mid > M_PI - ab ? back : 0;
        int A = first[i], na = count[i], B = first[i + 1], nbn = count[i + 1];
        if (na == 1) {
            for (int k = 0; k < nbn; k++) fld_mesh_add_facet(m, A, B + k, B + (k + 1) % nbn, -1, grp);
        } else if (nbn == 1) {
            for (int k = 0; k < na; k++) fld_mesh_add_facet(m, A + k, B, A + (k + 1) % na, -1, grp);
        } else if (na == nbn) {
            for (int k = 0; k < na; k++)
                fld_mesh_add_facet(m, A + k, B + k, B + (k + 1) % na, A + (k + 1) % na, grp);
        } else {
            /* zip the two rings together by angle */
            int ia = 0, ib = 0;
            while (ia < na || ib < nbn) {
                double pa = (ia + 1.0) / na, pb = (ib + 1.0) / nbn;
                if (ib < nbn && (ia >= na || pb <= pa)) {
                    fld_mesh_add_facet(m, A + ia % na, B + ib % nbn, B + (ib + 1) % nbn, -1, grp);
                    ib++;
                } else {
                    fld_mesh_add_facet(m, A + ia % na, B + ib % nbn, A + (ia + 1) % na, -1, grp);
                    ia++;
                }
            }
        }
    }
    ms_free(th);
    ms_free(first);
    ms_free(count);
    return 0;
}
