/* The frequency sweep of .ac: dec, oct, lin or list, with ngspice's point
 * counts. The design keeps the bounds as expressions; each variant's are
 * evaluated and turned into frequencies here. */
#ifndef MS_SWEEP_H
#define MS_SWEEP_H
#include "../util/expr.h"

enum { MS_SW_DEC, MS_SW_OCT, MS_SW_LIN, MS_SW_LIST };

typedef struct ms_sweepspec {
    int given;
    int kind;                    /* MS_SW_* */
    int nv;                      /* values after the kind */
    const ms_expr **v;
    const ms_scope *scope;
    ms_loc loc;                  /* of the .ac card */
    ms_loc *vloc;                /* of each value */
} ms_sweepspec;

/* Frequencies from the evaluated values v[nv]. Returns the point count (f
 * malloc'ed), or -1 after reporting the error at the card's locations. */
int ms_sweep_points(const ms_sweepspec *sp, const double *v, double **f, ms_diag *dg);

#endif
