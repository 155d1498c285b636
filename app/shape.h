/* A picture of a displacement field of an FEA model (msspice modes --png,
 * --ods): the top view coloured by the normal displacement and the section
 * through the middle, drawn by gnuplot into a PNG. */
#ifndef MS_APP_SHAPE_H
#define MS_APP_SHAPE_H
#include "../fea/model.h"

/* u: 3 nn nodal displacements; title: the picture's. 0, or 1 after
 * reporting (gnuplot missing or failed, a file not written). */
int ms_shape_png(const fea_model *fm, const double *u, const char *path, const char *title);

#endif
