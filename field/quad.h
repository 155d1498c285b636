/* Quadrature on a flat facet: the n x n Gauss-Legendre product rule, on the
 * bilinear map of a quadrilateral or on the collapsed (Duffy) square of a
 * triangle (exact for polynomials of degree 2n - 1 in the facet's own
 * coordinates), with the facet's shape functions at each point (linear on a
 * triangle, bilinear on a quadrilateral) for fields given at the nodes. */
#ifndef FLD_QUAD_H
#define FLD_QUAD_H
#include "mesh.h"

#define FLD_QMAX 16         /* n <= FLD_QMAX */

typedef struct fld_qp {
    double x[3];            /* point */
    double w;               /* weight, area included */
    double N[4];            /* shape functions of the facet's nodes */
} fld_qp;

/* n x n points of facet f into q (room for n^2): their number. */
int fld_facet_gauss(const fld_facet *f, int n, fld_qp *q);

#endif
