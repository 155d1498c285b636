/* Elaboration: a parsed deck into a design. Subcircuit instances are
 * expanded, every element card is bound to its type's parameter table with
 * each value kept as an expression in its scope, references between
 * elements and to .model cards are resolved, and the dot commands are read
 * through their registry (elab/dots.c). The only module that sees the
 * parser, the core and the registries together. */
#ifndef MS_ELAB_H
#define MS_ELAB_H
#include "../core/common.h"
#include "../core/design.h"
#include "../parser/deck.h"

enum { MS_ELAB_NO_ANALYSIS = 1 };   /* reports on elements only (ts, modes): .ac not required */

/* The design of the deck. Every error is reported through d, the deck's
 * own values checked as each piece is bound, in reading order; the design
 * is returned even then, and the caller tests d->nerr (the last checks, a
 * deck without elements or without .ac, are made only when d has no
 * errors). The deck must outlive the design (its expressions are the
 * deck's). */
/* The settings it reads: cm->max_expanded, the most elements and
 * subcircuit instances the deck may expand to (a deck above it is an error
 * before any expansion); cm NULL: the defaults. */
ms_design *ms_elab(const nl_deck *k, int flags, const ms_common *cm, ms_diag *dg);

#endif
