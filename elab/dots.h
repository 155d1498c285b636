/* The dot-command registry (its entries are in analyses/). */
#ifndef MS_DOTS_H
#define MS_DOTS_H
#include "../analyses/dots.h"

/* Reads the dot cards of a phase: at phase BEFORE_ELEMENTS, first every
 * card's registry check (the unknown, the unsupported and those out of
 * place are reported, in the order written); then each entry of the phase,
 * by its order, as written; then the phase's finish checks. Cards inside
 * .if blocks are read when active(ctx, card) says so. */
void ms_dots_read(const nl_deck *k, ms_design *dsn, int phase, ms_diag *dg, int (*active)(void *, const nl_card *),
                  void *ctx);

#endif
