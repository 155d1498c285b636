/* A study's run specs: every variant of a deck (its .step or .doe values
 * over the caller's overrides), each with the label that names it in
 * messages. */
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

#endif
