/* One parameter table for every named value msspice reads: an element's
 * parameters (core/el.h binds them to an element by id and position), the
 * keys of a .model card (shell63, enclosure, R/C/L), .options, the
 * arguments of quantities and the command-line options. An entry gives the
 * name, its kind, SI unit, plausible range, allowed words and help; the
 * functions below are the one validator and the one did-you-mean, and
 * `msspice elements` prints the tables from here (the manual's tables). */
#ifndef MS_PTABLE_H
#define MS_PTABLE_H
#include <stddef.h>
#include "diag.h"

/* REAL: a number (an expression, evaluated per variant); INT: a whole
 * number; ELEM: the name of another element; WORD: a keyword (one of words
 * where the entry lists them); MODEL: the name of a .model card; FILE: a
 * file name, a word or a "quoted string", kept as written and read beside
 * the file of the card; EXPR: an expression kept as written; FLAG: a
 * command-line switch, no value. */
typedef enum { MS_P_REAL, MS_P_ELEM, MS_P_WORD, MS_P_MODEL, MS_P_FILE, MS_P_INT, MS_P_EXPR, MS_P_FLAG } ms_ptype;
enum {
    MS_PF_REQ  = 1u << 0,   /* must be given */
    MS_PF_GT0  = 1u << 1,   /* > 0 */
    MS_PF_GE0  = 1u << 2,   /* >= 0 */
    MS_PF_NZ   = 1u << 3,   /* != 0 */
    MS_PF_ARGS = 1u << 4,   /* keyword followed by up to nvals values: "ac 1 30" */
    MS_PF_IGNORED = 1u << 5, /* accepted for SPICE compatibility, no effect in AC */
    MS_PF_WARN = 1u << 6,   /* IGNORED, with a warning (it would matter in another analysis) */
    MS_PF_GLOB = 1u << 7,   /* MS_P_FILE: a pattern naming many files (glob(7)), all of them data of the deck */
    MS_PF_ABOVE = 1u << 8,  /* > above */
    MS_PF_PATTERN = 1u << 9, /* a family of names ("tK": t1 .. t8): listed, never suggested */
    MS_PF_UNLISTED = 1u << 10, /* read, suggested, not a row of `msspice elements` */
    MS_PF_FINITE = 1u << 11  /* a value that is not finite breaks its bound rule (GT0, GE0, ABOVE) */
};

typedef struct ms_ptable {
    const char *name;       /* lower case (command-line options as written: "--format") */
    int id;                 /* the reader's slot: an element's index into ms_elem.p (ARGS: id .. id+nvals-1) */
    ms_ptype type;
    const char *unit;       /* SI unit, "" for none */
    const char *help;
    int pos;                /* an element's: position among the values after the nodes, -1: keyword only */
    unsigned flags;
    int nvals;              /* MS_PF_ARGS */
    /* an element's MS_P_ELEM: the type the named element must have, and
     * what to call it; MS_P_MODEL: the type of the .model card */
    const struct ms_elem_type *ref_type;
    const char *ref_what;
    const struct ms_model_type *model_type;
    /* MS_P_REAL: the plausible range of |value| (both 0: none); outside
     * it, a warning that names the likely intended value */
    double lo, hi;
    const char *const *words;   /* MS_P_WORD: the allowed words, NULL-terminated (NULL: any) */
    double above;               /* MS_PF_ABOVE */
    double typ;                 /* a typical value, for the suggestion of a slipped suffix (0: none) */
} ms_ptable;

/* The entry of that name (exact, case-sensitive: names are lower case)
 * in a table ended by a NULL name; NULL if none. */
const ms_ptable *ms_ptable_find(const ms_ptable *t, const char *name);
/* The name nearest to name among the tables' entries (util/strdist.h's
 * rule; patterns left out), NULL if none: the one did-you-mean. */
const char *ms_ptable_nearest(const ms_ptable *const *tabs, int ntab, const char *name);
/* ": did you mean 'NAME'?" for the name nearest to name in the tables
 * (ms_ptable_nearest), "" if none; into buf. */
const char *ms_ptable_hint(const ms_ptable *const *tabs, int ntab, const char *name, char *buf, size_t n);
/* The entries' names, ", "-joined into buf (patterns included). */
void ms_ptable_list(const ms_ptable *t, char *buf, size_t n);

/* The index of text among p's allowed words (case-insensitive), -1 if none. */
int ms_ptable_word_index(const ms_ptable *p, const char *text);
/* The allowed word nearest to text, NULL if none. */
const char *ms_ptable_word_near(const ms_ptable *p, const char *text);
/* text as one of p's words: its index, or -1 after reporting at loc
 * "unknown NAME 'text' (w1, w2, ...ALSO)" and a did-you-mean. */
int ms_ptable_word(ms_diag *dg, const ms_loc *loc, const ms_ptable *p, const char *text, const char *also);

/* What a value of p must be and is not: the rules of its flags and kind. */
typedef enum { MS_PR_OK, MS_PR_FINITE, MS_PR_GT0, MS_PR_GE0, MS_PR_NZ, MS_PR_ABOVE, MS_PR_INT } ms_prule;
ms_prule ms_ptable_rule(const ms_ptable *p, double v);
/* The broken rule in words, "positive", "0 or more", "larger than 1", into buf. */
const char *ms_ptable_rule_text(const ms_ptable *p, ms_prule r, char *buf, size_t n);

/* One row of `msspice elements` (owner, name, unit, plausible range, help). */
void ms_ptable_row(const char *owner, const ms_ptable *p);
/* Every row of t: numbers only (numeric), or numbers and words. */
void ms_ptable_rows(const char *owner, const ms_ptable *t, int numeric);

#endif
