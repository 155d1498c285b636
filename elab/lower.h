/* Controlled sources in POLY, VALUE and B-source forms, written as the
 * primitive E, F, G, H elements of their linear terms (elab/lower.c). */
#ifndef MS_LOWER_H
#define MS_LOWER_H
#include "../parser/card.h"

/* A primitive card and its element type (a B source's links keep the B
 * name, so the type cannot follow from the letter). */
typedef struct ms_lowered { nl_card *card; const struct ms_elem_type *type; } ms_lowered;

/* 0: c is not one of these forms; 1: *out holds *nout primitive cards
 * (allocated in a, which must outlive the design's expressions); -1: an
 * error was reported. nonzero(ctx, item) says whether a POLY coefficient
 * that would multiply a nonlinear term is nonzero (1, 0, or -1 reported). */
int ms_lower_source(const nl_card *c, ms_arena *a, ms_diag *dg, int (*nonzero)(void *, const nl_item *), void *ctx,
                    ms_lowered ***out, int *nout);

#endif
