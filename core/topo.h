/* The topology of a design: the check that no node floats and no loop of
 * voltage sources or cut-set of current sources leaves the matrix
 * singular, the branch unknowns, the reserved matrix slots of every element,
 * the sparsity pattern and KLU's symbolic analysis of it. Values play no
 * part, so one topology serves every variant of a design. */
#ifndef MS_TOPO_H
#define MS_TOPO_H
#include <klu.h>
#include "../util/xalloc.h"
#include "design.h"

typedef struct ms_topo {
    int n;                       /* unknowns: nodes but ground, then branches */
    int nbranch;
    ms_pattern pat;
    klu_symbolic *sym;
    klu_common kc;               /* the one the analysis used */
    int mumps;                   /* the points go to MUMPS (core/solve_mumps.h), not KLU */
    int dense;                   /* the refactorizations dense in KLU's pivot order (core/dense.h): up to
                                  * MS_DENSE_MAX unknowns, unless .options acsolver=klu asks for KLU's */
    int *br, *slot;              /* storage that the elements' br and slot point into */
    int *broff, *slotoff;        /* per element */
} ms_topo;

/* Checks, numbers, reserves and analyses. NULL after reporting errors. */
ms_topo *ms_topo_build(const ms_design *dsn, ms_common *cm);
/* Points the variant's elements at the topology's branches and slots. */
void ms_topo_attach(const ms_topo *t, ms_values *v);
void ms_topo_free(ms_topo **t);

/* After a KLU call: out of memory (or a size past its integers) ends the run
 * as any allocation does; other statuses are the caller's to read. */
static inline void ms_klu_check(const klu_common *kc)
{
    if (kc->status == KLU_OUT_OF_MEMORY || kc->status == KLU_TOO_LARGE) ms_oom();
}

#endif
