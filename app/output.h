/* The writers of `msspice run`: the CSV contract (a header, the stepped
 * parameters first, then freq and the printed columns; fixed significant
 * digits; no dates or paths) and ngspice's ASCII raw file, one plot a
 * variant. */
#ifndef MS_OUTPUT_H
#define MS_OUTPUT_H
#include <stdio.h>
#include "../analyses/step.h"
#include "../core/solve.h"

#include "../util/csv.h"

void ms_format_csv_header(ms_buf *b, const ms_design *dsn, const ms_variants *V);
/* The rows of variant i (thread safe). */
void ms_format_csv_rows(ms_buf *b, const ms_design *dsn, const ms_variants *V, int i, const ms_values *v,
                        const ms_result *r, int digits);
/* One plot of every node voltage and branch current (r->x); label names the
 * variant in the plot's title (NULL: none). */
void ms_write_raw(FILE *f, const ms_design *dsn, const ms_values *v, const ms_result *r, const char *label);

/* --format frd | zma: the variant's printed pressure (spl(...), as SPL
 * and phase) or impedance (z of a source) as a curve file (io/curvefile.h)
 * at path (standard output for NULL or "-"); several pressures at
 * different angles go to one file each, the '*' of path replaced by each
 * one's angle. MS_OK, or the status after reporting. */
ms_status ms_write_curves(const ms_design *dsn, const ms_values *v, const ms_result *r, int zma, const char *path, int digits,
                    ms_diag *dg);

#endif
