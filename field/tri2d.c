/* Constrained triangulation of a polygon with holes (see tri2d.h). */
#include "tri2d.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

typedef struct tri {
    int v[3];               /* counter-clockwise */
    int nb[3];              /* triangle across edge (v[i], v[i+1]), -1 on the boundary */
    unsigned char con[3];   /* edge i is a boundary edge */
} tri;

struct fld_tri2d {
    int np, capp;
    double *xy;
    int nt, capt;
    tri *t;
    double eps;             /* orientation tolerance: 1e-12 of the squared extent */
    double tol;             /* length tolerance: 1e-12 of the extent */
};

static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static const double *P(const fld_tri2d *t, int i) { return t->xy + 2 * (size_t)i; }

/* p strictly inside the circumcircle of the counter-clockwise a, b, c */
static int incircle(const double *a, const double *b, const double *c, const double *p, double eps)
{
    double ax = a[0] - p[0], ay = a[1] - p[1], bx = b[0] - p[0], by = b[1] - p[1], cx = c[0] - p[0], cy = c[1] - p[1];
    double d = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
               (cx * cx + cy * cy) * (ax * by - bx * ay);
    double s = (ax * ax + ay * ay + bx * bx + by * by + cx * cx + cy * cy);
    return d > eps * s;
}

static int add_point(fld_tri2d *t, double x, double y)
{
    if (t->np == t->capp) {
        t->capp = t->capp ? 2 * t->capp : 64;
        t->xy = ms_xrealloc(t->xy, sizeof(double) * 2 * (size_t)t->capp);
    }
    t->xy[2 * t->np] = x;
    t->xy[2 * t->np + 1] = y;
    return t->np++;
}

static int add_tri(fld_tri2d *t, int a, int b, int c)
{
    if (t->nt == t->capt) {
        t->capt = t->capt ? 2 * t->capt : 64;
        t->t = ms_xrealloc(t->t, sizeof(tri) * (size_t)t->capt);
    }
    tri *r = &t->t[t->nt];
    r->v[0] = a;
    r->v[1] = b;
    r->v[2] = c;
    for (int i = 0; i < 3; i++) { r->nb[i] = -1; r->con[i] = 0; }
    return t->nt++;
}

static double signed_area(const fld_tri2d *t, const int *l, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) {
        const double *a = P(t, l[i]), *b = P(t, l[(i + 1) % n]);
        s += a[0] * b[1] - a[1] * b[0];
    }
    return s / 2;
}

/* ---- ear clipping ----------------------------------------------------------- */

/* q inside or on the triangle a, b, c (counter-clockwise) */
static int in_tri(const double *a, const double *b, const double *c, const double *q, double eps)
{
    return orient(a, b, q) >= -eps && orient(b, c, q) >= -eps && orient(c, a, q) >= -eps;
}

static int same(const double *a, const double *b) { return a[0] == b[0] && a[1] == b[1]; }

/* q within tol (a length) of the triangle a, b, c (counter-clockwise): each
 * edge's line at most tol away on its outer side, and q inside the box of the
 * corners grown by tol, so that a flat triangle does not reach along its lines */
static int near_tri(const double *a, const double *b, const double *c, const double *q, double tol)
{
    const double *v[3] = {a, b, c};
    for (int k = 0; k < 3; k++) {
        const double *p = v[k], *r = v[(k + 1) % 3];
        if (orient(p, r, q) < -tol * hypot(r[0] - p[0], r[1] - p[1])) return 0;
    }
    for (int d = 0; d < 2; d++) {
        double lo = fmin(a[d], fmin(b[d], c[d])), hi = fmax(a[d], fmax(b[d], c[d]));
        if (q[d] < lo - tol || q[d] > hi + tol) return 0;
    }
    return 1;
}

static int splice(int **poly, int *n, int ipick, const int *h, int nh, int im);

/* Merge hole h (clockwise) into the polygon poly (counter-clockwise), by a
 * bridge from the hole's rightmost vertex to a visible polygon vertex. */
static int bridge(const fld_tri2d *t, int **poly, int *n, const int *h, int nh)
{
    int im = 0;
    for (int i = 1; i < nh; i++) {
        const double *a = P(t, h[i]), *b = P(t, h[im]);
        if (a[0] > b[0] || (a[0] == b[0] && a[1] < b[1])) im = i;
    }
    const double *M = P(t, h[im]);
    /* the nearest crossing of the ray from M along +x with an edge of the polygon */
    double best = INFINITY;
    int ebest = -1;
    for (int i = 0; i < *n; i++) {
        const double *a = P(t, (*poly)[i]), *b = P(t, (*poly)[(i + 1) % *n]);
        if (!((a[1] <= M[1] && b[1] > M[1]) || (b[1] <= M[1] && a[1] > M[1]))) continue;
        /* the edge must face M (M on its inner, left side): of the two copies of a bridge, the right one */
        if (orient(a, b, M) <= 0) continue;
        double x = a[0] + (M[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
        if (x >= M[0] && x < best) { best = x; ebest = i; }
    }
    if (ebest < 0) return -1;
    const double I2[2] = {best, M[1]};
    int ia = ebest, ib = (ebest + 1) % *n;
    const double *Pa = P(t, (*poly)[ia]), *Pb = P(t, (*poly)[ib]);
    /* the ray meets the edge at its end (a vertex on the ray, or within rounding
     * of it, as when M lies on a grid line): that vertex is seen from M */
    if (hypot(Pa[0] - best, Pa[1] - M[1]) <= t->tol) return splice(poly, n, ia, h, nh, im);
    if (hypot(Pb[0] - best, Pb[1] - M[1]) <= t->tol) return splice(poly, n, ib, h, nh, im);
    int ip = Pa[0] > Pb[0] ? ia : ib;
    /* a reflex vertex inside the triangle M, I, P would hide P: take the one seen at the smallest angle */
    const double *Pp = P(t, (*poly)[ip]);
    double bestang = INFINITY, bestd = INFINITY;
    int ipick = ip;
    const double *A = M, *B = I2, *C = Pp;
    if (orient(A, B, C) < 0) { B = Pp; C = I2; }
    for (int i = 0; i < *n; i++) {
        if (i == ip) continue;
        const double *q = P(t, (*poly)[i]), *qp = P(t, (*poly)[(i + *n - 1) % *n]), *qn = P(t, (*poly)[(i + 1) % *n]);
        if (orient(qp, q, qn) > 0) continue;    /* convex: cannot hide */
        if (!near_tri(A, B, C, q, t->tol)) continue;
        if (same(q, M)) continue;
        double dx = q[0] - M[0], dy = q[1] - M[1], ang = fabs(atan2(dy, dx)), d = hypot(dx, dy);
        if (ang < bestang - 1e-12 || (ang < bestang + 1e-12 && d < bestd)) { bestang = ang; bestd = d; ipick = i; }
    }
    return splice(poly, n, ipick, h, nh, im);
}

/* poly[0..ipick], hole h from im around to im, then the bridge back to poly[ipick] */
static int splice(int **poly, int *n, int ipick, const int *h, int nh, int im)
{
    int nn = *n + nh + 2;
    int *q = ms_xmalloc(sizeof(int) * (size_t)nn), k = 0;
    for (int i = 0; i <= ipick; i++) q[k++] = (*poly)[i];
    for (int i = 0; i <= nh; i++) q[k++] = h[(im + i) % nh];
    q[k++] = (*poly)[ipick];
    for (int i = ipick + 1; i < *n; i++) q[k++] = (*poly)[i];
    ms_free(*poly);
    *poly = q;
    *n = nn;
    return 0;
}

static int ear_clip(fld_tri2d *t, int *poly, int n)
{
    int *nx = ms_xmalloc(sizeof(int) * (size_t)n), *pv = ms_xmalloc(sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) { nx[i] = (i + 1) % n; pv[i] = (i + n - 1) % n; }
    int left = n, cur = 0, stall = 0, rc = 0;
    while (left > 3) {
        int a = pv[cur], b = cur, c = nx[cur];
        const double *pa = P(t, poly[a]), *pb = P(t, poly[b]), *pc = P(t, poly[c]);
        int ear = orient(pa, pb, pc) > t->eps;
        if (ear)
            for (int j = nx[c]; j != a; j = nx[j]) {
                const double *q = P(t, poly[j]);
                if (same(q, pa) || same(q, pb) || same(q, pc)) continue;
                if (in_tri(pa, pb, pc, q, t->eps)) { ear = 0; break; }
            }
        if (ear) {
            add_tri(t, poly[a], poly[b], poly[c]);
            nx[a] = c;
            pv[c] = a;
            left--;
            cur = a;
            stall = 0;
        } else {
            cur = nx[cur];
            if (++stall > 2 * left) { rc = -1; break; }
        }
    }
    if (!rc) {
        int a = pv[cur], b = cur, c = nx[cur];
        if (orient(P(t, poly[a]), P(t, poly[b]), P(t, poly[c])) > t->eps) add_tri(t, poly[a], poly[b], poly[c]);
        else rc = -1;
    }
    ms_free(nx);
    ms_free(pv);
    return rc;
}

/* ---- adjacency and flips ------------------------------------------------------ */

typedef struct hedge {
    int a, b, t, i;
} hedge;

static int hedge_cmp(const void *x, const void *y)
{
    const hedge *p = x, *q = y;
    int pa = p->a < p->b ? p->a : p->b, pb = p->a < p->b ? p->b : p->a;
    int qa = q->a < q->b ? q->a : q->b, qb = q->a < q->b ? q->b : q->a;
    if (pa != qa) return pa < qa ? -1 : 1;
    if (pb != qb) return pb < qb ? -1 : 1;
    return p->t - q->t;
}

/* neighbours from the shared edges (a bridge's two copies pair up too);
 * edges in one triangle only are the boundary's */
static void link(fld_tri2d *t)
{
    hedge *H = ms_xmalloc(sizeof *H * 3 * (size_t)(t->nt > 0 ? t->nt : 1));
    int nh = 0;
    for (int i = 0; i < t->nt; i++)
        for (int k = 0; k < 3; k++) H[nh++] = (hedge){t->t[i].v[k], t->t[i].v[(k + 1) % 3], i, k};
    qsort(H, (size_t)nh, sizeof *H, hedge_cmp);
    for (int i = 0; i < t->nt; i++)
        for (int k = 0; k < 3; k++) { t->t[i].nb[k] = -1; t->t[i].con[k] = 1; }
    for (int i = 0; i + 1 < nh; i++) {
        int a0 = H[i].a < H[i].b ? H[i].a : H[i].b, b0 = H[i].a < H[i].b ? H[i].b : H[i].a;
        int a1 = H[i + 1].a < H[i + 1].b ? H[i + 1].a : H[i + 1].b, b1 = H[i + 1].a < H[i + 1].b ? H[i + 1].b : H[i + 1].a;
        if (a0 == a1 && b0 == b1 && H[i].a == H[i + 1].b) {
            t->t[H[i].t].nb[H[i].i] = H[i + 1].t;
            t->t[H[i + 1].t].nb[H[i + 1].i] = H[i].t;
            t->t[H[i].t].con[H[i].i] = t->t[H[i + 1].t].con[H[i + 1].i] = 0;
            i++;
        }
    }
    ms_free(H);
}

static int edge_index(const tri *r, int a, int b)
{
    for (int k = 0; k < 3; k++)
        if (r->v[k] == a && r->v[(k + 1) % 3] == b) return k;
    return -1;
}

/* Flip edge k of triangle ti if the pair is not locally Delaunay: 1 if flipped. */
static int flip_if_needed(fld_tri2d *t, int ti, int k)
{
    tri *A = &t->t[ti];
    int tj = A->nb[k];
    if (tj < 0 || A->con[k]) return 0;
    int a = A->v[k], b = A->v[(k + 1) % 3], c = A->v[(k + 2) % 3];
    tri *B = &t->t[tj];
    int kb = edge_index(B, b, a);
    if (kb < 0) return 0;
    int d = B->v[(kb + 2) % 3];
    if (!incircle(P(t, a), P(t, b), P(t, c), P(t, d), t->eps)) return 0;
    /* the quadrilateral a d b c must be convex for the new edge c-d */
    if (orient(P(t, c), P(t, a), P(t, d)) <= t->eps || orient(P(t, d), P(t, b), P(t, c)) <= t->eps) return 0;
    /* outer neighbours: across b-c and c-a in A, across a-d and d-b in B */
    int nbc = A->nb[(k + 1) % 3], nca = A->nb[(k + 2) % 3], cbc = A->con[(k + 1) % 3], cca = A->con[(k + 2) % 3];
    int nad = B->nb[(kb + 1) % 3], ndb = B->nb[(kb + 2) % 3], cad = B->con[(kb + 1) % 3], cdb = B->con[(kb + 2) % 3];
    /* new A = (c, a, d), new B = (d, b, c) */
    A->v[0] = c; A->v[1] = a; A->v[2] = d;
    A->nb[0] = nca; A->con[0] = (unsigned char)cca;
    A->nb[1] = nad; A->con[1] = (unsigned char)cad;
    A->nb[2] = tj;  A->con[2] = 0;
    B->v[0] = d; B->v[1] = b; B->v[2] = c;
    B->nb[0] = ndb; B->con[0] = (unsigned char)cdb;
    B->nb[1] = nbc; B->con[1] = (unsigned char)cbc;
    B->nb[2] = ti;  B->con[2] = 0;
    /* the outer neighbours that changed triangle */
    if (nad >= 0) t->t[nad].nb[edge_index(&t->t[nad], d, a)] = ti;
    if (nbc >= 0) t->t[nbc].nb[edge_index(&t->t[nbc], c, b)] = tj;
    return 1;
}

static void lawson(fld_tri2d *t)
{
    for (int pass = 0; pass < 1000; pass++) {
        int flips = 0;
        for (int i = 0; i < t->nt; i++)
            for (int k = 0; k < 3; k++) flips += flip_if_needed(t, i, k);
        if (!flips) break;
    }
}

fld_tri2d *fld_tri2d_new(const double *xy, int np, const int *const *loop, const int *len, int nloops)
{
    fld_tri2d *t = ms_xcalloc(1, sizeof *t);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int i = 0; i < np; i++) {
        add_point(t, xy[2 * i], xy[2 * i + 1]);
        for (int c = 0; c < 2; c++) { lo[c] = fmin(lo[c], xy[2 * i + c]); hi[c] = fmax(hi[c], xy[2 * i + c]); }
    }
    double ext = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    t->eps = 1e-12 * ext * ext;
    t->tol = 1e-12 * ext;
    int n = len[0];
    int *poly = ms_xmalloc(sizeof(int) * (size_t)n);
    memcpy(poly, loop[0], sizeof(int) * (size_t)n);
    if (signed_area(t, poly, n) < 0)
        for (int i = 0; i < n / 2; i++) { int s = poly[i]; poly[i] = poly[n - 1 - i]; poly[n - 1 - i] = s; }
    /* holes, clockwise, bridged in order of decreasing rightmost x */
    int *order = ms_xmalloc(sizeof(int) * (size_t)(nloops > 1 ? nloops : 1));
    double *rx = ms_xmalloc(sizeof(double) * (size_t)(nloops > 0 ? nloops : 1));
    for (int h = 1; h < nloops; h++) {
        order[h - 1] = h;
        rx[h] = -INFINITY;
        for (int i = 0; i < len[h]; i++) rx[h] = fmax(rx[h], P(t, loop[h][i])[0]);
    }
    for (int i = 0; i + 1 < nloops - 1; i++)
        for (int j = i + 1; j < nloops - 1; j++)
            if (rx[order[j]] > rx[order[i]]) { int s = order[i]; order[i] = order[j]; order[j] = s; }
    int rc = 0;
    for (int o = 0; o + 1 < nloops && !rc; o++) {
        int h = order[o], nh = len[h];
        int *hl = ms_xmalloc(sizeof(int) * (size_t)nh);
        memcpy(hl, loop[h], sizeof(int) * (size_t)nh);
        if (signed_area(t, hl, nh) > 0)
            for (int i = 0; i < nh / 2; i++) { int s = hl[i]; hl[i] = hl[nh - 1 - i]; hl[nh - 1 - i] = s; }
        rc = bridge(t, &poly, &n, hl, nh);
        ms_free(hl);
    }
    ms_free(order);
    ms_free(rx);
    if (!rc) rc = ear_clip(t, poly, n);
    ms_free(poly);
    if (rc) {
        fld_tri2d_free(t);
        return NULL;
    }
    link(t);
    lawson(t);
    return t;
}

/* distance from q to the segment a-b */
static double seg_dist(const double *a, const double *b, const double *q)
{
    double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    double s = l2 > 0 ? ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2 : 0;
    s = fmax(0, fmin(1, s));
    return hypot(q[0] - a[0] - s * dx, q[1] - a[1] - s * dy);
}

int fld_tri2d_insert(fld_tri2d *t, double x, double y, double dmin)
{
    double q[2] = {x, y};
    int host = -1;
    for (int i = 0; i < t->nt; i++) {
        const tri *r = &t->t[i];
        const double *a = P(t, r->v[0]), *b = P(t, r->v[1]), *c = P(t, r->v[2]);
        for (int k = 0; k < 3; k++) {
            if (hypot(P(t, r->v[k])[0] - x, P(t, r->v[k])[1] - y) < dmin) return -1;
            if (r->con[k] && seg_dist(P(t, r->v[k]), P(t, r->v[(k + 1) % 3]), q) < dmin) return -1;
        }
        if (host < 0 && orient(a, b, q) > t->eps && orient(b, c, q) > t->eps && orient(c, a, q) > t->eps) host = i;
    }
    if (host < 0) return -1;
    int id = add_point(t, x, y);
    /* split host (a, b, c) into (a, b, p), (b, c, p), (c, a, p) */
    tri old = t->t[host];
    int t1 = add_tri(t, old.v[1], old.v[2], id), t2 = add_tri(t, old.v[2], old.v[0], id);
    tri *h = &t->t[host];
    h->v[0] = old.v[0]; h->v[1] = old.v[1]; h->v[2] = id;
    h->nb[0] = old.nb[0]; h->con[0] = old.con[0];
    h->nb[1] = t1; h->con[1] = 0;
    h->nb[2] = t2; h->con[2] = 0;
    tri *r1 = &t->t[t1], *r2 = &t->t[t2];
    r1->nb[0] = old.nb[1]; r1->con[0] = old.con[1]; r1->nb[1] = t2; r1->nb[2] = host;
    r2->nb[0] = old.nb[2]; r2->con[0] = old.con[2]; r2->nb[1] = host; r2->nb[2] = t1;
    if (old.nb[1] >= 0) t->t[old.nb[1]].nb[edge_index(&t->t[old.nb[1]], old.v[2], old.v[1])] = t1;
    if (old.nb[2] >= 0) t->t[old.nb[2]].nb[edge_index(&t->t[old.nb[2]], old.v[0], old.v[2])] = t2;
    lawson(t);
    return id;
}

static double longest(const fld_tri2d *t, const tri *r, int *k)
{
    double l = 0;
    *k = 0;
    for (int i = 0; i < 3; i++) {
        const double *a = P(t, r->v[i]), *b = P(t, r->v[(i + 1) % 3]);
        double d = hypot(b[0] - a[0], b[1] - a[1]);
        if (d > l) { l = d; *k = i; }
    }
    return l;
}

void fld_tri2d_refine(fld_tri2d *t, double lmax, double dmin)
{
    /* a refused triangle is not tried again; every insertion shortens some edge, so this ends */
    unsigned char *tried = NULL;
    int cap = 0;
    for (int iter = 0; iter < 100000; iter++) {
        if (cap < t->nt) {
            tried = ms_xrealloc(tried, (size_t)t->nt * 2);
            memset(tried + cap, 0, (size_t)(2 * t->nt - cap));
            cap = 2 * t->nt;
        }
        int worst = -1, kw = 0;
        double lw = lmax;
        for (int i = 0; i < t->nt; i++) {
            int k;
            double l = longest(t, &t->t[i], &k);
            if (l > lw && !tried[i]) { lw = l; worst = i; kw = k; }
        }
        if (worst < 0) break;
        const tri *r = &t->t[worst];
        const double *a = P(t, r->v[kw]), *b = P(t, r->v[(kw + 1) % 3]), *c = P(t, r->v[(kw + 2) % 3]);
        /* the middle of the longest edge, nudged into the triangle; else its centroid */
        double x = 0.5 * (a[0] + b[0]) * 0.96 + c[0] * 0.04, y = 0.5 * (a[1] + b[1]) * 0.96 + c[1] * 0.04;
        double gx = (a[0] + b[0] + c[0]) / 3, gy = (a[1] + b[1] + c[1]) / 3;
        int before = t->nt;
        if (fld_tri2d_insert(t, x, y, dmin) < 0 && fld_tri2d_insert(t, gx, gy, dmin) < 0) tried[worst] = 1;
        /* insertions renumber nothing: new triangles are appended, old ones reshaped (try them again) */
        if (t->nt != before) memset(tried, 0, (size_t)cap);
    }
    ms_free(tried);
}

int fld_tri2d_ntri(const fld_tri2d *t) { return t->nt; }
const int *fld_tri2d_tri(const fld_tri2d *t, int i) { return t->t[i].v; }
int fld_tri2d_npoints(const fld_tri2d *t) { return t->np; }
const double *fld_tri2d_point(const fld_tri2d *t, int id) { return P(t, id); }

void fld_tri2d_free(fld_tri2d *t)
{
    if (!t) return;
    ms_free(t->xy);
    ms_free(t->t);
    ms_free(t);
}
