/* Assembly of the shell mesh into sparse K and M over the free DOFs
 * (constraints by elimination), the drive force vector and the radiating
 * surface's averaging vector. */
#ifndef FEA_ASSEMBLE_H
#define FEA_ASSEMBLE_H
#include <cholmod.h>
#include "../util/numlib.h"
#include "mesh.h"
#include "shell.h"

typedef struct fea_system {
    int nn, n;                 /* nodes; free DOFs */
    int *map;                  /* 6 nn: global DOF -> free index, -1 fixed */
    cholmod_sparse *K, *M;     /* symmetric, upper triangle stored (stype 1) */
    /* A viscoelastic film (materials with .visco): its elements' share of K,
     * when other elements are elastic (K = K_e + Kv, and Kv scales with the
     * law's kappa(f)); NULL when none or all are (visco_all: K itself scales) */
    cholmod_sparse *Kv;
    int visco_all;
    double *f;                 /* drive force (free DOFs), total force along z = F */
    double *r;                 /* u_mean = r . u: area-weighted mean normal displacement of the radiating set */
    double F;                  /* total drive force, N */
    double area;               /* radiating area, m^2 */
    double mass;               /* total structural mass, kg */
    int nwarp;                 /* elements warped more than 5 % */
    cholmod_factor *Ls;        /* factor of K - sigma M, kept by fea_eigen for reuse */
    double sigma;
    int lanczos;               /* modes by ARPACK's single-vector Lanczos, not the block solver (eigen=lanczos) */
    int serial;                /* MSSPICE_FEA_SERIAL: one thing at a time (the mode count, then the factor, one-thread solves) */
    double lambda_min;         /* the lowest eigenvalue fea_eigen found on Ls (0: none) */
    cholmod_common *cm;
} fea_system;

/* Constraint: the DOF digits 1-6 of every node of a set. */
typedef struct fea_fix { const fea_set *set; unsigned dofs; } fea_fix;

/* Returns 0, or a negative code with *bad = the offending element:
 * -1 degenerate, -2 inverted. mat[reg] for each region. */
/* Sum of the shell areas of an element set (the radiating area). */
double fea_set_area(const fea_mesh *m, const fea_set *set);
int fea_assemble(const fea_mesh *m, const fea_material *mat, int nmat, const fea_fix *fix, int nfix,
                 const fea_set *drive, double force, const fea_set *radiate, cholmod_common *cm, fea_system *s,
                 int *bad);
void fea_system_free(fea_system *s);
/* K + beta M, upper triangle (stype 1), sorted: entry by entry, a + beta b,
 * where K and M share their pattern (as fea_assemble makes them: the sums
 * cholmod_add forms, without its scatter), else by cholmod_add. NULL if
 * out of memory. */
cholmod_sparse *fea_k_plus_m(const fea_system *s, double beta);
/* s->f: the drive's force F along +z over the set (NULL: none), its share
 * round the set's centroid times 1 + asym cos(phi - angle) (angle in
 * radians; asym 0: even; the total stays F). */
void fea_drive_vector(const fea_mesh *m, const fea_set *drive, double force, double asym, double angle, fea_system *s);
/* y = A x for a stype-1 (upper) symmetric matrix. */
void fea_symv(const cholmod_sparse *A, const double *x, double *y);

#endif
