/* .meas ac: measurements of a solved sweep (ngspice's syntax and meaning),
 * one value a measure a variant. */
#ifndef MS_MEAS_H
#define MS_MEAS_H
#include "../core/solve.h"
#include "../util/ptable.h"

int ms_meas_count(const ms_design *dsn);
/* A measure's expression reads top-level parameter `slot`. */
int ms_meas_reads(const ms_design *dsn, int slot);
const char *ms_meas_name(const ms_design *dsn, int i);
/* The measures of one solved variant into out[] (ok[i] = 0: not found, a
 * warning naming the measure and the variant was given; out[i] is NaN). */
void ms_meas_eval(const ms_design *dsn, const ms_values *v, const ms_result *r, double *out, unsigned char *ok,
                  const char *label, const double *ref, ms_diag *dg);
/* Expression e of the variant's parameters and of its measures as
 * ms_meas_eval gave them (out, ok): 0, or -1 (a measure it reads has no
 * value, or an error was reported). */
int ms_meas_expr(const ms_design *dsn, const ms_values *v, const double *out, const unsigned char *ok, const double *ref,
                 const ms_expr *e, double *val, ms_diag *dg);
/* ref(NAME) in a measure's expressions is measure NAME of the reference
 * design (the deck's own values, run once: ref[i], NaN if it was not
 * found; ref NULL in that run itself). The deck's measures use ref(). */
int ms_meas_uses_ref(const ms_design *dsn);
/* A measure NAME = e (PARAM=) made by another dot command (.optimize's
 * objective and constraints): its index, or -1 after reporting. */
int ms_meas_add_param(ms_design *dsn, const char *name, const ms_expr *e, ms_loc loc, ms_diag *dg);

/* The options of a .meas line (FROM=, AT=, RISE=, ...), for msspice elements. */
extern const ms_ptable ms_meas_args[];

#endif
