/* msspice plot of a pareto search's history (msspice run --opt FILE of an
 * .optimize pareto deck; app/frontplot.c). */
#ifndef MS_FRONTPLOT_H
#define MS_FRONTPLOT_H
#include "../core/status.h"

/* Whether path is such a history: its header starts eval,kind and ends rank. */
int ms_is_front_file(const char *path);

/* Every feasible evaluation and (over them) the front, rank 1, in the
 * objectives cols (ncols names; none: the two columns before the
 * constraints), a scatter for two, every pair in panels for more; into out
 * (.png or .svg), or with script the gnuplot commands there and the data
 * beside it (SCRIPT.front.dat), nothing drawn. MS_OK, or the status after reporting. */
ms_status ms_plot_front(const char *path, const char *const *cols, int ncols, const char *out, const char *title,
                  const char *script);

#endif
