/* A flat velocity field on a BEM group (vshape.h). */
#include "vshape.h"
#include <math.h>
#include <string.h>
#include "../util/xalloc.h"
#include "vec.h"

static void *dup(const void *p, size_t n)
{
    void *q = ms_xmalloc(n ? n : 1);
    if (n) memcpy(q, p, n);
    return q;
}

void fld_vshape_copy(fld_vshape *out, const fld_vshape *in)
{
    *out = *in;
    out->uv = dup(in->uv, sizeof(double) * 2 * (size_t)in->nn);
    out->conn = dup(in->conn, sizeof(int) * 4 * (size_t)in->ne);
    out->val = dup(in->val, sizeof(double) * (size_t)in->nb * (size_t)in->nn);
}

void fld_vshape_free(fld_vshape *s)
{
    ms_free(s->uv);
    ms_free(s->conn);
    ms_free(s->val);
    memset(s, 0, sizeof *s);
}

double fld_vshape_cos(const fld_vshape *s, const double n[3])
{
    double ax[3];
    fld_cross3(s->U, s->V, ax);
    return fld_dot3(ax, n);
}

/* barycentric coordinates of p in triangle a b c; 1 if inside (with a
 * relative tolerance for points on an edge) */
static int bary(const double *a, const double *b, const double *c, const double *p, double *l)
{
    double d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (d == 0) return 0;
    l[1] = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / d;
    l[2] = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / d;
    l[0] = 1 - l[1] - l[2];
    const double tol = -1e-9;
    return l[0] >= tol && l[1] >= tol && l[2] >= tol;
}

int fld_vshape_at(const fld_vshape *s, const double x[3], double *out)
{
    double d[3] = {x[0] - s->o[0], x[1] - s->o[1], x[2] - s->o[2]};
    double p[2] = {fld_dot3(d, s->U), fld_dot3(d, s->V)};
    for (int e = 0; e < s->ne; e++) {
        const int *c = s->conn + 4 * e;
        for (int t = 0; t < (c[3] < 0 ? 1 : 2); t++) {
            int i0 = c[0], i1 = c[1 + t], i2 = c[2 + t];
            double l[3];
            if (!bary(s->uv + 2 * i0, s->uv + 2 * i1, s->uv + 2 * i2, p, l)) continue;
            for (int b = 0; b < s->nb; b++) {
                const double *v = s->val + (size_t)b * s->nn;
                out[b] = l[0] * v[i0] + l[1] * v[i1] + l[2] * v[i2];
            }
            return 1;
        }
    }
    /* off the facets: the nearest point of their edges, within reach */
    int ia = -1, ib = -1;
    double dmin = INFINITY, tmin = 0;
    for (int e = 0; e < s->ne; e++) {
        const int *c = s->conn + 4 * e;
        for (int a = 0, nv = c[3] < 0 ? 3 : 4; a < nv; a++) {
            const double *u = s->uv + 2 * c[a], *w = s->uv + 2 * c[(a + 1) % nv];
            double ex = w[0] - u[0], ey = w[1] - u[1], l2 = ex * ex + ey * ey;
            double t = l2 > 0 ? ((p[0] - u[0]) * ex + (p[1] - u[1]) * ey) / l2 : 0;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            double dx = u[0] + t * ex - p[0], dy = u[1] + t * ey - p[1], d = dx * dx + dy * dy;
            if (d < dmin) dmin = d, ia = c[a], ib = c[(a + 1) % nv], tmin = t;
        }
    }
    int on = ia >= 0 && dmin <= s->reach * s->reach;
    for (int b = 0; b < s->nb; b++) {
        const double *v = s->val + (size_t)b * s->nn;
        out[b] = on ? (1 - tmin) * v[ia] + tmin * v[ib] : 0;
    }
    return on;
}
