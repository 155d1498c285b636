/* The exterior Helmholtz problem on a closed surface by the boundary element
 * method: constant elements on flat facets, collocation at the facets'
 * centroids (Marburg & Nolte, Computational Acoustics of Noise Propagation
 * in Fluids, 2008, ch. 1, 11; Kirkup, The Boundary Element Method in
 * Acoustics, 2007).
 *
 * With n the normal out of the body, v the normal velocity along it, and
 * dp/dn = -j w rho v, the pressure outside is
 *     p(x) = integral over S of [p dG/dn_y + j w rho v G] dS,   G = e^{-jkr}/(4 pi r);
 * on a smooth point of the surface (every centroid of a flat facet)
 *     p/2 - K p = j w rho S v                       (Helmholtz, CBIE)
 *     H p = -j w rho (v/2 + Kt v)                   (its normal derivative, HBIE)
 * (S, K, Kt, H: bemint.h; principal values on the facet itself, where K and
 * Kt vanish and H is regularised exactly by Maue's identity). The CBIE alone
 * fails at the eigenfrequencies of the interior Dirichlet problem. Two cures:
 *   CHIEF (Schenck, JASA 44, 1968; the default): M more equations, the
 *     representation formula at points inside the body, where the exterior
 *     field's representation vanishes: K(x) p + j w rho S(x) v = 0; the
 *     n + M equations solved in least squares. M = 8 + k 2a (a the body's
 *     extent from the origin) points from a Halton sequence, inside (the
 *     facets' solid angles sum to 4 pi), away from the surface; several, so
 *     that no interior mode has all of them on its nodal surfaces.
 *   Burton-Miller (Proc. R. Soc. A 323, 1971): the CBIE plus beta = -j/k
 *     times the HBIE, unique at every frequency.
 * CHIEF is the default because it keeps the CBIE's accuracy: with constant
 * elements on a faceted curved surface the HBIE's Kt applied to a smooth
 * density converges only as h (the facets' normals turn by h/R from one to
 * the next), the CBIE as h^2 (K of a constant is the solid angle, exact on
 * any polyhedron). On a pulsating sphere at kR = 1, h = R/16: Z within 0.10 %
 * by CHIEF, 1.25 % by Burton-Miller; at the interior resonance kR = pi: CHIEF
 * 0.10 %, the CBIE alone 15 % (docs/radiation.md).
 * The least squares: the normal equations (A^H A + C^H C) p = A^H b + C^H c
 * through the LU of the collocation matrix A and Woodbury's identity (the
 * cost of one LU, LAPACK zgetrf/zgetrs, one right-hand side per source);
 * where A is near-singular (its reciprocal condition below 1e-9: at an
 * interior resonance) by QR of the stacked system (zgels) instead.
 *
 * A source's velocity is constant on each facet (its mean over the facet:
 * uniform 1/S for a patch per unit volume velocity, or the mean of the nodal
 * shape). Impedance: Z_ij = sum over facets of A_e conj(v_i,e) p_j,e
 * (field.h).
 *
 * A body model (fld_bem_body_new) meshes its body per frequency: element
 * sizes h_L = h_0 2^{-L/8} from the coarsest h_0 (a quarter of a box's or a
 * cylinder's smallest dimension, a twelfth of a sphere's radius: the body
 * and its patches resolved at any frequency), each level built once, when first needed; frequency f
 * uses the coarsest level whose largest facet gives per_lambda facets per
 * wavelength. A frequency's mesh depends on that frequency alone. */
#ifndef FLD_BEM_H
#define FLD_BEM_H
#include "field.h"
#include "mesh.h"
#include "mesher.h"
#include "rayleigh.h"
#include "vshape.h"

enum { FLD_BEM_CHIEF, FLD_BEM_BURTON_MILLER, FLD_BEM_CBIE };

typedef struct fld_bem_opts {
    double per_lambda;      /* facets per wavelength: the body's meshes, and the check of a fixed mesh
                             * (0: 6; negative: no check of a fixed mesh) */
    int method;             /* FLD_BEM_CHIEF (default), FLD_BEM_BURTON_MILLER, or FLD_BEM_CBIE alone
                             * (for comparison: it fails at the interior resonances) */
    int max_facets;         /* a frequency whose mesh would need more is refused (0: 40000) */
    int threads;            /* assembly threads within one solve (0: 1) */
    double h_coarse;        /* a body's coarsest element size (m; 0: its default, above) */
    const char *const *names; /* the sources' names in messages, one a source (NULL: "source N"); copied */
} fld_bem_opts;

/* A fixed closed mesh and its sources (fld_source: a group, uniform or nodal
 * velocities). NULL opts: the defaults. */
fld_model *fld_bem_new(const fld_mesh *mesh, const fld_source *src, int n, fld_medium med, const fld_bem_opts *o,
                       char *err, size_t errlen);

enum { FLD_BODY_BOX, FLD_BODY_CYLINDER, FLD_BODY_SPHERE };
typedef struct fld_body {
    int kind;
    double dim[3];          /* box: w, hgt, d; cylinder: r, l; sphere: R */
    const fld_patch *patch; /* box and cylinder: source i is patch i (per unit volume velocity) */
    int npatch;
    const fld_cap *cap;     /* sphere: caps about the z axis */
    int ncap;
    /* flat velocity fields laid on patches or caps (their group: the patch's
     * index + 1), sources after the patches or caps: shape 0's nb
     * components, then shape 1's, ... (copied by the model) */
    const fld_vshape *shape;
    int nshape;
} fld_body;

fld_model *fld_bem_body_new(const fld_body *b, fld_medium med, const fld_bem_opts *o, char *err, size_t errlen);
/* The mesh the model solves frequency f on (building it if needed); NULL
 * with a message if none is fine enough within max_facets. */
const fld_mesh *fld_bem_mesh(const fld_model *m, double f, char *err, size_t errlen);

#endif
