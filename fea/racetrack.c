/* Rectangular and racetrack microspeakers: a dome (or a flat plate) inside
 * the coil line, a surround of width d from it to the rim, and the coil's
 * wall hanging from the coil line. The rim is a rectangle lx x ly with
 * rounded corners of radius rcorner (a racetrack: rcorner = ly/2); the coil
 * line is it offset inwards by d (corner radius rcorner - d, which must be
 * positive). The dome is an O-grid: a core of nx x ny cells whose corners
 * face the coil line's corner arcs, and rings blending out to the coil
 * line; the surround's rings follow the coil line's outward normals, so
 * that they reach the rim's rounded rectangle exactly. */
#include "mesh.h"
#include <math.h>
#include <stdlib.h>
#include "../util/xalloc.h"

/* The coil line: half-sides a, b, corner radius r. */
typedef struct rrect { double a, b, r; } rrect;

/* The point of side k (0 bottom, 1 right, 2 top, 3 left) at fraction u of
 * its length, each side running counter-clockwise from the middle of one
 * corner arc to the middle of the next, and the outward normal there. */
static void rr_side(const rrect *q, int k, double u, double P[2], double N[2])
{
    double arc = 0.25 * M_PI * q->r, len = 2 * (k % 2 ? q->b - q->r : q->a - q->r);
    double s = u * (2 * arc + len);
    /* in a frame where the side is the bottom one: its start corner at
     * (-(A - r), -(B - r)), A, B the half-sides along and across */
    double A = k % 2 ? q->b : q->a, B = k % 2 ? q->a : q->b, x, y, nx, ny;
    if (s < arc) {                 /* the second half of the start corner */
        double t = 1.25 * M_PI + s / q->r;
        nx = cos(t), ny = sin(t);
        x = -(A - q->r) + q->r * nx, y = -(B - q->r) + q->r * ny;
    } else if (s <= arc + len) {   /* the flat side */
        nx = 0, ny = -1;
        x = -(A - q->r) + (s - arc), y = -B;
    } else {                       /* the first half of the end corner */
        double t = 1.5 * M_PI + (s - arc - len) / q->r;
        nx = cos(t), ny = sin(t);
        x = (A - q->r) + q->r * nx, y = -(B - q->r) + q->r * ny;
    }
    /* rotate the bottom-side frame to side k: by k quarter turns */
    double c = k == 0 ? 1 : k == 2 ? -1 : 0, sn = k == 1 ? 1 : k == 3 ? -1 : 0;
    P[0] = c * x - sn * y, P[1] = sn * x + c * y;
    N[0] = c * nx - sn * ny, N[1] = sn * nx + c * ny;
}

void fea_build_rectspeaker(fea_mesh *m, const fea_rectspeaker *g)
{
    double a = g->lx / 2 - g->d, b = g->ly / 2 - g->d, r = g->rcorner - g->d;
    rrect q = {a, b, r};
    /* the core: nx x ny cells, nx + ny = ncirc / 2 split as the coil line's sides are */
    int half = g->ncirc / 2;
    int nx = (int)lround(half * (a - r + 0.25 * M_PI * r) / (a + b - 2 * r + 0.5 * M_PI * r));
    if (nx < 1) nx = 1;
    if (nx > half - 1) nx = half - 1;
    int ny = half - nx, ns = 2 * (nx + ny);
    double ca = 0.45 * a, cb = 0.45 * b;   /* the core's half-sides */
    fea_set *dia = fea_mesh_add_set(m, "diaphragm", FEA_SET_ELEMS), *dome = fea_mesh_add_set(m, "dome", FEA_SET_ELEMS);
    fea_set *sur = fea_mesh_add_set(m, "surround", FEA_SET_ELEMS);
    /* dome height: H (1 - rho^2), rho 0 at the centre to 1 at the coil line
     * (the core's rings in proportion, then the blocks' rings) */
    const double alpha = 0.45;
    int base = m->nn;
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            double u = -1 + 2.0 * i / nx, v = -1 + 2.0 * j / ny, rho = alpha * fmax(fabs(u), fabs(v));
            fea_mesh_add_node(m, ca * u, cb * v, g->H * (1 - rho * rho));
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int n0 = base + j * (nx + 1) + i;
            int e = fea_mesh_add_elem(m, n0, n0 + 1, n0 + nx + 2, n0 + nx + 1, 0);
            fea_set_push(dia, e);
            fea_set_push(dome, e);
        }
    /* the core's boundary, counter-clockwise from its bottom-left corner, and
     * the coil line's points facing it: side by side, the same count */
    double *cx = ms_xmalloc(sizeof(double) * 6 * (size_t)ns), *cy = cx + ns, *px = cy + ns, *py = px + ns;
    double *qx = py + ns, *qy = qx + ns;
    int k = 0;
    for (int side = 0; side < 4; side++) {
        int nseg = side % 2 ? ny : nx;
        for (int i = 0; i < nseg; i++, k++) {
            double u = (double)i / nseg, t = -1 + 2 * u;
            double x, y;
            switch (side) {
            case 0: x = ca * t; y = -cb; break;
            case 1: x = ca; y = cb * t; break;
            case 2: x = -ca * t; y = cb; break;
            default: x = -ca; y = -cb * t; break;
            }
            cx[k] = x, cy[k] = y;
            double P[2], N[2];
            rr_side(&q, side, u, P, N);
            px[k] = P[0], py[k] = P[1], qx[k] = N[0], qy[k] = N[1];
        }
    }
    /* the blocks: ndome rings from the core's boundary to the coil line */
    int ring0 = m->nn;
    for (int kk = 0; kk <= g->ndome; kk++) {
        double s = (double)kk / g->ndome, rho = alpha + (1 - alpha) * s;
        for (int i = 0; i < ns; i++)
            fea_mesh_add_node(m, (1 - s) * cx[i] + s * px[i], (1 - s) * cy[i] + s * py[i], g->H * (1 - rho * rho));
    }
    /* ring 0 is the core's boundary: its nodes merge with the core's */
    for (int kk = 0; kk < g->ndome; kk++)
        for (int i = 0; i < ns; i++) {
            int n0 = ring0 + kk * ns + i, n1 = ring0 + kk * ns + (i + 1) % ns;
            int e = fea_mesh_add_elem(m, n0, n0 + ns, n1 + ns, n1, 0);   /* +z normal, as the core's */
            fea_set_push(dia, e);
            fea_set_push(dome, e);
        }
    /* the surround: nroll rings along the outward normals, height h sin(pi s) */
    int sur0 = m->nn;
    for (int kk = 0; kk <= g->nroll; kk++) {
        double s = (double)kk / g->nroll;
        for (int i = 0; i < ns; i++)
            fea_mesh_add_node(m, px[i] + s * g->d * qx[i], py[i] + s * g->d * qy[i], g->h * sin(M_PI * s));
    }
    for (int kk = 0; kk < g->nroll; kk++)
        for (int i = 0; i < ns; i++) {
            int n0 = sur0 + kk * ns + i, n1 = sur0 + kk * ns + (i + 1) % ns;
            int e = fea_mesh_add_elem(m, n0, n0 + ns, n1 + ns, n1, 0);
            fea_set_push(dia, e);
            fea_set_push(sur, e);
        }
    /* the coil's wall, down from the coil line */
    fea_mesh_coil(m, px, py, ns, g->hvc, g->ncoil, fea_mesh_add_set(m, "coilwall", FEA_SET_ELEMS));
    fea_set *rim = fea_mesh_add_set(m, "rim", FEA_SET_NODES);
    for (int i = 0; i < ns; i++) fea_set_push(rim, sur0 + g->nroll * ns + i);
    ms_free(cx);
    fea_mesh_merge_nodes(m, 1e-9 * (g->lx + g->ly));
}
