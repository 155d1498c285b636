/* The Rayleigh integral: a plane surface vibrating in an infinite rigid
 * baffle (z = 0, the fluid in z > 0; Williams, Fourier Acoustics, 2.8;
 * Kinsler et al. 7.4; Pierce 5.2):
 *     p(x) = (j w rho / 2 pi) integral over S of v(y) e^{-jk|x-y|}/|x-y| dS(y),
 *     far field r e^{jkr} p = (j w rho / 2 pi) integral of v(y) e^{jk d.y} dS,
 * with v the normal velocity (+z) interpolated from its values at the mesh's
 * nodes by the facets' shape functions (linear triangles, bilinear quads).
 *
 * A source is a group of facets of a plane mesh in z = 0 (normals +z) with
 * either a uniform velocity (a piston of any shape: 1/S per unit volume
 * velocity) or normal velocities at the mesh's nodes (a vibration shape: an
 * FEA diaphragm's mode or operating shape, in m/s per unit amplitude). The
 * modal radiation matrix is the Galerkin form
 *     Z_ij = integral of conj(v_i) p_j dS,
 * the outer integral by 2 x 2 Gauss points per facet, the inner one by
 * Gauss points on facets far from the outer point (4 x 4 within 4 facet
 * sizes, 3 x 3 within 8, 2 x 2 beyond) and, on the facet itself and its
 * neighbours (within 2 sizes), by polar coordinates about the point's foot: each facet the
 * signed sum of the triangles from the foot to its edges, R itself as the
 * radial variable (R dR = rho drho takes the 1/R away) and a sinh map along
 * the edge (Johnston's transformation) where the foot is near the edge's
 * line. Near and far fields come from the same integrals. */
#ifndef FLD_RAYLEIGH_H
#define FLD_RAYLEIGH_H
#include "field.h"
#include "mesh.h"

typedef struct fld_source {
    int group;                      /* the facets of this group radiate */
    const double complex *vn;       /* NULL: uniform, per unit volume velocity; else a value per mesh node */
    /* the BEM's only (fld_bem_new): with vn NULL, shape comp of a flat
     * velocity field laid on the group (vshape.h) */
    const struct fld_vshape *shape;
    int comp;
} fld_source;

/* The model copies what it needs of the mesh and the velocities. */
fld_model *fld_rayleigh_new(const fld_mesh *m, const fld_source *src, int n, fld_medium med, char *err, size_t errlen);

#endif
