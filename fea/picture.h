/* Pictures and VTK files of displacement fields on a model's mesh: its
 * modes, or its operating deflection shapes (the response at a frequency). */
#ifndef FEA_PICTURE_H
#define FEA_PICTURE_H
#include <complex.h>
#include <stdio.h>
#include "model.h"

/* A free-DOF vector as nodal displacements u (3 nn; fixed DOFs 0). */
void fea_field_of(const fea_system *s, const double *x, double *u);
/* The same of a complex response, at its peak: turned so that its largest
 * DOF is real, the real part. */
void fea_field_of_complex(const fea_system *s, const double complex *x, double *u);
/* gnuplot's data of one field: the top view (each element a pm3d patch,
 * x y z in mm and the normal displacement over its largest |u|) and the
 * section through the mesh's middle in y (segments x z in mm: index 0 as
 * meshed, index 1 deformed). Returns the scale the deformation is drawn at. */
double fea_picture_data(const fea_mesh *m, const double *u, FILE *top, FILE *sec);
/* A VTK file (.vtu) of the mesh with nodal 3-vector fields u[k] named
 * names[k]. 0 or -1. */
int fea_write_vtu_fields(const fea_model *fm, const char *path, int nfield, const double *const *u,
                         const char *const *names);

#endif
