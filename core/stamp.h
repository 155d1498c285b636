/* Matrix pattern and per-thread value arrays. Setup reserves (row, col)
 * slots once; the per-frequency load only adds into reserved slots. */
#ifndef MS_STAMP_H
#define MS_STAMP_H
#include <assert.h>
#include <complex.h>

typedef struct ms_pattern {
    int n;                       /* unknowns */
    int nres, capres;            /* reservations */
    int *rrow, *rcol;
    int nnz;
    int *Ap, *Ai;                /* CSC, size n+1 / nnz */
    int *Rp, *Rj, *Rq;           /* by rows: row i's entries, columns ascending, at Rp[i] .. Rp[i+1]-1,
                                  * each its column Rj and its index Rq into Ax */
    int *pos;                    /* reservation -> index into Ax */
} ms_pattern;

struct ms_stamp {
    ms_pattern *pat;
    double complex *Ax;          /* size nnz */
    double complex *b;           /* right-hand side, size n */
    struct ms_stamp *scratch;    /* a stamp of the same pattern to load into (el_dload_closed), or NULL */
};
typedef struct ms_stamp ms_stamp;

void ms_pattern_init(ms_pattern *p, int n);
void ms_pattern_free(ms_pattern *p);
/* Builds the CSC structure from the reservations; the diagonal is always
 * present so that KLU's ordering sees every unknown. */
void ms_pattern_finish(ms_pattern *p);

/* Reserve slot (row, col); negative row or col (ground) gives slot -1. */
int  ms_stamp_reserve(ms_stamp *s, int row, int col);
/* Four slots of an admittance between unknowns a and b: aa ab ba bb. */
void ms_stamp_reserve4(ms_stamp *s, int a, int b, int *slots);
void ms_stamp_y4(ms_stamp *s, const int *slots, double complex y);
/* Four slots of a transadmittance: rows a,b, columns c,d (aa' ad' ba' bd'). */
void ms_stamp_reserve_cross(ms_stamp *s, int a, int b, int c, int d, int *slots);
static inline void ms_stamp_add(ms_stamp *s, int slot, double complex v)
{
    assert(slot < 0 || (slot < s->pat->nres && s->Ax));   /* a slot this pattern reserved, after ms_stamp_alloc */
    if (slot >= 0) s->Ax[s->pat->pos[slot]] += v;
}
static inline void ms_stamp_rhs(ms_stamp *s, int row, double complex v)
{
    assert(row < 0 || (row < s->pat->n && s->b));
    if (row >= 0) s->b[row] += v;
}

void ms_stamp_alloc(ms_stamp *s, ms_pattern *p);
void ms_stamp_release(ms_stamp *s);
void ms_stamp_clear(ms_stamp *s);

#endif
