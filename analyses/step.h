/* .step, LTspice's syntax:
 *   .step param NAME list v1 v2 ...
 *   .step param NAME start stop incr          (linear)
 *   .step dec param NAME start stop N         (N points a decade)
 *   .step oct param NAME start stop N         (N points an octave)
 * Up to three lines, nested, the first outermost. NAME is a top-level
 * parameter (one that no .param defines is defined by the .step). The
 * values are expressions of the deck's parameters, evaluated once with the
 * command line's overrides; every variant is the deck with its stepped
 * parameters fixed, so a stepped run's rows equal separate runs with -D. */
#ifndef MS_STEP_H
#define MS_STEP_H
#include "../core/common.h"
#include "../core/design.h"
#include "../parser/card.h"

#define MS_STEP_MAXLINES 3
#define MS_VARIANT_MAXCOLS 16    /* a .doe's run number and up to 13 factors */

/* The variants of a design: the product of its .step lines' values, or
 * the runs of its .doe. */
typedef struct ms_variants {
    int n;                       /* variants (1 if nothing is stepped) */
    int nstep;                   /* stepped parameters: the output's first columns */
    const char *name[MS_VARIANT_MAXCOLS];
    int slot[MS_VARIANT_MAXCOLS];   /* -1: a column that is no parameter (a .doe's run number) */
    double *val;                 /* n x nstep, variant-major */
} ms_variants;

/* LTspice's rule for .step, .doe and .optimize: a name they vary that no
 * .param defines is defined by the line, at the top level, with its first
 * value (the item v); an ms_dot define, so that values read before the
 * line (an element's {rser} above .step param rser ...) see it. */
void ms_define_varied(ms_design *dsn, const nl_item *name, const nl_item *v);
/* The same for every NAME=VALUE key of card c but the options named in skip
 * (NULL-terminated; "sn." stands for every key that starts so). */
void ms_define_keys(ms_design *dsn, const nl_card *c, const char *const *skip);

/* Parameter `slot` is stepped. */
int ms_step_is_stepped(const ms_design *dsn, int slot);
/* The variants, the overrides base[nbase] applied to every one (and to the
 * evaluation of the step values). 0, or -1 after reporting. */
int ms_step_variants(const ms_design *dsn, const ms_override *base, int nbase, ms_variants *out, ms_common *cm);
void ms_variants_free(ms_variants *v);

#endif
