/* msspice plot --polar (app/polarmap.c). */
#ifndef MS_POLARMAP_H
#define MS_POLARMAP_H
#include <stdio.h>
#include "../core/status.h"
#include "../util/csv.h"

/* Table t stepped over its first column (the angle), freq its second,
 * variant v its rows first[v] .. first[v+1]-1: column col as a map into out
 * (.png or .svg); with script, the gnuplot commands there and the data
 * beside it (SCRIPT.polar.dat), nothing drawn. MS_OK, or the status after
 * reporting. */
ms_status ms_plot_polar(const ms_table *t, const int *first, int nvar, int col, const char *out, const char *title,
                  const char *script);

#endif
