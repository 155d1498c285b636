/* What the grammar produces: one card per logical netlist line, in order.
 * Element lines and dot commands are kept as item lists (a new element type
 * or dot command never changes the grammar); .param and .func lines are
 * parsed in full, and expressions in {..} or '..' everywhere. */
#ifndef NL_CARD_H
#define NL_CARD_H
#include "../util/expr.h"

typedef enum { NL_I_WORD, NL_I_STRING, NL_I_EQ, NL_I_LPAREN, NL_I_RPAREN, NL_I_COMMA, NL_I_EXPR } nl_ikind;

typedef struct nl_item {
    nl_ikind k;
    const char *text;       /* as written (WORD, STRING without quotes) */
    const ms_expr *expr;    /* NL_I_EXPR: {..} or '..' */
    ms_loc loc;
} nl_item;

/* The structural cards; every other dot command is NL_C_DOT, read through
 * the dot-command registry (elab/dots.c). */
typedef enum {
    NL_C_ELEM, NL_C_PARAM, NL_C_FUNC, NL_C_SUBCKT, NL_C_ENDS, NL_C_INCLUDE, NL_C_LIB,
    NL_C_ENDL, NL_C_END, NL_C_DOT, NL_C_IF, NL_C_ELSEIF, NL_C_ELSE, NL_C_ENDIF
} nl_ckind;

/* A .if / .elseif / .else / .endif block: its conditions in order (NULL
 * for .else); a card inside belongs to one branch of its innermost block. */
typedef struct nl_ifblock {
    ms_loc loc;
    const struct nl_ifblock *parent;
    int parent_branch;
    ms_vec cond;            /* const ms_expr *, one per branch */
    ms_vec condloc;         /* ms_loc * */
    int has_else;
} nl_ifblock;

typedef struct nl_assign {   /* name=expr, or name(a,b)=expr in .param / .func */
    const char *name;       /* lower case */
    const ms_expr *e;
    int nargs;              /* -1: parameter, >= 0: function */
    const char **argn;
    ms_loc loc;
} nl_assign;

typedef struct nl_card {
    nl_ckind k;
    ms_loc loc;             /* first token */
    const char *dot;        /* dot command as written, e.g. ".tran" */
    nl_item **it;           /* items after the command (for elements: all, name first) */
    int nit;
    nl_assign **as;         /* .param / .func */
    int nas;
    const ms_expr *cond;    /* .if / .elseif */
    const nl_ifblock *ifb;  /* the innermost .if block around the card (NULL: none) */
    int ifbranch;           /* its branch the card is in */
    struct nl_card *next;
} nl_card;

typedef struct nl_parse {
    ms_arena *arena;        /* cards and items */
    ms_arena *keep;         /* expressions and the .param/.func assignments, which a design keeps (NULL: arena) */
    ms_diag *diag;
    const ms_srcfile *file;
    int mode;               /* NL_MODE_* */
    nl_card *head, **tail;
    const char *title;      /* top deck: first line */
    const ms_expr *expr;    /* NL_MODE_EXPR: the result */
    int line0, col0;        /* location of the first character (0: 1) */
} nl_parse;

enum { NL_MODE_TOP, NL_MODE_INCLUDE, NL_MODE_EXPR };

/* Parse a buffer (need not be NUL-terminated). Cards are appended to p->head.
 * Returns the number of errors reported. */
int nl_parse_buffer(nl_parse *p, const char *buf, size_t len);

/* Parse a bare expression such as "2*rval+1" given as an item's text; loc is
 * the location of the text's first character. NULL after reporting errors. */
const ms_expr *nl_parse_expr_string(ms_arena *a, ms_diag *dg, const char *s, ms_loc loc);

/* ---- reading items (the helpers every card reader shares) ---- */

/* The item as written, "{...}" for an expression. */
const char *nl_item_text(const nl_item *it);
static inline int nl_is_word(const nl_item *it) { return it->k == NL_I_WORD; }
static inline int nl_is_value(const nl_item *it) { return it->k == NL_I_WORD || it->k == NL_I_EXPR; }
/* Item i is a word followed by '='. */
int nl_is_key(const nl_card *c, int i);
/* An item as an expression: {..}, '..', a number (warning on the SPICE
 * suffix traps) or a bare expression. NULL after reporting an error. */
const ms_expr *nl_item_expr(const nl_item *it, ms_arena *a, ms_diag *dg);
/* The value at item *pi as an expression, a bare one possibly split into
 * items by the scanner (1/sqrt(2): the items that touch, or that an
 * operator joins, up to an '='); *pi moves past it. NULL after reporting. */
const ms_expr *nl_items_expr(const nl_card *c, int *pi, ms_arena *a, ms_diag *dg);

#endif
