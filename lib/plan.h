/* A study's run specs, shared by the command and the library: every
 * variant of a deck (its .step or .doe values over the caller's
 * overrides), each with the label that names it in messages, and the
 * reference design's measures that ref() reads. */
#ifndef MS_PLAN_H
#define MS_PLAN_H
#include "../analyses/step.h"
#include "../core/batch.h"

typedef struct ms_plan {
    int n;
    ms_run *runs;
    ms_override *ovs;
    char **label;                /* NULL where nothing is stepped */
} ms_plan;

/* Every variant's run: the overrides base, then its stepped values
 * (columns that are no parameter, as a .doe's run number, skipped), and a
 * label naming it where there are variants. */
void ms_plan_make(ms_plan *p, const ms_variants *V, const ms_override *base, int nbase);
void ms_plan_free(ms_plan *p);

/* The reference design's measures (the deck's values with the overrides,
 * run once) into *ref (malloc'ed, NaN where one is not found) when the
 * deck's measures use ref(); *ref NULL otherwise. 0, or the batch's status. */
int ms_plan_ref(const ms_design *d, const ms_override *base, int nbase, double **ref, ms_common *cm);

#endif
