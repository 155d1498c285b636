#include "expr.h"
#include "strdist.h"
#include <assert.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "xalloc.h"

typedef struct pdef {
    const char *name;
    const ms_expr *e;
    const ms_scope *in;          /* scope the expression is evaluated in */
    ms_loc loc;
} pdef;

typedef struct fdef {
    const char *name;
    int nargs;
    const char **argn;
    const ms_expr *body;
    const ms_scope *in;
    ms_loc loc;
} fdef;

struct ms_params {
    ms_arena *arena;
    ms_vec slots;                /* pdef *, by slot */
};

struct ms_scope {
    ms_params *P;
    const ms_scope *parent;
    ms_vec local;                /* slot numbers (as intptr_t), definition order */
    ms_vec funcs;                /* fdef * */
};

enum { S_NEW, S_BUSY, S_DONE, S_FAILED, S_HELD };   /* HELD: being overridden */

/* ---- syntax tree ---- */

static ms_expr *node(ms_arena *a, ms_ekind k, ms_loc loc)
{
    ms_expr *e = ms_alloc(a, sizeof *e);
    e->k = k;
    e->loc = loc;
    return e;
}

ms_expr *ms_expr_num(ms_arena *a, double v, ms_loc loc)
{
    ms_expr *e = node(a, ME_NUM, loc);
    e->num = v;
    return e;
}

ms_expr *ms_expr_var(ms_arena *a, const char *name, ms_loc loc)
{
    ms_expr *e = node(a, ME_VAR, loc);
    e->name = ms_strlower(a, name);
    return e;
}

ms_expr *ms_expr_un(ms_arena *a, ms_ekind k, const ms_expr *x, ms_loc loc)
{
    assert((k == ME_NEG || k == ME_NOT) && x);
    ms_expr *e = node(a, k, loc);
    e->a = x;
    return e;
}

ms_expr *ms_expr_bin(ms_arena *a, int op, const ms_expr *x, const ms_expr *y, ms_loc loc)
{
    assert(op >= MB_ADD && op <= MB_OR && x && y);
    ms_expr *e = node(a, ME_BIN, loc);
    e->op = op; e->a = x; e->b = y;
    return e;
}

ms_expr *ms_expr_cond(ms_arena *a, const ms_expr *c, const ms_expr *x, const ms_expr *y, ms_loc loc)
{
    assert(c && x && y);
    ms_expr *e = node(a, ME_COND, loc);
    e->a = c; e->b = x; e->c = y;
    return e;
}

ms_expr *ms_expr_call(ms_arena *a, const char *name, ms_vec *args, ms_loc loc)
{
    ms_expr *e = node(a, ME_CALL, loc);
    e->name = ms_strlower(a, name);
    if (args) { e->args = (const ms_expr **)args->v; e->nargs = args->n; }
    return e;
}

const char *ms_expr_format(ms_arena *a, const ms_expr *e)
{
    static const char *const ops[] = {"+", "-", "*", "/", "**", "<", ">", "<=", ">=", "==", "!=", "&&", "||"};
    switch (e->k) {
    case ME_NUM: return ms_sprintf(a, "%.15g", e->num);
    case ME_VAR: return e->name;
    case ME_NEG: return ms_sprintf(a, "-%s", ms_expr_format(a, e->a));
    case ME_NOT: return ms_sprintf(a, "!%s", ms_expr_format(a, e->a));
    case ME_COND:
        return ms_sprintf(a, "(%s ? %s : %s)", ms_expr_format(a, e->a), ms_expr_format(a, e->b), ms_expr_format(a, e->c));
    case ME_BIN: {
        /* operands that are themselves operators get parentheses */
        const char *l = ms_expr_format(a, e->a), *r = ms_expr_format(a, e->b);
        int pl = e->a->k == ME_BIN || e->a->k == ME_COND, pr = e->b->k == ME_BIN || e->b->k == ME_COND;
        if (e->op == MB_ADD || e->op == MB_OR || e->op == MB_AND) pl = pr = 0;
        else if (e->op == MB_SUB) pl = 0;
        return ms_sprintf(a, "%s%s%s %s %s%s%s", pl ? "(" : "", l, pl ? ")" : "", ops[e->op], pr ? "(" : "", r,
                          pr ? ")" : "");
    }
    case ME_CALL: {
        const char *s = ms_sprintf(a, "%s(", e->name);
        for (int i = 0; i < e->nargs; i++) s = ms_sprintf(a, "%s%s%s", s, i ? ", " : "", ms_expr_format(a, e->args[i]));
        return ms_sprintf(a, "%s)", s);
    }
    }
    return "?";
}

void ms_expr_vars(const ms_expr *e, void (*visit)(const ms_expr *var, void *ctx), void *ctx)
{
    while (e) {
        switch (e->k) {
        case ME_NUM: return;
        case ME_VAR: visit(e, ctx); return;
        case ME_NEG: case ME_NOT: e = e->a; continue;
        case ME_CALL:
            for (int i = 0; i < e->nargs; i++) ms_expr_vars(e->args[i], visit, ctx);
            return;
        case ME_COND: ms_expr_vars(e->c, visit, ctx); /* fall through */
        case ME_BIN: ms_expr_vars(e->b, visit, ctx); e = e->a; continue;
        }
        return;
    }
}

/* ---- scopes ---- */

ms_params *ms_params_new(ms_arena *a)
{
    ms_params *P = ms_alloc(a, sizeof *P);
    P->arena = a;
    return P;
}

static const pdef *slot_def(const ms_params *P, int slot)
{
    assert(slot >= 0 && slot < P->slots.n);
    return P->slots.v[slot];
}

int ms_params_count(const ms_params *P) { return P->slots.n; }
const char *ms_params_name(const ms_params *P, int slot) { return slot_def(P, slot)->name; }
ms_loc ms_params_loc(const ms_params *P, int slot) { return slot_def(P, slot)->loc; }

const ms_expr *ms_params_expr(const ms_params *P, int slot, const ms_scope **in)
{
    const pdef *p = slot_def(P, slot);
    if (in) *in = p->in;
    return p->e;
}

ms_scope *ms_scope_new(ms_params *P, const ms_scope *parent)
{
    ms_scope *s = ms_alloc(P->arena, sizeof *s);
    s->P = P;
    s->parent = parent;
    return s;
}

int ms_scope_nlocal(const ms_scope *s) { return s->local.n; }
int ms_scope_local(const ms_scope *s, int i) { return (int)(intptr_t)s->local.v[i]; }

int ms_scope_find_local(const ms_scope *s, const char *name)
{
    for (int i = s->local.n - 1; i >= 0; i--) {
        int slot = ms_scope_local(s, i);
        if (!strcmp(((pdef *)s->P->slots.v[slot])->name, name)) return slot;
    }
    return -1;
}

int ms_scope_resolve(const ms_scope *s, const char *name)
{
    for (; s; s = s->parent) {
        int slot = ms_scope_find_local(s, name);
        if (slot >= 0) return slot;
    }
    return -1;
}

int ms_scope_param(ms_scope *s, const char *name, const ms_expr *e, const ms_scope *in, ms_loc loc)
{
    ms_arena *a = s->P->arena;
    int slot = ms_scope_find_local(s, name);
    pdef *p;
    if (slot >= 0) p = s->P->slots.v[slot];
    else {
        p = ms_alloc(a, sizeof *p);
        slot = s->P->slots.n;
        ms_vec_push(a, &s->P->slots, p);
        ms_vec_push(a, &s->local, (void *)(intptr_t)slot);
        p->name = ms_strlower(a, name);
    }
    p->e = e;
    p->in = in ? in : s;
    p->loc = loc;
    return slot;
}

void ms_scope_func(ms_scope *s, const char *name, int nargs, const char **argn, const ms_expr *body, ms_loc loc)
{
    assert(nargs >= 0 && (nargs == 0 || argn) && body);
    ms_arena *a = s->P->arena;
    fdef *f = ms_alloc(a, sizeof *f);
    f->name = ms_strlower(a, name);
    f->nargs = nargs; f->argn = argn; f->body = body; f->in = s; f->loc = loc;
    ms_vec_push(a, &s->funcs, f);
}

static const fdef *find_func(const ms_scope *s, const char *name)
{
    for (; s; s = s->parent)
        for (int i = s->funcs.n - 1; i >= 0; i--) {
            const fdef *f = s->funcs.v[i];
            if (!strcmp(f->name, name)) return f;
        }
    return NULL;
}

const ms_expr *ms_scope_func_body(const ms_scope *s, const char *name)
{
    const fdef *f = find_func(s, name);
    return f ? f->body : NULL;
}

/* ---- dependencies ---- */

/* args: the names that are function arguments here (not parameters). */
static int reads(const ms_expr *e, const ms_scope *s, const fdef *args, int slot, int depth)
{
    if (!e || depth > 64) return 0;
    switch (e->k) {
    case ME_NUM: return 0;
    case ME_VAR:
        if (args)
            for (int i = 0; i < args->nargs; i++)
                if (!strcmp(args->argn[i], e->name)) return 0;
        return ms_scope_resolve(s, e->name) == slot;
    case ME_NEG: case ME_NOT: return reads(e->a, s, args, slot, depth);
    case ME_BIN: return reads(e->a, s, args, slot, depth) || reads(e->b, s, args, slot, depth);
    case ME_COND: return reads(e->a, s, args, slot, depth) || reads(e->b, s, args, slot, depth) || reads(e->c, s, args, slot, depth);
    case ME_CALL: {
        for (int i = 0; i < e->nargs; i++)
            if (reads(e->args[i], s, args, slot, depth)) return 1;
        const fdef *f = find_func(s, e->name);
        return f && reads(f->body, f->in, f, slot, depth + 1);
    }
    }
    return 0;
}

int ms_expr_reads(const ms_expr *e, const ms_scope *s, int slot) { return reads(e, s, NULL, slot, 0); }

int ms_scope_reads(const ms_scope *s, int slot)
{
    for (int i = 0; i < s->local.n; i++) {
        const pdef *p = s->P->slots.v[ms_scope_local(s, i)];
        if (reads(p->e, p->in, NULL, slot, 0)) return 1;
    }
    for (int i = 0; i < s->funcs.n; i++) {
        const fdef *f = s->funcs.v[i];
        if (reads(f->body, f->in, f, slot, 0)) return 1;
    }
    return 0;
}

/* ---- evaluation ---- */

/* The arguments of a user function call: looked up before the scopes. */
typedef struct frame { const fdef *f; const double *arg; } frame;

static int eval(const ms_expr *e, const ms_scope *s, const frame *fr, ms_eval *ev, double *out);

void ms_eval_init(ms_eval *ev, const ms_params *P, double *val, unsigned char *state, ms_diag *dg)
{
    memset(ev, 0, sizeof *ev);
    ev->P = P;
    ev->val = val;
    ev->state = state;
    ev->d = dg;
    if (state) memset(state, S_NEW, (size_t)P->slots.n);
}

void ms_eval_fix(ms_eval *ev, int slot, double v)
{
    assert(slot >= 0 && slot < ev->P->slots.n && ev->state);
    ev->val[slot] = v;
    ev->state[slot] = S_DONE;
}

int ms_eval_override(ms_eval *ev, int slot, const ms_expr *e, const ms_scope *s)
{
    double v;
    ev->state[slot] = S_HELD;
    if (ms_expr_eval(e, s, ev, &v)) { ev->state[slot] = S_FAILED; return -1; }
    ms_eval_fix(ev, slot, v);
    return 0;
}

int ms_eval_slot(ms_eval *ev, int slot, double *out)
{
    const pdef *p = slot_def(ev->P, slot);
    assert(ev->state);
    switch (ev->state[slot]) {
    case S_DONE: *out = ev->val[slot]; return 0;
    case S_FAILED: return -1;
    case S_BUSY:
        ms_error(ev->d, &p->loc, "parameter '%s' is defined in terms of itself", p->name);
        ev->state[slot] = S_FAILED;
        return -1;
    }
    ev->state[slot] = S_BUSY;
    double v;
    if (eval(p->e, p->in, NULL, ev, &v)) { ev->state[slot] = S_FAILED; return -1; }
    ev->val[slot] = v;
    ev->state[slot] = S_DONE;
    *out = v;
    return 0;
}

/* Built-in functions: name, arity, implementation. */
typedef double (*fn1)(double);
typedef double (*fn2)(double, double);
static double f_sgn(double x) { return (x > 0) - (x < 0); }
static double f_int(double x) { return trunc(x); }
static double f_nint(double x) { return nearbyint(x); }
static double f_min(double x, double y) { return x < y ? x : y; }
static double f_max(double x, double y) { return x > y ? x : y; }
static double f_pwr(double x, double y) { return f_sgn(x) * pow(fabs(x), y); }
static double f_u(double x) { return x > 0 ? 1.0 : 0.0; }
static const struct { const char *name; int nargs; fn1 f1; fn2 f2; } builtins[] = {
    {"sin", 1, sin, NULL},   {"cos", 1, cos, NULL},     {"tan", 1, tan, NULL},
    {"asin", 1, asin, NULL}, {"acos", 1, acos, NULL},   {"atan", 1, atan, NULL},
    {"sinh", 1, sinh, NULL}, {"cosh", 1, cosh, NULL},   {"tanh", 1, tanh, NULL},
    {"asinh", 1, asinh, NULL}, {"acosh", 1, acosh, NULL}, {"atanh", 1, atanh, NULL},
    {"exp", 1, exp, NULL},   {"ln", 1, log, NULL},      {"log", 1, log, NULL},
    {"log10", 1, log10, NULL}, {"sqrt", 1, sqrt, NULL}, {"abs", 1, fabs, NULL},
    {"floor", 1, floor, NULL}, {"ceil", 1, ceil, NULL}, {"int", 1, f_int, NULL},
    {"nint", 1, f_nint, NULL}, {"sgn", 1, f_sgn, NULL}, {"u", 1, f_u, NULL},
    {"atan2", 2, NULL, atan2}, {"pow", 2, NULL, pow},   {"pwr", 2, NULL, f_pwr},
    {"min", 2, NULL, f_min}, {"max", 2, NULL, f_max},   {"hypot", 2, NULL, hypot},
};

static int finite_or_error(const ms_expr *e, ms_eval *ev, double v, double *out)
{
    if (!isfinite(v)) {
        ms_error(ev->d, &e->loc, "expression value is not a finite number");
        return -1;
    }
    *out = v;
    return 0;
}

static int eval_call(const ms_expr *e, const ms_scope *s, const frame *fr, ms_eval *ev, double *out)
{
    double av[8];
    if (e->nargs > 8) { ms_error(ev->d, &e->loc, "too many arguments to '%s'", e->name); return -1; }
    const fdef *uf = find_func(s, e->name);   /* in a function body s is the function's scope */
    if (uf) {
        if (uf->nargs != e->nargs) {
            ms_error(ev->d, &e->loc, "function '%s' takes %d argument%s, %d given", e->name,
                     uf->nargs, uf->nargs == 1 ? "" : "s", e->nargs);
            return -1;
        }
        if (ev->depth > 64) { ms_error(ev->d, &e->loc, "function '%s' recurses too deeply", e->name); return -1; }
        for (int i = 0; i < e->nargs; i++)
            if (eval(e->args[i], s, fr, ev, &av[i])) return -1;
        frame callee = {uf, av};
        ev->depth++;
        int r = eval(uf->body, uf->in, &callee, ev, out);
        ev->depth--;
        return r;
    }
    for (size_t i = 0; i < sizeof builtins / sizeof builtins[0]; i++) {
        if (strcmp(builtins[i].name, e->name)) continue;
        if (builtins[i].nargs != e->nargs) {
            ms_error(ev->d, &e->loc, "function '%s' takes %d argument%s, %d given", e->name,
                     builtins[i].nargs, builtins[i].nargs == 1 ? "" : "s", e->nargs);
            return -1;
        }
        for (int k = 0; k < e->nargs; k++)
            if (eval(e->args[k], s, fr, ev, &av[k])) return -1;
        double v = builtins[i].f1 ? builtins[i].f1(av[0]) : builtins[i].f2(av[0], av[1]);
        if (!isfinite(v)) {
            ms_error(ev->d, &e->loc, "argument out of the domain of '%s'", e->name);
            return -1;
        }
        *out = v;
        return 0;
    }
    if (ev->callfb) {
        int r = ev->callfb(ev->cctx, ev, e, out);
        if (r <= 0) return r;
    }
    ms_error(ev->d, &e->loc, "unknown function '%s'", e->name);
    return -1;
}

static int eval_var(const ms_expr *e, const ms_scope *s, const frame *fr, ms_eval *ev, double *out)
{
    if (fr)
        for (int i = 0; i < fr->f->nargs; i++)
            if (!strcmp(fr->f->argn[i], e->name)) { *out = fr->arg[i]; return 0; }
    if (ev->lookup) {
        int r = ev->lookup(ev->ctx, e->name, out);
        if (r <= 0) return r;
    }
    int slot = ms_scope_resolve(s, e->name);
    if (slot >= 0 && ev->state[slot] == S_HELD) {
        ms_error(ev->d, &e->loc, "the override of '%s' cannot read '%s' itself", e->name, e->name);
        return -1;
    }
    if (slot >= 0) return ms_eval_slot(ev, slot, out);
    if (!strcmp(e->name, "pi")) { *out = M_PI; return 0; }
    if (ev->fallback) {
        int r = ev->fallback(ev->fctx, e->name, out, &e->loc, ev->d);
        if (r <= 0) return r;
    }
    /* the nearest name a scope of this evaluation could mean */
    const char *near = NULL;
    int nd = 1 << 30;
    for (int i = 0; i < ev->P->slots.n && strlen(e->name) >= 2; i++) {
        const char *n = ms_params_name(ev->P, i);
        if (!ms_strclose(e->name, n) || ms_scope_resolve(s, n) < 0) continue;
        int dd = ms_strdist(e->name, n);
        if (dd < nd) nd = dd, near = n;
    }
    if (near) ms_error(ev->d, &e->loc, "undefined parameter '%s': did you mean '%s'?", e->name, near);
    else ms_error(ev->d, &e->loc, "undefined parameter '%s'", e->name);
    return -1;
}

static int binop(const ms_expr *e, double x, double y, ms_eval *ev, double *out)
{
    switch (e->op) {
    case MB_ADD: return finite_or_error(e, ev, x + y, out);
    case MB_SUB: return finite_or_error(e, ev, x - y, out);
    case MB_MUL: return finite_or_error(e, ev, x * y, out);
    case MB_DIV:
        if (y == 0.0) { ms_error(ev->d, &e->loc, "division by zero"); return -1; }
        return finite_or_error(e, ev, x / y, out);
    case MB_POW: return finite_or_error(e, ev, pow(x, y), out);
    case MB_LT: *out = x < y; return 0;
    case MB_GT: *out = x > y; return 0;
    case MB_LE: *out = x <= y; return 0;
    case MB_GE: *out = x >= y; return 0;
    case MB_EQ: *out = x == y; return 0;
    case MB_NE: *out = x != y; return 0;
    case MB_AND: *out = x != 0.0 && y != 0.0; return 0;
    case MB_OR: *out = x != 0.0 || y != 0.0; return 0;
    }
    ms_error(ev->d, &e->loc, "internal error: bad operator");
    return -1;
}

static int eval(const ms_expr *e, const ms_scope *s, const frame *fr, ms_eval *ev, double *out)
{
    double x, y;
    switch (e->k) {
    case ME_NUM: *out = e->num; return 0;
    case ME_VAR: return eval_var(e, s, fr, ev, out);
    case ME_NEG:
        if (eval(e->a, s, fr, ev, &x)) return -1;
        *out = -x;
        return 0;
    case ME_NOT:
        if (eval(e->a, s, fr, ev, &x)) return -1;
        *out = x == 0.0;
        return 0;
    case ME_COND:
        if (eval(e->a, s, fr, ev, &x)) return -1;
        return eval(x != 0.0 ? e->b : e->c, s, fr, ev, out);
    case ME_CALL: return eval_call(e, s, fr, ev, out);
    case ME_BIN:
        if (e->a->k == ME_BIN) {
            /* A long left-associative chain (1+1+...+1) is walked with a heap
             * stack, not with one C frame per operator. */
            int n = 0;
            for (const ms_expr *q = e; q->k == ME_BIN; q = q->a) n++;
            const ms_expr **spine = ms_xmalloc((size_t)n * sizeof *spine);
            int m = 0;
            for (const ms_expr *q = e; q->k == ME_BIN; q = q->a) spine[m++] = q;
            double acc;
            int r = eval(spine[n - 1]->a, s, fr, ev, &acc);
            for (int j = n - 1; j >= 0 && !r; j--) {
                r = eval(spine[j]->b, s, fr, ev, &y);
                if (!r) r = binop(spine[j], acc, y, ev, &acc);
            }
            ms_free(spine);
            if (!r) *out = acc;
            return r;
        }
        if (eval(e->a, s, fr, ev, &x) || eval(e->b, s, fr, ev, &y)) return -1;
        return binop(e, x, y, ev, out);
    }
    ms_error(ev->d, &e->loc, "internal error: bad expression node");
    return -1;
}

int ms_expr_eval(const ms_expr *e, const ms_scope *s, ms_eval *ev, double *out) { return eval(e, s, NULL, ev, out); }

int ms_eval_scope(ms_eval *ev, const ms_scope *s)
{
    int nerr = 0;
    for (int i = 0; i < s->local.n; i++) {
        double v;
        if (ms_eval_slot(ev, ms_scope_local(s, i), &v)) nerr++;
    }
    return nerr;
}
