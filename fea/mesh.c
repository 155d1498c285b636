#include "mesh.h"
#include "../util/xalloc.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

void fea_mesh_free(fea_mesh *m)
{
    ms_free(m->xyz); ms_free(m->conn); ms_free(m->reg);
    for (int i = 0; i < m->nset; i++) {
        ms_free(m->set[i]->items);
        ms_free(m->set[i]->name);
        ms_free(m->set[i]);
    }
    ms_free(m->set);
    memset(m, 0, sizeof *m);
}

int fea_mesh_add_node(fea_mesh *m, double x, double y, double z)
{
    if (m->nn == m->cap_n) {
        m->cap_n = m->cap_n ? 2 * m->cap_n : 256;
        m->xyz = ms_xrealloc(m->xyz, 3 * sizeof(double) * (size_t)m->cap_n);
    }
    m->xyz[3 * m->nn] = x; m->xyz[3 * m->nn + 1] = y; m->xyz[3 * m->nn + 2] = z;
    return m->nn++;
}

int fea_mesh_add_elem(fea_mesh *m, int a, int b, int c, int d, int reg)
{
    if (m->ne == m->cap_e) {
        m->cap_e = m->cap_e ? 2 * m->cap_e : 256;
        m->conn = ms_xrealloc(m->conn, 4 * sizeof(int) * (size_t)m->cap_e);
        m->reg = ms_xrealloc(m->reg, sizeof(int) * (size_t)m->cap_e);
    }
    int *q = m->conn + 4 * m->ne;
    q[0] = a; q[1] = b; q[2] = c; q[3] = d;
    m->reg[m->ne] = reg;
    return m->ne++;
}

fea_set *fea_mesh_add_set(fea_mesh *m, const char *name, int kind)
{
    if (m->nset == m->cap_set) {
        m->cap_set = m->cap_set ? 2 * m->cap_set : 8;
        m->set = ms_xrealloc(m->set, sizeof *m->set * (size_t)m->cap_set);
    }
    fea_set *s = ms_xrealloc(NULL, sizeof *s);
    memset(s, 0, sizeof *s);
    size_t n = strlen(name) + 1;
    s->name = memcpy(ms_xrealloc(NULL, n), name, n);
    s->kind = kind;
    m->set[m->nset++] = s;
    return s;
}

void fea_set_push(fea_set *s, int v)
{
    if ((s->n & (s->n - 1)) == 0 || s->n == 0) s->items = ms_xrealloc(s->items, sizeof(int) * (size_t)(s->n ? 2 * s->n : 4));
    s->items[s->n++] = v;
}

const fea_set *fea_mesh_find_set(const fea_mesh *m, const char *name)
{
    for (int i = 0; i < m->nset; i++)
        if (!strcmp(m->set[i]->name, name)) return m->set[i];
    return NULL;
}

static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }

int fea_set_nodes(const fea_mesh *m, const fea_set *s, int **out)
{
    int items = s->kind == FEA_SET_EDGES ? 2 * s->n : s->n;
    int n = 0, cap = s->kind == FEA_SET_ELEMS ? 4 * s->n : items;
    int *v = ms_xrealloc(NULL, sizeof(int) * (size_t)(cap ? cap : 1));
    for (int i = 0; i < items; i++) {
        if (s->kind == FEA_SET_ELEMS) {
            const int *q = m->conn + 4 * s->items[i];
            for (int k = 0; k < 4; k++) if (q[k] >= 0) v[n++] = q[k];
        } else v[n++] = s->items[i];
    }
    qsort(v, (size_t)n, sizeof(int), cmp_int);
    int u = 0;
    for (int i = 0; i < n; i++) if (!u || v[u - 1] != v[i]) v[u++] = v[i];
    *out = v;
    return u;
}

/* Nodes sorted by x, then merged within tol; every reference is remapped.
 * The coordinates reach the comparison through qsort_r's argument, not a
 * static, so that meshes are built side by side safely. */
static int cmp_x(const void *a, const void *b, void *xyz)
{
    const double *x = xyz;
    double d = x[3 * *(const int *)a] - x[3 * *(const int *)b];
    return (d > 0) - (d < 0);
}

void fea_mesh_merge_nodes(fea_mesh *m, double tol)
{
    int n = m->nn;
    int *ord = ms_xrealloc(NULL, sizeof(int) * (size_t)n), *to = ms_xrealloc(NULL, sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) { ord[i] = i; to[i] = -1; }
    qsort_r(ord, (size_t)n, sizeof(int), cmp_x, m->xyz);
    for (int i = 0; i < n; i++) {
        int a = ord[i];
        if (to[a] >= 0) continue;
        to[a] = a;
        for (int j = i + 1; j < n && m->xyz[3 * ord[j]] - m->xyz[3 * a] <= tol; j++) {
            int b = ord[j];
            if (to[b] >= 0) continue;
            double dy = m->xyz[3 * b + 1] - m->xyz[3 * a + 1], dz = m->xyz[3 * b + 2] - m->xyz[3 * a + 2];
            if (fabs(dy) <= tol && fabs(dz) <= tol) to[b] = a;
        }
    }
    /* compact, keeping the original order of the survivors */
    int *newid = ms_xrealloc(NULL, sizeof(int) * (size_t)n), k = 0;
    for (int i = 0; i < n; i++) newid[i] = to[i] == i ? k++ : -1;
    for (int i = 0; i < n; i++) {
        if (to[i] != i) continue;
        memmove(m->xyz + 3 * newid[i], m->xyz + 3 * i, 3 * sizeof(double));
    }
    for (int i = 0; i < n; i++) to[i] = newid[to[i]];
    m->nn = k;
    for (int e = 0; e < m->ne; e++)
        for (int q = 0; q < 4; q++)
            if (m->conn[4 * e + q] >= 0) m->conn[4 * e + q] = to[m->conn[4 * e + q]];
    for (int s = 0; s < m->nset; s++)
        if (m->set[s]->kind != FEA_SET_ELEMS)
            for (int i = 0; i < (m->set[s]->kind == FEA_SET_EDGES ? 2 : 1) * m->set[s]->n; i++)
                m->set[s]->items[i] = to[m->set[s]->items[i]];
    ms_free(ord); ms_free(to); ms_free(newid);
}

/* O-grid disc; node (side, i, k) positions blend the core square's edge into
 * the circle; z from the profile callback. */
typedef double (*zprof)(double r, double theta, const void *ctx);

static void ogrid(fea_mesh *m, double a, int nc, int nr, zprof zf, const void *ctx, int reg, fea_set *all)
{
    double s = 0.45 * a;                 /* core half-width */
    int base = m->nn;
    /* core nodes (nc+1)^2 */
    for (int j = 0; j <= nc; j++)
        for (int i = 0; i <= nc; i++) {
            double u = -1 + 2.0 * i / nc, v = -1 + 2.0 * j / nc;
            /* bulge the core slightly towards the circle for better angles */
            double x = s * u * sqrt(1 - 0.5 * 0.3 * v * v), y = s * v * sqrt(1 - 0.5 * 0.3 * u * u);
            double r = hypot(x, y);
            fea_mesh_add_node(m, x, y, zf ? zf(r, atan2(y, x), ctx) : 0);
        }
    for (int j = 0; j < nc; j++)
        for (int i = 0; i < nc; i++) {
            int n0 = base + j * (nc + 1) + i;
            int e = fea_mesh_add_elem(m, n0, n0 + 1, n0 + nc + 2, n0 + nc + 1, reg);
            if (all) fea_set_push(all, e);
        }
    /* four outer blocks: side 0 (y=-s), 1 (x=+s), 2 (y=+s), 3 (x=-s), counter-clockwise */
    for (int side = 0; side < 4; side++) {
        int b0 = m->nn;
        for (int k = 0; k <= nr; k++)
            for (int i = 0; i <= nc; i++) {
                double t = -1 + 2.0 * i / nc, u, v;
                switch (side) {
                case 0: u = t; v = -1; break;
                case 1: u = 1; v = t; break;
                case 2: u = -t; v = 1; break;
                default: u = -1; v = -t; break;
                }
                double xs = s * u * sqrt(1 - 0.5 * 0.3 * v * v), ys = s * v * sqrt(1 - 0.5 * 0.3 * u * u);
                double phi = -0.75 * M_PI + side * 0.5 * M_PI + (t + 1) * 0.25 * M_PI;
                double xc = a * cos(phi), yc = a * sin(phi), rho = (double)k / nr;
                double x = (1 - rho) * xs + rho * xc, y = (1 - rho) * ys + rho * yc;
                if (k == nr) { x = xc; y = yc; }
                double r = hypot(x, y);
                fea_mesh_add_node(m, x, y, zf ? zf(r, atan2(y, x), ctx) : 0);
            }
        for (int k = 0; k < nr; k++)
            for (int i = 0; i < nc; i++) {
                int n0 = b0 + k * (nc + 1) + i;   /* counter-clockwise seen from +z */
                int e = fea_mesh_add_elem(m, n0, n0 + nc + 1, n0 + nc + 2, n0 + 1, reg);
                if (all) fea_set_push(all, e);
            }
    }
}

/* Angle of point q of n around, starting where the O-grid's first side does. */
static double around(int q, int n) { return -0.75 * M_PI + q * 2 * M_PI / n; }

static void boundary_nodes(fea_mesh *m, fea_set *s, double r0, double tol)
{
    for (int i = 0; i < m->nn; i++)
        if (fabs(hypot(m->xyz[3 * i], m->xyz[3 * i + 1]) - r0) < tol) fea_set_push(s, i);
}

void fea_build_disc(fea_mesh *m, double a, int nc, int nr, double ring)
{
    fea_set *all = fea_mesh_add_set(m, "all", FEA_SET_ELEMS);
    if (ring > 0) {
        /* radial divisions shared by area of the two parts, at least one each */
        int nout = (int)lround(nr * (a - ring) / a), ns = 4 * nc;
        if (nout < 1) nout = 1;
        int nin = nr - nout > 1 ? nr - nout : 1;
        ogrid(m, ring, nc, nin, NULL, NULL, 0, all);
        int r0 = m->nn;
        for (int k = 0; k <= nout; k++) {
            double r = ring + (a - ring) * k / nout;
            for (int q = 0; q < ns; q++) fea_mesh_add_node(m, r * cos(around(q, ns)), r * sin(around(q, ns)), 0);
        }
        for (int k = 0; k < nout; k++)
            for (int q = 0; q < ns; q++) {
                int i0 = r0 + k * ns + q, i1 = r0 + k * ns + (q + 1) % ns;
                fea_set_push(all, fea_mesh_add_elem(m, i0, i0 + ns, i1 + ns, i1, 0));   /* +z normal, as the O-grid's */
            }
        fea_set *rs = fea_mesh_add_set(m, "ring", FEA_SET_EDGES);
        for (int q = 0; q < ns; q++) { fea_set_push(rs, r0 + q); fea_set_push(rs, r0 + (q + 1) % ns); }
        rs->n /= 2;
    } else ogrid(m, a, nc, nr, NULL, NULL, 0, all);
    fea_mesh_merge_nodes(m, 1e-9 * a);
    boundary_nodes(m, fea_mesh_add_set(m, "edge", FEA_SET_NODES), a, 1e-9 * a);
}

void fea_build_rect(fea_mesh *m, double lx, double ly, int nx, int ny)
{
    fea_set *all = fea_mesh_add_set(m, "all", FEA_SET_ELEMS);
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) fea_mesh_add_node(m, lx * i / nx, ly * j / ny, 0);
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int n0 = j * (nx + 1) + i;
            fea_set_push(all, fea_mesh_add_elem(m, n0, n0 + 1, n0 + nx + 2, n0 + nx + 1, 0));
        }
    fea_set *e = fea_mesh_add_set(m, "edge", FEA_SET_NODES);
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++)
            if (i == 0 || j == 0 || i == nx || j == ny) fea_set_push(e, j * (nx + 1) + i);
}

void fea_mesh_coil(fea_mesh *m, const double *px, const double *py, int ns, double hvc, int ncoil, fea_set *wall)
{
    int coil0 = m->nn;
    for (int k = 0; k <= ncoil; k++)
        for (int q = 0; q < ns; q++) fea_mesh_add_node(m, px[q], py[q], -hvc * k / ncoil);
    for (int k = 0; k < ncoil; k++)
        for (int q = 0; q < ns; q++) {
            int a = coil0 + k * ns + q, b = coil0 + k * ns + (q + 1) % ns;
            int e = fea_mesh_add_elem(m, a + ns, b + ns, b, a, 1);   /* the outward normal */
            if (wall) fea_set_push(wall, e);
        }
    int edge = coil0 + ncoil * ns;
    fea_set *drive = fea_mesh_add_set(m, "drive", FEA_SET_EDGES);
    for (int q = 0; q < ns; q++) {
        fea_set_push(drive, edge + q);
        fea_set_push(drive, edge + (q + 1) % ns);
    }
    drive->n /= 2;
    fea_set *coil = fea_mesh_add_set(m, "coil", FEA_SET_NODES);
    for (int i = coil0; i < m->nn; i++) fea_set_push(coil, i);
    fea_set *gap = fea_mesh_add_set(m, "gap", FEA_SET_NODES);   /* the coil's free edge: where the gap holds it */
    for (int q = 0; q < ns; q++) fea_set_push(gap, edge + q);
}

void fea_mesh_bbox(const fea_mesh *m, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (int e = 0; e < m->ne; e++)
        for (int q = 0; q < 4; q++) {
            int i = m->conn[4 * e + q];
            if (i < 0) continue;
            for (int k = 0; k < 3; k++) {
                if (m->xyz[3 * i + k] < lo[k]) lo[k] = m->xyz[3 * i + k];
                if (m->xyz[3 * i + k] > hi[k]) hi[k] = m->xyz[3 * i + k];
            }
        }
}

/* Microspeaker profile: spherical dome of height H over r < rc; a half-sine
 * roll of height h (plus corrugations) over rc < r < R. */
static double dome_z(double r, double th, const void *ctx)
{
    (void)th;
    const fea_microspeaker *g = ctx;
    double rc = g->rc > 0 ? g->rc : g->R - g->d;
    if (g->H <= 0) return 0;
    double Rs = (rc * rc + g->H * g->H) / (2 * g->H);
    return sqrt(fmax(0, Rs * Rs - r * r)) - (Rs - g->H);
}


/* A ring of triangles from n points around at radius r0 to 2n at r1: each
 * coarse segment a-b faces fine points fa, fm, fb as (a fa fm) (a fm b)
 * (b fm fb), normals +z as the quads'. */
static void doubling_ring(fea_mesh *m, const fea_microspeaker *g, int n, double r0, double r1, fea_set *dia)
{
    int a0 = m->nn;
    for (int q = 0; q < n; q++) fea_mesh_add_node(m, r0 * cos(around(q, n)), r0 * sin(around(q, n)), dome_z(r0, 0, g));
    int f0 = m->nn;
    for (int j = 0; j < 2 * n; j++)
        fea_mesh_add_node(m, r1 * cos(around(j, 2 * n)), r1 * sin(around(j, 2 * n)), dome_z(r1, 0, g));
    for (int q = 0; q < n; q++) {
        int a = a0 + q, b = a0 + (q + 1) % n, fa = f0 + 2 * q, fm = f0 + 2 * q + 1, fb = f0 + (2 * q + 2) % (2 * n);
        fea_set_push(dia, fea_mesh_add_elem(m, a, fa, fm, -1, 0));
        fea_set_push(dia, fea_mesh_add_elem(m, a, fm, b, -1, 0));
        fea_set_push(dia, fea_mesh_add_elem(m, b, fm, fb, -1, 0));
    }
}

void fea_build_microspeaker(fea_mesh *m, const fea_microspeaker *g)
{
    double rc = g->rc > 0 ? g->rc : g->R - g->d, d = g->R - rc;
    int nc = g->nc, ns = 4 * nc, ntr = 0;
    while (ns < g->ncirc) { ns *= 2; ntr++; }
    fea_set *dia = fea_mesh_add_set(m, "diaphragm", FEA_SET_ELEMS);
    /* the dome: an O-grid, then (ncirc > 4 nc) rings doubling the points
     * around in its outer band, up to the roll's count at the coil radius */
    double band = ntr ? rc * fmin(0.3, 0.08 * ntr) : 0, rt = rc - band;
    ogrid(m, rt, nc, g->ndome, dome_z, g, 0, dia);
    for (int t = 0, n = 4 * nc; t < ntr; t++, n *= 2)
        doubling_ring(m, g, n, rt + band * t / ntr, rt + band * (t + 1) / ntr, dia);
    /* rings at the O-grid's boundary angles */
    double *phi = ms_xmalloc(sizeof(double) * (size_t)ns);
    for (int q = 0; q < ns; q++) phi[q] = ntr ? around(q, ns) : -0.75 * M_PI + (q / nc) * 0.5 * M_PI + (2.0 * (q % nc) / nc) * 0.25 * M_PI;
    int roll0 = m->nn;
    for (int k = 0; k <= g->nroll; k++) {
        double s = (double)k / g->nroll, r = rc + s * d;
        for (int q = 0; q < ns; q++) {
            double hh = g->h + (g->ncorr > 0 ? g->corr_depth * cos(g->ncorr * phi[q]) : 0);
            fea_mesh_add_node(m, r * cos(phi[q]), r * sin(phi[q]), hh * sin(M_PI * s));
        }
    }
    for (int k = 0; k < g->nroll; k++)
        for (int q = 0; q < ns; q++) {
            int a = roll0 + k * ns + q, b = roll0 + k * ns + (q + 1) % ns;
            fea_set_push(dia, fea_mesh_add_elem(m, a, a + ns, b + ns, b, 0));
        }
    /* coil cylinder hanging from the dome's rim, outward normal */
    double *px = ms_xmalloc(sizeof(double) * 2 * (size_t)ns), *py = px + ns;
    for (int q = 0; q < ns; q++) px[q] = rc * cos(phi[q]), py[q] = rc * sin(phi[q]);
    fea_mesh_coil(m, px, py, ns, g->hvc, g->ncoil, NULL);
    ms_free(px);
    ms_free(phi);
    fea_mesh_merge_nodes(m, 1e-9 * g->R);
    boundary_nodes(m, fea_mesh_add_set(m, "rim", FEA_SET_NODES), g->R, 1e-9 * g->R);
}

/* Every edge shared by exactly two elements must be traversed in opposite
 * directions by them; junctions of three or more (a coil on a diaphragm)
 * are not judged. Returns 0, or -1 with *bad = an offending element. */
typedef struct edge { int a, b, e, dir, count; } edge;
static int cmp_edge(const void *x, const void *y)
{
    const edge *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    if (p->b != q->b) return p->b < q->b ? -1 : 1;
    return p->e - q->e;
}

int fea_mesh_check_orientation(const fea_mesh *m, int *bad)
{
    edge *E = ms_xmalloc(sizeof(edge) * 4 * (size_t)(m->ne ? m->ne : 1));
    int n = 0;
    for (int e = 0; e < m->ne; e++) {
        const int *q = m->conn + 4 * e;
        int nn = q[3] < 0 ? 3 : 4;
        for (int k = 0; k < nn; k++) {
            int a = q[k], b = q[(k + 1) % nn];
            E[n++] = (edge){a < b ? a : b, a < b ? b : a, e, a < b ? 1 : -1, 0};
        }
    }
    qsort(E, (size_t)n, sizeof(edge), cmp_edge);
    int rc = 0;
    for (int i = 0; i < n;) {
        int j = i;
        while (j < n && E[j].a == E[i].a && E[j].b == E[i].b) j++;
        if (j - i == 2 && E[i].dir == E[i + 1].dir) { *bad = E[i + 1].e; rc = -1; break; }
        i = j;
    }
    ms_free(E);
    return rc;
}
