/* The parsed deck: the netlist and its includes read once into cards,
 * grouped into subcircuit definitions (the top level is one, with no
 * ports). Immutable once loaded; elaboration (elab/) turns it into a design
 * as many times as it likes. */
#ifndef NL_DECK_H
#define NL_DECK_H
#include <stdint.h>
#include "card.h"

typedef struct nl_subckt {
    const char *name;          /* lower case; "" for the top level */
    ms_loc loc;
    nl_item **port;
    int nport;
    nl_item **pitem;           /* "params:" k=v items, as written */
    int npitem;
    ms_vec body;               /* nl_card *: elements, instances, .param, .func, dot commands */
    ms_vec subs;               /* nested definitions (nl_subckt *) */
    const struct nl_subckt *parent;
} nl_subckt;

/* A dot command and the definition it was written in (&top at top level). */
typedef struct nl_dotref { const nl_card *c; const nl_subckt *in; } nl_dotref;

typedef struct nl_deck {
    ms_arena *arena;           /* the cards and the definitions (NULL once released) */
    ms_arena *keep;            /* what a design keeps: expressions, assignments, file names, the title */
    const char *title;
    const ms_srcfile *topfile;
    nl_subckt top;
    ms_vec dots;               /* nl_dotref *: every dot command, in reading order */
    uint64_t digest;           /* of every file's text, in reading order: identifies a deck in run specs */
    int nmissing;              /* included files that could not be read */
    int nunread;               /* files, the deck's own or included, that could not be read */
} nl_deck;

/* Reads the deck at path with its includes. Errors are reported through d;
 * the deck is returned even then (so that elaboration can report more), and
 * the caller tests d->nerr. */
nl_deck *nl_deck_load(const char *path, ms_diag *dg);
/* Same, from a string (unit tests); name is used in diagnostics. */
nl_deck *nl_deck_load_string(const char *name, const char *text, ms_diag *dg);
void nl_deck_free(nl_deck **k);
/* Frees the cards once the design is made (it keeps only what `keep`
 * holds): a large deck's lines need not stay in memory while it runs. */
void nl_deck_release_cards(nl_deck *k);

/* The definition `name` visible from scope (scope, then its parents), or NULL. */
const nl_subckt *nl_find_subckt(const nl_subckt *scope, const char *name);

#endif
