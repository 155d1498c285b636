/* Surface meshes (see mesh.h). */
#include "mesh.h"
#include "vec.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

void fld_mesh_free(fld_mesh *m)
{
    ms_free(m->xyz);
    ms_free(m->conn);
    ms_free(m->group);
    memset(m, 0, sizeof *m);
}

int fld_mesh_add_node(fld_mesh *m, double x, double y, double z)
{
    if (m->nn == m->cap_n) {
        m->cap_n = m->cap_n ? 2 * m->cap_n : 64;
        m->xyz = ms_xrealloc(m->xyz, sizeof(double) * 3 * (size_t)m->cap_n);
    }
    double *p = m->xyz + 3 * (size_t)m->nn;
    p[0] = x;
    p[1] = y;
    p[2] = z;
    return m->nn++;
}

int fld_mesh_add_facet(fld_mesh *m, int a, int b, int c, int d, int group)
{
    if (m->ne == m->cap_e) {
        m->cap_e = m->cap_e ? 2 * m->cap_e : 64;
        m->conn = ms_xrealloc(m->conn, sizeof(int) * 4 * (size_t)m->cap_e);
        m->group = ms_xrealloc(m->group, sizeof(int) * (size_t)m->cap_e);
    }
    int *q = m->conn + 4 * (size_t)m->ne;
    q[0] = a;
    q[1] = b;
    q[2] = c;
    q[3] = d;
    m->group[m->ne] = group;
    return m->ne++;
}

void fld_mesh_append(fld_mesh *a, const fld_mesh *b)
{
    int off = a->nn;
    for (int i = 0; i < b->nn; i++) fld_mesh_add_node(a, b->xyz[3 * i], b->xyz[3 * i + 1], b->xyz[3 * i + 2]);
    for (int e = 0; e < b->ne; e++) {
        const int *q = b->conn + 4 * e;
        fld_mesh_add_facet(a, q[0] + off, q[1] + off, q[2] + off, q[3] < 0 ? -1 : q[3] + off, b->group[e]);
    }
}

/* Node merge: sort by x, compare within tol in a window (qsort_r: the
 * coordinates reach the comparison through its argument). */
static int by_x(const void *a, const void *b, void *ctx)
{
    const double *x = ctx;
    int i = *(const int *)a, j = *(const int *)b;
    double d = x[3 * i] - x[3 * j];
    if (d != 0) return d < 0 ? -1 : 1;
    return i - j;
}

void fld_mesh_merge_nodes(fld_mesh *m, double tol)
{
    int n = m->nn;
    if (n == 0) return;
    int *ord = ms_xmalloc(sizeof(int) * (size_t)n), *map = ms_xmalloc(sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) { ord[i] = i; map[i] = -1; }
    qsort_r(ord, (size_t)n, sizeof(int), by_x, m->xyz);
    for (int a = 0; a < n; a++) {
        int i = ord[a];
        if (map[i] >= 0) continue;
        map[i] = i;
        for (int b = a + 1; b < n && m->xyz[3 * ord[b]] - m->xyz[3 * i] <= tol; b++) {
            int j = ord[b];
            if (map[j] >= 0) continue;
            double dy = m->xyz[3 * j + 1] - m->xyz[3 * i + 1], dz = m->xyz[3 * j + 2] - m->xyz[3 * i + 2];
            if (fabs(dy) <= tol && fabs(dz) <= tol) map[j] = i;
        }
    }
    /* the survivors keep their order; representatives are the lowest index of each cluster after sorting */
    int *newid = ms_xmalloc(sizeof(int) * (size_t)n), nn = 0;
    for (int i = 0; i < n; i++) {
        /* a cluster's representative may have a higher index than a member: take the lowest */
        newid[i] = -1;
    }
    int *low = ms_xmalloc(sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) low[i] = n;
    for (int i = 0; i < n; i++) if (i < low[map[i]]) low[map[i]] = i;
    for (int i = 0; i < n; i++)
        if (low[map[i]] == i) {
            newid[i] = nn;
            memmove(m->xyz + 3 * (size_t)nn, m->xyz + 3 * (size_t)i, sizeof(double) * 3);
            nn++;
        }
    for (int i = 0; i < n; i++) newid[i] = newid[low[map[i]]];
    for (int e = 0; e < m->ne; e++)
        for (int k = 0; k < 4; k++)
            if (m->conn[4 * e + k] >= 0) m->conn[4 * e + k] = newid[m->conn[4 * e + k]];
    m->nn = nn;
    ms_free(ord);
    ms_free(map);
    ms_free(newid);
    ms_free(low);
}


void fld_mesh_facet(const fld_mesh *m, int e, fld_facet *f)
{
    const int *q = m->conn + 4 * (size_t)e;
    f->nv = q[3] < 0 ? 3 : 4;
    for (int i = 0; i < f->nv; i++) memcpy(f->v[i], m->xyz + 3 * (size_t)q[i], sizeof f->v[i]);
    /* area vector and centroid from the fan of triangles about vertex 0 */
    double A[3] = {0, 0, 0}, c[3] = {0, 0, 0}, area = 0;
    for (int t = 1; t + 1 < f->nv; t++) {
        double a[3], b[3], n[3];
        fld_sub3(f->v[t], f->v[0], a);
        fld_sub3(f->v[t + 1], f->v[0], b);
        fld_cross3(a, b, n);
        double at = 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int k = 0; k < 3; k++) {
            A[k] += 0.5 * n[k];
            c[k] += at * (f->v[0][k] + f->v[t][k] + f->v[t + 1][k]) / 3;
        }
        area += at;
    }
    double an = sqrt(A[0] * A[0] + A[1] * A[1] + A[2] * A[2]);
    for (int k = 0; k < 3; k++) {
        f->n[k] = an > 0 ? A[k] / an : 0;
        f->c[k] = area > 0 ? c[k] / area : f->v[0][k];
    }
    f->area = an;
    f->size = 0;
    for (int i = 0; i < f->nv; i++) {
        double d[3];
        fld_sub3(f->v[(i + 1) % f->nv], f->v[i], d);
        f->size = fmax(f->size, sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
}

double fld_mesh_group_area(const fld_mesh *m, int group)
{
    double s = 0;
    for (int e = 0; e < m->ne; e++)
        if (m->group[e] == group) {
            fld_facet f;
            fld_mesh_facet(m, e, &f);
            s += f.area;
        }
    return s;
}

double fld_mesh_volume(const fld_mesh *m)
{
    double v = 0;
    for (int e = 0; e < m->ne; e++) {
        fld_facet f;
        fld_mesh_facet(m, e, &f);
        v += f.area * (f.n[0] * f.c[0] + f.n[1] * f.c[1] + f.n[2] * f.c[2]) / 3;
    }
    return v;
}

int fld_mesh_check_facets(const fld_mesh *m, char *err, size_t errlen)
{
    for (int e = 0; e < m->ne; e++) {
        const int *q = m->conn + 4 * (size_t)e;
        for (int k = 0; k < (q[3] < 0 ? 3 : 4); k++)
            if (q[k] < 0 || q[k] >= m->nn) {
                snprintf(err, errlen, "facet %d: node %d does not exist", e + 1, q[k] + 1);
                return -1;
            }
        fld_facet f;
        fld_mesh_facet(m, e, &f);
        if (!(f.area > 1e-12 * f.size * f.size)) {
            snprintf(err, errlen, "facet %d has no area", e + 1);
            return -1;
        }
        if (f.nv == 4) {
            /* flat: the fourth vertex in the plane of the first three, to 1e-6 of the size */
            double a[3], b[3], n[3], d[3];
            fld_sub3(f.v[1], f.v[0], a);
            fld_sub3(f.v[2], f.v[0], b);
            fld_cross3(a, b, n);
            double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            fld_sub3(f.v[3], f.v[0], d);
            double off = nl > 0 ? fabs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nl : INFINITY;
            if (off > 1e-6 * f.size) {
                snprintf(err, errlen, "facet %d: a quadrilateral out of plane by %.3g of its size (split it into triangles)",
                         e + 1, off / f.size);
                return -1;
            }
        }
    }
    return 0;
}

/* edges as (low node, high node, facet, direction), sorted */
typedef struct edge {
    int a, b, facet, dir;
} edge;

static int edge_cmp(const void *x, const void *y)
{
    const edge *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    if (p->b != q->b) return p->b < q->b ? -1 : 1;
    return p->facet - q->facet;
}

int fld_mesh_check_closed(const fld_mesh *m, char *err, size_t errlen)
{
    if (fld_mesh_check_facets(m, err, errlen)) return -1;
    size_t ne = 0;
    edge *E = ms_xmalloc(sizeof *E * 4 * (size_t)(m->ne > 0 ? m->ne : 1));
    for (int e = 0; e < m->ne; e++) {
        const int *q = m->conn + 4 * (size_t)e;
        int nv = q[3] < 0 ? 3 : 4;
        for (int k = 0; k < nv; k++) {
            int u = q[k], v = q[(k + 1) % nv];
            E[ne++] = (edge){u < v ? u : v, u < v ? v : u, e, u < v ? 1 : -1};
        }
    }
    qsort(E, ne, sizeof *E, edge_cmp);
    int rc = 0;
    for (size_t i = 0; i < ne && !rc;) {
        size_t j = i;
        while (j < ne && E[j].a == E[i].a && E[j].b == E[i].b) j++;
        if (j - i != 2) {
            snprintf(err, errlen, "edge between nodes %d and %d is in %d facet%s (a closed surface has 2), facet %d",
                     E[i].a + 1, E[i].b + 1, (int)(j - i), j - i == 1 ? "" : "s", E[i].facet + 1);
            rc = -1;
        } else if (E[i].dir == E[i + 1].dir) {
            snprintf(err, errlen, "facets %d and %d are oriented oppositely across their common edge", E[i].facet + 1,
                     E[i + 1].facet + 1);
            rc = -1;
        }
        i = j;
    }
    ms_free(E);
    if (!rc && !(fld_mesh_volume(m) > 0)) {
        snprintf(err, errlen, "the facets' normals point into the body (the enclosed volume is %g m^3)", fld_mesh_volume(m));
        rc = -1;
    }
    return rc;
}

double fld_mesh_max_size(const fld_mesh *m, int *facet)
{
    double h = 0;
    int which = -1;
    for (int e = 0; e < m->ne; e++) {
        fld_facet f;
        fld_mesh_facet(m, e, &f);
        if (f.size > h) { h = f.size; which = e; }
    }
    if (facet) *facet = which;
    return h;
}

double fld_mesh_fmax(const fld_mesh *m, double c, double per_lambda)
{
    return c / (per_lambda * fld_mesh_max_size(m, NULL));
}

int fld_mesh_check_freq(const fld_mesh *m, double f, double c, double per_lambda, char *msg, size_t len)
{
    int e;
    double h = fld_mesh_max_size(m, &e), lambda = c / f;
    if (h * per_lambda <= lambda) return 0;
    char on[48] = "on the rigid body";   /* group 0; a radiator's patch is its group */
    if (m->group[e] > 0) snprintf(on, sizeof on, "on radiator %d", m->group[e]);
    snprintf(msg, len,
             "mesh too coarse for %.6g Hz: its largest facet (facet %d, %s) is %.4g mm, %.3g per wavelength "
             "(%.4g mm); %g per wavelength need facets up to %.4g mm, or frequencies up to %.6g Hz",
             f, e + 1, on, h * 1e3, lambda / h, lambda * 1e3, per_lambda, lambda / per_lambda * 1e3,
             c / (per_lambda * h));
    return 1;
}
