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

typedef struct fea_material { double E, nu, rho, t; } fea_material;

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
/* Each node's share of the element's area, w[i] = int N_i dA (they sum to
 * the area): 0, or -1 for a degenerate element (w all 0). */
int fea_shell_weights(const double (*x)[3], int nn, double *w);
/* Consistent nodal forces of a uniform pressure p on the element, along +e3
 * (global, 6 nn). */
void fea_shell_pressure(const double (*x)[3], int nn, double p, double *f);

#endif
