/* msspice run --impulse FILE: the impulse and step responses of every
 * printed quantity with a complex value (util/impulse.h: the grid, the
 * window, the transform), one block of rows a variant as the sweep's CSV. */
#ifndef MS_APP_IMPULSE_H
#define MS_APP_IMPULSE_H
#include "../analyses/step.h"
#include "../core/batch.h"

/* The variants runs[0..n-1] (the rows V's first + i), written to path.
 * MS_OK, or the status after reporting. */
ms_status ms_write_impulse(const ms_design *dsn, const ms_run *runs, int n, const ms_variants *V, int first, const char *path,
                     int digits, ms_common *cm);

#endif
