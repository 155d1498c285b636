#include "target.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../io/curve.h"
#include "../util/path.h"
#include "../util/xalloc.h"
#include "dots.h"

typedef struct target {
    const char *name;
    ms_loc loc;
    const ms_expr *e;            /* an expression, or NULL for a file */
    ms_curve c;
    const char *path;
} target;

typedef struct ms_targetset { ms_vec t; } ms_targetset;

int ms_target_find(const ms_design *dsn, const char *name)
{
    for (int i = 0; dsn->targets && i < dsn->targets->t.n; i++)
        if (!strcmp(((const target *)dsn->targets->t.v[i])->name, name)) return i;
    return -1;
}

const char *ms_target_name(const ms_design *dsn, int i) { return ((const target *)dsn->targets->t.v[i])->name; }

typedef struct fctx {
    double f;
    int (*prev)(void *, const char *, double *);
    void *pctx;
} fctx;

static int freq_lookup(void *ctx, const char *name, double *out)
{
    fctx *x = ctx;
    if (!strcmp(name, "freq") || !strcmp(name, "frequency")) { *out = x->f; return 0; }
    return x->prev ? x->prev(x->pctx, name, out) : 1;
}

int ms_freq_expr_eval(const ms_design *dsn, const ms_expr *e, ms_eval *ev, double f, double *out)
{
    fctx x = {f, ev->lookup, ev->ctx};
    ms_eval e2 = *ev;
    e2.lookup = freq_lookup;
    e2.ctx = &x;
    int r = ms_expr_eval(e, dsn->global, &e2, out);
    ev->depth = e2.depth;
    return r;
}

typedef struct check { const ms_design *d; ms_diag *dg; int n; } check;

static void visit(const ms_expr *var, void *ctx)
{
    check *c = ctx;
    if (!strcmp(var->name, "freq") || !strcmp(var->name, "frequency") || !strcmp(var->name, "pi") ||
        ms_scope_resolve(c->d->global, var->name) >= 0)
        return;
    ms_error(c->dg, &var->loc, "undefined parameter '%s' (not freq, not a top-level .param)", var->name);
    c->n++;
}

int ms_freq_expr_check(const ms_design *dsn, const ms_expr *e, ms_diag *dg)
{
    check c = {dsn, dg, 0};
    ms_expr_vars(e, visit, &c);
    return c.n;
}

int ms_target_reads(const ms_design *dsn, int slot)
{
    for (int i = 0; dsn->targets && i < dsn->targets->t.n; i++) {
        const target *t = dsn->targets->t.v[i];
        if (t->e && ms_expr_reads(t->e, dsn->global, slot)) return 1;
    }
    return 0;
}

int ms_target_eval(const ms_design *dsn, int i, ms_eval *ev, const double *f, int n, double *out, const char **why)
{
    const target *t = dsn->targets->t.v[i];
    if (t->e) {
        for (int k = 0; k < n; k++)
            if (ms_freq_expr_eval(dsn, t->e, ev, f[k], &out[k])) { *why = "its target's expression has no value"; return -1; }
        return 0;
    }
    if (ms_curve_eval(&t->c, 0, f, n, out, NULL)) { *why = "its band reaches beyond its target's file"; return -1; }
    return 0;
}

static void read_target(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (c->nit < 2 || !nl_is_word(c->it[0]) || nl_is_key(c, 0)) {
        ms_error(dg, &c->loc, ".target is written .target NAME file=FILE, .target NAME {EXPR} or .target NAME VALUE");
        return;
    }
    target *t = ms_alloc(A, sizeof *t);
    t->name = ms_strlower(A, c->it[0]->text);
    t->loc = c->it[0]->loc;
    int was = ms_target_find(dsn, t->name);
    if (was >= 0) {
        ms_error(dg, &t->loc, "target '%s' is defined twice", t->name);
        ms_note(dg, &((const target *)dsn->targets->t.v[was])->loc, "first defined here");
        return;
    }
    const char *mag = NULL;
    int i = 1;
    if (nl_is_key(c, 1) && !strcasecmp(c->it[1]->text, "file")) {
        if (c->nit < 4 || (c->it[3]->k != NL_I_WORD && c->it[3]->k != NL_I_STRING)) {
            ms_error(dg, &c->it[1]->loc, "'file' of target '%s' must be a file name", t->name);
            return;
        }
        const nl_item *fi = c->it[3];
        i = 4;
        if (i + 2 < c->nit + 0 && nl_is_key(c, i) && !strcasecmp(c->it[i]->text, "mag") && i + 2 < c->nit + 1) {
            mag = c->it[i + 2]->text;
            i += 3;
        }
        if (i < c->nit) { ms_error(dg, &c->it[i]->loc, "unexpected '%s' in .target", nl_item_text(c->it[i])); return; }
        char *path = ms_path_beside(fi->loc.file ? fi->loc.file->path : NULL, fi->text);
        t->path = ms_strdup(A, path);
        ms_free(path);
        dsn->digest = ms_path_digest(dsn->digest, t->path);
        ms_curve c;
        if (ms_curve_read(&c, t->path, mag, NULL, dg, &fi->loc)) return;
        /* the design's arena keeps it */
        t->c.n = c.n;
        t->c.f = ms_alloc(A, (size_t)c.n * sizeof *t->c.f);
        t->c.mag = ms_alloc(A, (size_t)c.n * sizeof *t->c.mag);
        memcpy(t->c.f, c.f, (size_t)c.n * sizeof *c.f);
        memcpy(t->c.mag, c.mag, (size_t)c.n * sizeof *c.mag);
        ms_curve_free(&c);
    } else {
        if (c->nit > 2) { ms_error(dg, &c->it[2]->loc, "unexpected '%s' in .target", nl_item_text(c->it[2])); return; }
        if (!(t->e = nl_item_expr(c->it[1], A, dg))) return;
        if (ms_freq_expr_check(dsn, t->e, dg)) return;
    }
    if (!dsn->targets) dsn->targets = ms_alloc(A, sizeof *dsn->targets);
    ms_vec_push(A, &dsn->targets->t, t);
}

const ms_dot ms_dot_target = {".target", MS_DOT_AFTER_ELEMENTS, 2, 0, read_target, NULL};
