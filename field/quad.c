/* Facet quadrature (see quad.h). */
#include "quad.h"
#include <math.h>
#include <pthread.h>
#include "field.h"

/* the Gauss-Legendre rules of 1 to FLD_QMAX points, computed once (a body's
 * meshes ask for one per facet) */
static double rule_x[FLD_QMAX + 1][FLD_QMAX], rule_w[FLD_QMAX + 1][FLD_QMAX];
static pthread_once_t rules_once = PTHREAD_ONCE_INIT;

static void rules_make(void)
{
    for (int n = 1; n <= FLD_QMAX; n++) fld_gauss_legendre(n, rule_x[n], rule_w[n]);
}

static void quad_map(const fld_facet *f, double xi, double eta, double *x, double *N, double *jac)
{
    N[0] = 0.25 * (1 - xi) * (1 - eta);
    N[1] = 0.25 * (1 + xi) * (1 - eta);
    N[2] = 0.25 * (1 + xi) * (1 + eta);
    N[3] = 0.25 * (1 - xi) * (1 + eta);
    double dxi[3], deta[3];
    for (int c = 0; c < 3; c++) {
        x[c] = N[0] * f->v[0][c] + N[1] * f->v[1][c] + N[2] * f->v[2][c] + N[3] * f->v[3][c];
        dxi[c] = 0.25 * (-(1 - eta) * f->v[0][c] + (1 - eta) * f->v[1][c] + (1 + eta) * f->v[2][c] - (1 + eta) * f->v[3][c]);
        deta[c] = 0.25 * (-(1 - xi) * f->v[0][c] - (1 + xi) * f->v[1][c] + (1 + xi) * f->v[2][c] + (1 - xi) * f->v[3][c]);
    }
    if (jac) {
        double n0 = dxi[1] * deta[2] - dxi[2] * deta[1], n1 = dxi[2] * deta[0] - dxi[0] * deta[2],
               n2 = dxi[0] * deta[1] - dxi[1] * deta[0];
        *jac = sqrt(n0 * n0 + n1 * n1 + n2 * n2);
    }
}

int fld_facet_gauss(const fld_facet *f, int n, fld_qp *q)
{
    if (n > FLD_QMAX) n = FLD_QMAX;
    pthread_once(&rules_once, rules_make);
    const double *x = rule_x[n], *w = rule_w[n];
    int k = 0;
    if (f->nv == 4) {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double jac;
                quad_map(f, x[i], x[j], q[k].x, q[k].N, &jac);
                q[k].w = w[i] * w[j] * jac;
                k++;
            }
        return k;
    }
    /* triangle: xi1 = u, xi2 = v (1 - u), (u, v) in [0, 1]^2, Jacobian 2A (1 - u) */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double u = 0.5 * (x[i] + 1), v = 0.5 * (x[j] + 1), a = u, b = v * (1 - u);
            q[k].N[0] = 1 - a - b;
            q[k].N[1] = a;
            q[k].N[2] = b;
            q[k].N[3] = 0;
            for (int c = 0; c < 3; c++) q[k].x[c] = q[k].N[0] * f->v[0][c] + a * f->v[1][c] + b * f->v[2][c];
            q[k].w = 0.25 * w[i] * w[j] * (1 - u) * 2 * f->area;
            k++;
        }
    return k;
}
