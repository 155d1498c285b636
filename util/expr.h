/* Parameter expressions: the syntax tree, scopes (.param, subcircuit
 * parameters, .func) and their evaluation.
 *
 * Scopes are built once, when a design is elaborated, and do not change
 * after. Every parameter of every scope has a slot number in the scopes'
 * common table (ms_params); one evaluation keeps the values and states of
 * all slots in arrays of its own (ms_eval). So a design is evaluated many
 * times, with different overrides, side by side in threads, without copying
 * or touching the scopes. Evaluation is lazy (a parameter is computed when
 * first used), detects cycles, and reports each failure once per evaluation. */
#ifndef MS_EXPR_H
#define MS_EXPR_H
#include "arena.h"
#include "diag.h"

typedef enum { ME_NUM, ME_VAR, ME_NEG, ME_NOT, ME_BIN, ME_CALL, ME_COND } ms_ekind;

/* Binary operators. */
enum { MB_ADD, MB_SUB, MB_MUL, MB_DIV, MB_POW, MB_LT, MB_GT, MB_LE, MB_GE, MB_EQ, MB_NE, MB_AND, MB_OR };

typedef struct ms_expr {
    ms_ekind k;
    int op;                      /* MB_* for ME_BIN */
    double num;                  /* ME_NUM */
    const char *text;            /* ME_NUM: as written ("8L", "15g", "0.2"; NULL where made, not read) */
    const char *name;            /* ME_VAR, ME_CALL (lower case) */
    const struct ms_expr *a, *b, *c;
    const struct ms_expr **args; /* ME_CALL */
    int nargs;
    ms_loc loc;
} ms_expr;

ms_expr *ms_expr_num(ms_arena *a, double v, ms_loc loc);
ms_expr *ms_expr_var(ms_arena *a, const char *name, ms_loc loc);
ms_expr *ms_expr_un(ms_arena *a, ms_ekind k, const ms_expr *x, ms_loc loc);
ms_expr *ms_expr_bin(ms_arena *a, int op, const ms_expr *x, const ms_expr *y, ms_loc loc);
ms_expr *ms_expr_cond(ms_arena *a, const ms_expr *c, const ms_expr *x, const ms_expr *y, ms_loc loc);
ms_expr *ms_expr_call(ms_arena *a, const char *name, ms_vec *args, ms_loc loc);

/* The expression as text (fully parenthesised where it matters), for messages. */
const char *ms_expr_format(ms_arena *a, const ms_expr *e);

/* Calls visit(var, ctx) for every variable node of the expression (those in
 * function arguments included). */
void ms_expr_vars(const ms_expr *e, void (*visit)(const ms_expr *var, void *ctx), void *ctx);

typedef struct ms_params ms_params;   /* the slot table that all scopes share */
typedef struct ms_scope ms_scope;

ms_params *ms_params_new(ms_arena *a);
int ms_params_count(const ms_params *P);
const char *ms_params_name(const ms_params *P, int slot);
/* The expression that defines slot, and the scope it is evaluated in. */
const ms_expr *ms_params_expr(const ms_params *P, int slot, const ms_scope **in);
ms_loc ms_params_loc(const ms_params *P, int slot);

ms_scope *ms_scope_new(ms_params *P, const ms_scope *parent);
/* Defines a parameter, evaluated lazily in scope `in` (instance parameters
 * are evaluated in the caller's scope; NULL: s itself). Redefinition in the
 * same scope replaces the earlier definition, as in ngspice. Returns the slot. */
int ms_scope_param(ms_scope *s, const char *name, const ms_expr *e, const ms_scope *in, ms_loc loc);
void ms_scope_func(ms_scope *s, const char *name, int nargs, const char **argn, const ms_expr *body, ms_loc loc);
/* Slot of a parameter defined in s itself, or -1. */
int ms_scope_find_local(const ms_scope *s, const char *name);
/* Slot that `name` means in s (s, then its parents), or -1. */
int ms_scope_resolve(const ms_scope *s, const char *name);
/* The body of the user function NAME visible from s, NULL if none. */
const ms_expr *ms_scope_func_body(const ms_scope *s, const char *name);
/* e reads `slot` (its names resolved from scope s; function arguments and
 * the functions it calls are followed). */
int ms_expr_reads(const ms_expr *e, const ms_scope *s, int slot);
/* A parameter or function of s itself reads `slot`. */
int ms_scope_reads(const ms_scope *s, int slot);
/* Number of parameters of s itself and the slot of the i-th, in definition order. */
int ms_scope_nlocal(const ms_scope *s);
int ms_scope_local(const ms_scope *s, int i);

/* One evaluation of the parameters. */
struct ms_eval;
typedef struct ms_eval {
    const ms_params *P;
    double *val;                 /* one per slot */
    unsigned char *state;        /* one per slot, zeroed by ms_eval_init */
    ms_diag *d;
    int depth;
    /* Names tried before the scopes (measures in .meas expressions): 0 found
     * (*out set), 1 not one of them, -1 one of them without a value (already
     * reported: the evaluation fails quietly). */
    int (*lookup)(void *ctx, const char *name, double *out);
    void *ctx;
    /* Names tried after the scopes (the medium's rho and c): as lookup, with
     * its own context; NULL: none. */
    int (*fallback)(const void *ctx, const char *name, double *out, const ms_loc *loc, ms_diag *dg);
    const void *fctx;
    /* Functions tried after the user's and the built-in ones (area(model)):
     * call is the ME_CALL node; 0 found, 1 not one of them, -1 reported. */
    int (*callfb)(const void *ctx, struct ms_eval *ev, const ms_expr *call, double *out);
    const void *cctx;
} ms_eval;

/* val and state hold ms_params_count(P) entries each (may be NULL if 0). */
void ms_eval_init(ms_eval *ev, const ms_params *P, double *val, unsigned char *state, ms_diag *dg);
/* Fixes a slot's value (an override) before anything reads it. */
void ms_eval_fix(ms_eval *ev, int slot, double v);
/* An override by an expression evaluated in scope s, which must not read
 * the slot itself. 0, or -1 after reporting (the slot then fails quietly). */
int ms_eval_override(ms_eval *ev, int slot, const ms_expr *e, const ms_scope *s);
/* Returns 0 and sets *out, or -1 after reporting an error (undefined name,
 * division by zero, domain error, cycle). A failed parameter is reported
 * once; later uses fail silently. */
int ms_expr_eval(const ms_expr *e, const ms_scope *s, ms_eval *ev, double *out);
int ms_eval_slot(ms_eval *ev, int slot, double *out);
/* Evaluates every parameter of s (reporting undefined names and cycles even
 * where nothing uses them). Returns the number of parameters that failed. */
int ms_eval_scope(ms_eval *ev, const ms_scope *s);

#endif
