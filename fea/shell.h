/* The flat shell element (SHELL63 kind): 4 nodes (or 3), 6 DOF a node
 * (Ux Uy Uz ROTx ROTy ROTz) in the global frame.
 *  membrane: bilinear quad with Wilson-Taylor incompatible modes (QM6),
 *            constant-strain triangle;
 *  bending:  Kirchhoff, discrete-Kirchhoff triangles (DKT); a quad takes the
 *            average of its two diagonal splits, four overlaid triangles as
 *            ANSYS does;
 *  drilling: ROTz tied to the membrane rotation by a penalty 1e-4 G t A;
 *  mass:     consistent, translations with the membrane shape functions,
 *            rotary inertia rho t^3/12 on ROTx, ROTy, none on the drilling ROTz.
 * Each element works in its own frame: e3 along the cross product of the
 * diagonals (quad) or of two sides (triangle), e1 along side 1-2. */
#ifndef FEA_SHELL_H
#define FEA_SHELL_H

/* A ply of a laminate: thickness, the moduli along its axes 1 and 2, the
 * in-plane Poisson's ratio nu12 (nu21 = nu12 E2/E1), the shear modulus G12,
 * the density and the angle of its axis 1 from the material's reference
 * axis, degrees. An isotropic ply has e1 = e2, g12 = e1 / (2 (1 + nu12)). */
typedef struct fea_layer { double t, e1, e2, nu12, g12, rho, theta; } fea_layer;

enum { FEA_AXES_X, FEA_AXES_RADIAL };
#define FEA_MAX_LAYERS 8

/* A shell's material: an isotropic sheet (E, nu, rho, t), an orthotropic
 * sheet (ortho: E along the reference axis, ey across it, nu = nu_xy, gxy,
 * its axis 1 at theta degrees from the reference), or a laminate of nlayer
 * plies from the bottom (-z, against the element's normal) to the top.
 * axes: the reference axis 1 on each element, the global x axis projected
 * onto it (FEA_AXES_X) or the radial direction from the z axis. */
typedef struct fea_material {
    double E, nu, rho, t;
    int ortho;
    double ey, gxy, theta;
    int nlayer;
    fea_layer layer[FEA_MAX_LAYERS];
    int axes;
    int visco;               /* its modulus follows the model's viscoelastic law (fea/material.h) */
} fea_material;

/* Classical laminate theory (Reddy, Mechanics of Laminated Composite Plates
 * and Shells, 2004, sec. 3.3): the resultants of the reference (mid-)
 * surface's strains e0 and curvatures k, [N; M] = [A B; B D] [e0; k], in the
 * element's frame (engineering shear strain, Voigt order xx yy xy), and the
 * inertias I0, I1, I2 (int rho z^k dz). */
typedef struct fea_section { double A[3][3], B[3][3], D[3][3]; double I0, I1, I2, t; } fea_section;

/* The section of m with its reference axis at angle psi (radians) from the
 * element's axis e1, about e3. */
void fea_section_of(const fea_material *m, double psi, fea_section *s);
/* The plies m is made of (an isotropic or orthotropic sheet: one); returns
 * their count. */
int fea_material_plies(const fea_material *m, fea_layer *out);
/* The smallest bending stiffness over the in-plane directions (N m) and the
 * mass per area (kg/m^2): the shortest bending wave of the sheet. */
void fea_material_bending(const fea_material *m, double *dmin, double *mu);

typedef struct fea_frame {
    double e[3][3];         /* rows e1, e2, e3 */
    double c[3];            /* centroid */
    double xl[4][2];        /* local in-plane coordinates */
    double area;
    double warp;            /* largest out-of-plane offset over sqrt(area) */
} fea_frame;

/* 0 ok, -1 degenerate (zero area or collinear nodes), -2 inverted (negative
 * Jacobian inside a quad). nn = 3 or 4. */
int fea_shell_frame(const double (*x)[3], int nn, fea_frame *f);
/* Global stiffness and mass, (6 nn)^2, row-major. */
int fea_shell_matrices(const double (*x)[3], int nn, const fea_material *m, double *K, double *M);
/* The angle of the material's reference axis from the frame's e1 (radians). */
double fea_material_angle(const fea_material *m, const fea_frame *f);
/* Each node's share of the element's area, w[i] = int N_i dA (they sum to
 * the area): 0, or -1 for a degenerate element (w all 0). */
int fea_shell_weights(const double (*x)[3], int nn, double *w);
/* Consistent nodal forces of a uniform pressure p on the element, along +e3
 * (global, 6 nn). */
void fea_shell_pressure(const double (*x)[3], int nn, double p, double *f);

#endif
