/* .target NAME file=FILE [mag=COL] | .target NAME {EXPR} | .target NAME VALUE:
 * a target curve for the DEV and DEVMAX measures (analyses/meas.c). A file
 * is a curve in the text form io/curve.h reads (Hz, then the level; a
 * .csv by its freq column and mag=, default the second column), between
 * its points a natural cubic spline of the level over ln f, no value
 * outside them; an expression (or a number) is evaluated at each
 * frequency with freq (or frequency) the frequency in Hz, beside the
 * deck's top-level parameters, so that a target's level or slope can be a
 * parameter that .step, -D or .optimize vary. */
#ifndef MS_TARGET_H
#define MS_TARGET_H
#include "../core/design.h"

/* The index of target NAME (lower case), or -1. */
int ms_target_find(const ms_design *dsn, const char *name);
const char *ms_target_name(const ms_design *dsn, int i);
/* Target i at the frequencies f[0..n-1] into out, with the variant's
 * evaluator ev (its parameters): 0, or -1 with *why (a frequency outside
 * its file, an expression without a value: reported through ev). */
int ms_target_eval(const ms_design *dsn, int i, ms_eval *ev, const double *f, int n, double *out, const char **why);
/* An expression of freq and the deck's parameters (a target's, a WEIGHT=)
 * at f: 0, or -1 (reported). */
int ms_freq_expr_eval(const ms_design *dsn, const ms_expr *e, ms_eval *ev, double f, double *out);
/* Every name of e is freq, frequency, pi or a top-level parameter: the number of errors reported. */
int ms_freq_expr_check(const ms_design *dsn, const ms_expr *e, ms_diag *dg);
/* A target's expression reads top-level parameter slot. */
int ms_target_reads(const ms_design *dsn, int slot);

#endif
