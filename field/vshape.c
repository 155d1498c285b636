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

void fld_vshape_at(const fld_vshape *s, const double x[3], double *out)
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
            return;
        }
    }
    int near = 0;
    double dmin = INFINITY;
    for (int i = 0; i < s->nn; i++) {
        double du = s->uv[2 * i] - p[0], dv = s->uv[2 * i + 1] - p[1], r = du * du + dv * dv;
        if (r < dmin) dmin = r, near = i;
    }
    for (int b = 0; b < s->nb; b++) out[b] = s->nn ? s->val[(size_t)b * s->nn + near] : 0;
}
