/* The boundary integrals of a flat facet for a constant density, seen from
 * a collocation point x with normal nx (G = e^{-jkr}/(4 pi r), r = |x - y|,
 * n the facet's normal):
 *   S  = integral of G dS                    (single layer)
 *   K  = integral of dG/dn_y dS              (double layer)
 *   Kt = integral of dG/dn_x dS              (its adjoint)
 *   H  = integral of d2G/dn_x dn_y dS        (hypersingular: the limit from
 *                                             the fluid, finite on the facet itself)
 * Far from the facet by Gauss points; near it (and on it) as G = G0 + F,
 * G0 = 1/(4 pi r) integrated in closed form over the polygon, F = (e^{-jkr} - 1)/(4 pi r)
 * smooth, by Gauss points. The closed forms (e.g. Graglia, IEEE Trans.
 * Antennas Propag. 41, 1993; the solid angle of a polygon), with, for each
 * edge of length L, unit direction t, outward normal m = t x n in the plane,
 * x0 the foot of x, h = (x - y).n, s the abscissae of the edge's ends
 * from x0 along t, d = (edge - x0).m, R the distances from x to the ends,
 * R0^2 = d^2 + h^2:
 *   L_e  = integral over the edge of dl/r = ln((R_b + s_b)/(R_a + s_a))
 *   b_e  = atan(d s_b/(R0^2 + |h| R_b)) - atan(d s_a/(R0^2 + |h| R_a))
 *   integral of 1/r dS         = sum d L_e - |h| sum b_e
 *   integral of h/r^3 dS       = sign(h) sum b_e                (the solid angle)
 *   integral of (x - y)/r^3 dS = n sign(h) sum b_e + sum m L_e
 * H by Maue's identity, exact for a flat facet and x off its edges
 * (Maue 1949; Burton & Miller 1971 use the same to regularise it):
 *   H = k^2 (nx . n) S - line integral over the facet's boundary of (grad_y G x nx) . dl,
 * the line integral of grad_y G0 = (x - y)/(4 pi r^3) in closed form per edge,
 * that of grad_y F = -F'(r) (x - y)/r by Gauss points. */
#ifndef FLD_BEMINT_H
#define FLD_BEMINT_H
#include <complex.h>
#include "mesh.h"
#include "quad.h"

typedef struct fld_bemint {
    double complex S, K, Kt, H;
} fld_bemint;

/* near rule; self: x is the facet's own collocation point (K = Kt = 0 there) */
void fld_bemint_near(const fld_facet *f, const double *x, const double *nx, double k, int self, fld_bemint *out);
/* the solid angle the facet subtends at x (signed: positive on its normal's side) */
double fld_bemint_solid_angle(const fld_facet *f, const double *x);
/* Gauss points q (from fld_facet_gauss) of facet f */
void fld_bemint_far(const fld_qp *q, int nq, const double *n, const double *x, const double *nx, double k,
                    fld_bemint *out);
/* fld_bemint_far's S and K alone (a field point's representation needs no
 * more), by the same operations: the same bits */
void fld_bemint_far_sk(const fld_qp *q, int nq, const double *n, const double *x, double k, double complex *S,
                       double complex *K);

#endif
