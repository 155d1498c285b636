/* Controlled sources written in forms that are not one primitive element:
 *   E|G n+ n- POLY(n) nc1+ nc1- ... p0 p1 ...   F|H n+ n- POLY(n) v1 ... p0 p1 ...
 *   E n+ n- VALUE={expr} | vol={expr}           G n+ n- VALUE={expr} | cur={expr}
 *   B n+ n- V={expr} | I={expr}                 (expressions in v(a), v(a,b), i(vx))
 * In AC only their linear part acts: output = sum of gain_k * control_k
 * (a constant is a DC offset, without AC effect). Each such card becomes
 * primitive cards, one per term: a voltage output is a chain of E/H in
 * series through internal nodes "name:k" (the first link keeps the name, so
 * i(name) is the source's current); a current output is G/F in parallel
 * ("name", "name:2", ...). Nonlinear terms are an error that names the term. */
#include "lower.h"
#include "../elements/registry.h"
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct term {
    int cc;                      /* 0: v(a,b), 1: i(a) */
    const char *a, *b;
    const nl_item *gain;
} term;

typedef struct lower {
    const nl_card *c;
    const char *name;            /* as written */
    ms_arena *a;                 /* what the design keeps (expressions) */
    ms_diag *d;
    ms_vec terms;                /* term * */
    const char *what;            /* the form, for messages */
} lower;

static nl_item *mkitem(lower *L, nl_ikind k, const char *text, const ms_expr *e, ms_loc loc)
{
    nl_item *it = ms_alloc(L->a, sizeof *it);
    it->k = k; it->text = text; it->expr = e; it->loc = loc;
    return it;
}

static void add_term(lower *L, int cc, const char *a, const char *b, const nl_item *gain)
{
    term *t = ms_alloc(L->a, sizeof *t);
    t->cc = cc; t->a = a; t->b = b; t->gain = gain;
    ms_vec_push(L->a, &L->terms, t);
}

/* ---- linear forms of expressions ---- */

typedef struct lterm { int cc; const char *a, *b; const ms_expr *coef; } lterm;
typedef struct lform { ms_vec t; } lform;   /* lterm *; the constant part is dropped */

static const char *node_arg(lower *L, const ms_expr *e)
{
    if (e->k == ME_VAR) return e->name;
    if (e->k == ME_NUM && e->num >= 0 && e->num == (double)(long)e->num) return ms_sprintf(L->a, "%ld", (long)e->num);
    return NULL;
}

static int is_control(const ms_expr *e)
{
    return e->k == ME_CALL && (!strcmp(e->name, "v") || !strcmp(e->name, "i"));
}

static int has_control(const ms_expr *e)
{
    if (!e) return 0;
    if (is_control(e)) return 1;
    if (e->k == ME_VAR) return !strcmp(e->name, "time");
    if (e->k == ME_CALL) {
        for (int i = 0; i < e->nargs; i++)
            if (has_control(e->args[i])) return 1;
        return 0;
    }
    return has_control(e->a) || has_control(e->b) || has_control(e->c);
}

static int nonlinear(lower *L, const ms_expr *e, const char *why)
{
    ms_error(L->d, &e->loc, "%s of '%s' is not linear in node voltages and currents: '%s' %s (msspice's AC analysis "
             "takes the linear sources only)", L->what, L->name, ms_expr_format(L->a, e), why);
    return -1;
}

static void scale(lower *L, lform *f, const ms_expr *k, int op)
{
    for (int i = 0; i < f->t.n; i++) {
        lterm *t = f->t.v[i];
        t->coef = ms_expr_bin(L->a, op, t->coef, k, k->loc);
    }
}

static int linform(lower *L, const ms_expr *e, lform *out)
{
    if (!has_control(e)) return 0;   /* a constant: no AC part */
    switch (e->k) {
    case ME_VAR: return nonlinear(L, e, "depends on time");
    case ME_CALL:
        if (is_control(e)) {
            int cc = e->name[0] == 'i';
            const char *a = e->nargs >= 1 ? node_arg(L, e->args[0]) : NULL;
            const char *b = e->nargs == 2 ? node_arg(L, e->args[1]) : "0";
            if (!a || !b || e->nargs > 2 || (cc && e->nargs != 1)) {
                ms_error(L->d, &e->loc, "'%s' in %s of '%s': expected %s", ms_expr_format(L->a, e), L->what, L->name,
                         cc ? "i(vsource)" : "v(node) or v(node1, node2)");
                return -1;
            }
            lterm *t = ms_alloc(L->a, sizeof *t);
            *t = (lterm){cc, a, b, ms_expr_num(L->a, 1.0, e->loc)};
            ms_vec_push(L->a, &out->t, t);
            return 0;
        }
        return nonlinear(L, e, "is a function of a node voltage or current");
    case ME_NEG: {
        lform f = {0};
        if (linform(L, e->a, &f) < 0) return -1;
        scale(L, &f, ms_expr_num(L->a, -1.0, e->loc), MB_MUL);
        for (int i = 0; i < f.t.n; i++) ms_vec_push(L->a, &out->t, f.t.v[i]);
        return 0;
    }
    case ME_BIN:
        switch (e->op) {
        case MB_ADD:
        case MB_SUB: {
            lform f = {0};
            if (linform(L, e->a, out) < 0 || linform(L, e->b, &f) < 0) return -1;
            if (e->op == MB_SUB) scale(L, &f, ms_expr_num(L->a, -1.0, e->loc), MB_MUL);
            for (int i = 0; i < f.t.n; i++) ms_vec_push(L->a, &out->t, f.t.v[i]);
            return 0;
        }
        case MB_MUL:
            if (has_control(e->a) && has_control(e->b)) return nonlinear(L, e, "is a product of two of them");
            /* fall through */
        case MB_DIV: {
            if (e->op == MB_DIV && has_control(e->b)) return nonlinear(L, e, "divides by one of them");
            const ms_expr *var = has_control(e->a) ? e->a : e->b, *k = var == e->a ? e->b : e->a;
            lform f = {0};
            if (linform(L, var, &f) < 0) return -1;
            scale(L, &f, k, e->op);
            for (int i = 0; i < f.t.n; i++) ms_vec_push(L->a, &out->t, f.t.v[i]);
            return 0;
        }
        default: return nonlinear(L, e, e->op == MB_POW ? "raises one of them to a power" : "compares them");
        }
    default: return nonlinear(L, e, "chooses or negates by a condition");
    }
}

static int from_expr(lower *L, const ms_expr *e)
{
    lform f = {0};
    if (linform(L, e, &f) < 0) return -1;
    for (int i = 0; i < f.t.n; i++) {
        const lterm *t = f.t.v[i];
        add_term(L, t->cc, t->a, t->b, mkitem(L, NL_I_EXPR, NULL, t->coef, t->coef->loc));
    }
    return 0;
}

/* ---- POLY(n) ---- */

/* The k-th coefficient's monomial (k > n: the nonlinear ones, SPICE's order:
 * by degree, then index tuples i1 <= i2 <= ... in lexicographic order). */
static const char *monomial(lower *L, int n, int k, const char *const *ctl)
{
    int idx[16];
    for (int d = 2, pos = n + 1; d < 16; d++) {
        for (int i = 0; i < d; i++) idx[i] = 0;
        for (;;) {
            if (pos == k) {
                const char *s = "";
                for (int i = 0; i < d; i++) s = ms_sprintf(L->a, "%s%s%s", s, i ? "*" : "", ctl[idx[i]]);
                return s;
            }
            pos++;
            int j = d - 1;
            while (j >= 0 && idx[j] == n - 1) j--;
            if (j < 0) break;
            idx[j]++;
            for (int i = j + 1; i < d; i++) idx[i] = idx[j];
        }
    }
    return "a term of high degree";
}

static int from_poly(lower *L, int at, int cc, int (*nonzero)(void *, const nl_item *), void *ctx)
{
    const nl_card *c = L->c;
    if (at + 3 >= c->nit || c->it[at + 1]->k != NL_I_LPAREN || !nl_is_word(c->it[at + 2]) ||
        c->it[at + 3]->k != NL_I_RPAREN) {
        ms_error(L->d, &c->it[at]->loc, "POLY needs the number of controls in parentheses, as POLY(2)");
        return -1;
    }
    const char *ns = c->it[at + 2]->text;
    char *end;
    long n = strtol(ns, &end, 10);
    if (*end || n < 1 || n > 64) {
        ms_error(L->d, &c->it[at + 2]->loc, "POLY(%s): the number of controls must be an integer from 1 to 64", ns);
        return -1;
    }
    int i = at + 4, per = cc ? 1 : 2;
    const char **ctl = ms_alloc(L->a, (size_t)n * sizeof *ctl);
    const char **na = ms_alloc(L->a, (size_t)n * sizeof *na), **nb = ms_alloc(L->a, (size_t)n * sizeof *nb);
    for (int k = 0; k < n; k++) {
        for (int q = 0; q < per; q++)
            if (i + q >= c->nit || !nl_is_word(c->it[i + q])) {
                ms_error(L->d, i + q < c->nit ? &c->it[i + q]->loc : &c->it[c->nit - 1]->loc,
                         "POLY(%ld) of '%s' needs %ld %s", n, L->name, n * per, cc ? "controlling sources" : "control nodes");
                return -1;
            }
        na[k] = ms_strlower(L->a, c->it[i]->text);
        nb[k] = cc ? NULL : ms_strlower(L->a, c->it[i + 1]->text);
        ctl[k] = cc ? ms_sprintf(L->a, "i(%s)", na[k]) : ms_sprintf(L->a, "v(%s,%s)", na[k], nb[k]);
        i += per;
    }
    /* p0 (DC only), p1..pn the gains, then the nonlinear coefficients, which must be 0 */
    int k = 0;
    for (; i < c->nit; i++, k++) {
        const nl_item *it = c->it[i];
        if (!nl_is_value(it) || nl_is_key(c, i)) {
            ms_error(L->d, &it->loc, "unexpected '%s' among the POLY coefficients of '%s'", nl_item_text(it), L->name);
            return -1;
        }
        if (k >= 1 && k <= n) add_term(L, cc, na[k - 1], cc ? NULL : nb[k - 1], it);
        else if (k > n) {
            int nz = nonzero(ctx, it);
            if (nz < 0) return -1;
            if (nz) {
                ms_error(L->d, &it->loc, "POLY coefficient %d of '%s' multiplies %s, which is not linear (msspice's AC "
                         "analysis takes the linear sources only)", k, L->name, monomial(L, (int)n, k, ctl));
                return -1;
            }
        }
    }
    /* controls without a coefficient still name their nodes or sources (checked as any other) */
    for (; k <= n; k++)
        if (k >= 1) add_term(L, cc, na[k - 1], cc ? NULL : nb[k - 1], mkitem(L, NL_I_WORD, "0", NULL, c->it[c->nit - 1]->loc));
    return 0;
}

/* ---- LAPLACE: H(s) as a ratio of polynomials in s ---- */

#define MAXDEG 20
typedef struct poly { int deg; const ms_expr *c[MAXDEG + 1]; } poly;   /* c[k] NULL: 0 */
typedef struct ratl { poly n, d; } ratl;

static int has_s(const ms_expr *e)
{
    if (!e) return 0;
    if (e->k == ME_VAR) return !strcmp(e->name, "s");
    if (e->k == ME_CALL) {
        for (int i = 0; i < e->nargs; i++)
            if (has_s(e->args[i])) return 1;
        return 0;
    }
    return has_s(e->a) || has_s(e->b) || has_s(e->c);
}

static const ms_expr *cadd(lower *L, const ms_expr *a, const ms_expr *b, int sub, ms_loc loc)
{
    if (!b) return a;
    if (!a) return sub ? ms_expr_un(L->a, ME_NEG, b, loc) : b;
    return ms_expr_bin(L->a, sub ? MB_SUB : MB_ADD, a, b, loc);
}

static int padd(lower *L, const poly *a, const poly *b, int sub, poly *out, ms_loc loc)
{
    poly r = {a->deg > b->deg ? a->deg : b->deg, {0}};
    for (int k = 0; k <= r.deg; k++)
        r.c[k] = cadd(L, k <= a->deg ? a->c[k] : NULL, k <= b->deg ? b->c[k] : NULL, sub, loc);
    *out = r;
    return 0;
}

static int pmul(lower *L, const poly *a, const poly *b, poly *out, const ms_expr *at)
{
    if (a->deg + b->deg > MAXDEG) {
        ms_error(L->d, &at->loc, "LAPLACE of '%s': the transfer function is of degree above %d in s", L->name, MAXDEG);
        return -1;
    }
    poly r = {a->deg + b->deg, {0}};
    for (int i = 0; i <= a->deg; i++)
        for (int j = 0; j <= b->deg; j++)
            if (a->c[i] && b->c[j])
                r.c[i + j] = cadd(L, r.c[i + j], ms_expr_bin(L->a, MB_MUL, a->c[i], b->c[j], at->loc), 0, at->loc);
    *out = r;
    return 0;
}

static int rmul(lower *L, const ratl *a, const ratl *b, int div, ratl *out, const ms_expr *at)
{
    ratl r;
    if (pmul(L, &a->n, div ? &b->d : &b->n, &r.n, at) || pmul(L, &a->d, div ? &b->n : &b->d, &r.d, at)) return -1;
    *out = r;
    return 0;
}

static int rational(lower *L, const ms_expr *e, ratl *out)
{
    memset(out, 0, sizeof *out);
    out->d.c[0] = ms_expr_num(L->a, 1.0, e->loc);
    if (!has_s(e)) { out->n.c[0] = e; return 0; }
    ratl a, b;
    switch (e->k) {
    case ME_VAR: out->n.deg = 1; out->n.c[1] = ms_expr_num(L->a, 1.0, e->loc); return 0;
    case ME_NEG:
        if (rational(L, e->a, out)) return -1;
        for (int k = 0; k <= out->n.deg; k++)
            if (out->n.c[k]) out->n.c[k] = ms_expr_un(L->a, ME_NEG, out->n.c[k], e->loc);
        return 0;
    case ME_BIN:
        if (e->op == MB_POW) {
            const ms_expr *x = e->b;
            int neg = x->k == ME_NEG;
            if (neg) x = x->a;
            if (x->k != ME_NUM || x->num != (double)(int)x->num || x->num > MAXDEG) break;
            if (rational(L, e->a, &a)) return -1;
            out->n.c[0] = ms_expr_num(L->a, 1.0, e->loc);
            for (int k = 0; k < (int)x->num; k++)
                if (rmul(L, out, &a, 0, out, e)) return -1;
            if (neg) { poly t = out->n; out->n = out->d; out->d = t; }
            return 0;
        }
        if (e->op > MB_POW) break;
        if (rational(L, e->a, &a) || rational(L, e->b, &b)) return -1;
        if (e->op == MB_MUL || e->op == MB_DIV) return rmul(L, &a, &b, e->op == MB_DIV, out, e);
        {   /* a/b +- c/d = (a d +- c b) / (b d) */
            poly ad, cb;
            if (pmul(L, &a.n, &b.d, &ad, e) || pmul(L, &b.n, &a.d, &cb, e) || pmul(L, &a.d, &b.d, &out->d, e)) return -1;
            return padd(L, &ad, &cb, e->op == MB_SUB, &out->n, e->loc);
        }
    default: break;
    }
    ms_error(L->d, &e->loc, "LAPLACE of '%s': '%s' is not a rational function of s", L->name, ms_expr_format(L->a, e));
    return -1;
}

/* ---- the cards ---- */

static nl_card *card(lower *L, int nit)
{
    nl_card *p = ms_alloc(L->a, sizeof *p);
    p->k = NL_C_ELEM;
    p->loc = L->c->loc;
    p->nit = nit;
    p->it = ms_alloc(L->a, (size_t)nit * sizeof *p->it);
    return p;
}

static void push(lower *L, ms_vec *out, nl_card *p, const ms_elem_type *t)
{
    ms_lowered *l = ms_alloc(L->a, sizeof *l);
    *l = (ms_lowered){p, t};
    ms_vec_push(L->a, out, l);
}

/* The primitive cards of the terms between nodes hi and lo, the first named
 * `name`: a voltage output in series (internal nodes name:k), a current
 * output in parallel. */
static void emit(lower *L, const char *name, const char *hi, const char *lo, int vout, ms_vec *out)
{
    ms_loc loc = L->c->it[0]->loc;
    int nt = L->terms.n;
    static const term none = {0, "0", "0", NULL};
    nl_item *zero = mkitem(L, NL_I_WORD, "0", NULL, loc);
    int n = nt ? nt : 1;
    const char *prev = hi;
    for (int k = 0; k < n; k++) {
        const term *t = nt ? L->terms.v[k] : &none;
        const char *to = !vout || k == n - 1 ? lo : ms_sprintf(L->a, "%s:%d", name, k + 1);
        const char *from = vout ? prev : hi;
        const char *letter = vout ? (t->cc ? "h" : "e") : (t->cc ? "f" : "g");
        nl_card *p = card(L, t->cc ? 5 : 6);
        p->it[0] = mkitem(L, NL_I_WORD, k ? ms_sprintf(L->a, "%s:%d", name, k + 1) : name, NULL, loc);
        p->it[1] = mkitem(L, NL_I_WORD, from, NULL, L->c->it[1]->loc);
        p->it[2] = mkitem(L, NL_I_WORD, to, NULL, L->c->it[2]->loc);
        p->it[3] = mkitem(L, NL_I_WORD, t->a, NULL, t->gain ? t->gain->loc : loc);
        if (!t->cc) p->it[4] = mkitem(L, NL_I_WORD, t->b, NULL, t->gain ? t->gain->loc : loc);
        p->it[p->nit - 1] = t->gain ? (nl_item *)t->gain : zero;
        push(L, out, p, el_lookup(letter));
        prev = to;
    }
}

/* The transfer element of a LAPLACE source: name n+ n- nc+ nc- (words w at
 * wl), then "num" and "den" with H(s)'s coefficients (written at loc). */
static void emit_laplace(lower *L, const char *const w[5], const ms_loc *const wl[5], const ratl *h, ms_loc loc,
                         int vout, ms_vec *out)
{
    nl_card *p = card(L, 5 + 2 + (h->n.deg + 1) + (h->d.deg + 1));
    for (int k = 0; k < 5; k++) p->it[k] = mkitem(L, NL_I_WORD, w[k], NULL, *wl[k]);
    int q = 5;
    const poly *pl[2] = {&h->n, &h->d};
    for (int m = 0; m < 2; m++) {
        p->it[q++] = mkitem(L, NL_I_WORD, m ? "den" : "num", NULL, loc);
        for (int k = 0; k <= pl[m]->deg; k++)
            p->it[q++] = pl[m]->c[k] ? mkitem(L, NL_I_EXPR, NULL, pl[m]->c[k], loc) : mkitem(L, NL_I_WORD, "0", NULL, loc);
    }
    push(L, out, p, vout ? &el_laplace_v : &el_laplace_i);
}

/* E|G n+ n- LAPLACE {control} [=] {H(s)}: a control of one v(a,b) term
 * drives the transfer element directly; any other is first summed into the
 * internal node name:ctl by a chain of E/H. */
static int from_laplace(lower *L, int at, int vout, ms_vec *out)
{
    const nl_card *c = L->c;
    int i = at + 1, j = at + 2;
    if (j < c->nit && c->it[j]->k == NL_I_EQ) j++;
    if (i >= c->nit || c->it[i]->k != NL_I_EXPR || j != c->nit - 1 || c->it[j]->k != NL_I_EXPR) {
        ms_error(L->d, &c->it[at]->loc, "LAPLACE of '%s' needs {control expression} {transfer function of s}", L->name);
        return -1;
    }
    if (from_expr(L, c->it[i]->expr) < 0) return -1;
    ratl h;
    if (rational(L, c->it[j]->expr, &h) < 0) return -1;
    const char *ca = "0", *cb = "0";
    const term *t = L->terms.n == 1 ? L->terms.v[0] : NULL;
    if (t && !t->cc) {
        ca = t->a;
        cb = t->b;
        for (int k = 0; k <= h.n.deg; k++)
            if (h.n.c[k]) h.n.c[k] = ms_expr_bin(L->a, MB_MUL, h.n.c[k], t->gain->expr, t->gain->loc);
    } else if (L->terms.n) {
        ca = ms_sprintf(L->a, "%s:ctl", L->name);
        emit(L, ca, ca, "0", 1, out);
    }
    const char *w[5] = {L->name, c->it[1]->text, c->it[2]->text, ca, cb};
    const ms_loc *wl[5] = {&c->it[0]->loc, &c->it[1]->loc, &c->it[2]->loc, &c->it[i]->loc, &c->it[i]->loc};
    emit_laplace(L, w, wl, &h, c->it[j]->loc, vout, out);
    return 0;
}

/* LTspice's E|G n+ n- nc+ nc- LAPLACE=H(s) (H in braces, quotes or bare):
 * the control v(nc+) - v(nc-) through H. ngspice 39 rejects the form. */
static int from_laplace_nodes(lower *L, int at, int vout, ms_vec *out)
{
    const nl_card *c = L->c;
    int i = at + 1;
    if (i < c->nit && c->it[i]->k == NL_I_EQ) i++;
    const ms_expr *e = NULL;
    if (i + 1 == c->nit && c->it[i]->k == NL_I_EXPR) e = c->it[i]->expr;
    else if (i < c->nit) {
        const char *txt = "";
        for (int q = i; q < c->nit; q++)   /* LTspice's {param} inside the expression: a group */
            txt = c->it[q]->k == NL_I_EXPR ? ms_sprintf(L->a, "%s(%s)", txt, ms_expr_format(L->a, c->it[q]->expr))
                                           : ms_sprintf(L->a, "%s%s", txt, nl_item_text(c->it[q]));
        if (!(e = nl_parse_expr_string(L->a, L->d, txt, c->it[i]->loc))) return -1;
    } else {
        ms_error(L->d, &c->it[at]->loc, "LAPLACE of '%s' needs its transfer function of s", L->name);
        return -1;
    }
    ratl h;
    if (rational(L, e, &h) < 0) return -1;
    ms_note(L->d, &c->it[at]->loc, "'%s' is LTspice's LAPLACE form, with the controlling nodes (ngspice 39 rejects it): "
            "msspice reads it as LTspice does", L->name);
    const char *w[5] = {L->name, c->it[1]->text, c->it[2]->text, c->it[3]->text, c->it[4]->text};
    const ms_loc *wl[5] = {&c->it[0]->loc, &c->it[1]->loc, &c->it[2]->loc, &c->it[3]->loc, &c->it[4]->loc};
    emit_laplace(L, w, wl, &h, c->it[i]->loc, vout, out);
    return 0;
}

int ms_lower_source(const nl_card *c, ms_arena *a, ms_diag *dg, int (*nonzero)(void *, const nl_item *), void *ctx,
                    ms_lowered ***out, int *nout)
{
    char letter = (char)tolower((unsigned char)c->it[0]->text[0]);
    if (!strchr("efghb", letter)) return 0;
    lower L = {c, ms_strlower(a, c->it[0]->text), a, dg, {0}, ""};
    int form = -1;   /* item index of POLY / VALUE / vol / cur / V / I */
    for (int i = 3; i < c->nit && form < 0; i++) {
        const nl_item *it = c->it[i];
        if (!nl_is_word(it)) continue;
        if (!strcasecmp(it->text, "poly") && i == 3) form = i;
        else if (strchr("eg", letter) && (!strcasecmp(it->text, "value") || !strcasecmp(it->text, "vol") ||
                                          !strcasecmp(it->text, "cur"))) form = i;
        else if (letter == 'b' && (!strcasecmp(it->text, "v") || !strcasecmp(it->text, "i"))) form = i;
        else if (strchr("eg", letter) && !strcasecmp(it->text, "laplace")) form = i;
    }
    if (form < 0) {
        if (letter != 'b') return 0;
        ms_error(dg, &c->it[0]->loc, "B source '%s' needs V={expression} or I={expression}", L.name);
        return -1;
    }
    if (form == 5 && strchr("eg", letter) && !strcasecmp(c->it[form]->text, "laplace") && nl_is_word(c->it[1]) &&
        nl_is_word(c->it[2]) && nl_is_word(c->it[3]) && nl_is_word(c->it[4])) {
        ms_vec cards = {0};
        L.what = "LAPLACE";
        if (from_laplace_nodes(&L, form, letter == 'e', &cards) < 0) return -1;
        *out = (ms_lowered **)cards.v;
        *nout = cards.n;
        return 1;
    }
    if (c->nit < 3 || !nl_is_word(c->it[1]) || !nl_is_word(c->it[2]) || form != 3) {
        ms_error(dg, &c->it[0]->loc, "'%s' needs two nodes before '%s'", L.name, c->it[form]->text);
        return -1;
    }
    const char *kw = ms_strlower(a, c->it[form]->text);
    int vout;
    ms_vec cards = {0};
    if (!strcmp(kw, "laplace")) {
        L.what = "the LAPLACE control";
        if (from_laplace(&L, form, letter == 'e', &cards) < 0) return -1;
        *out = (ms_lowered **)cards.v;
        *nout = cards.n;
        return 1;
    }
    if (!strcmp(kw, "poly")) {
        L.what = "POLY";
        vout = letter == 'e' || letter == 'h';
        if (from_poly(&L, form, letter == 'f' || letter == 'h', nonzero, ctx) < 0) return -1;
    } else {
        /* VALUE={e}, VALUE {e}, vol='e', V=e (a B source's expression may be bare words) */
        vout = letter == 'e' || (letter == 'b' && kw[0] == 'v');
        if ((!strcmp(kw, "vol") && letter != 'e') || (!strcmp(kw, "cur") && letter != 'g')) {
            ms_error(dg, &c->it[form]->loc, "'%s=' is for %s sources", kw, kw[0] == 'v' ? "E" : "G");
            return -1;
        }
        L.what = letter == 'b' ? "the expression" : !strcmp(kw, "value") ? "VALUE" : ms_sprintf(a, "%s=", kw);
        int i = form + 1;
        if (i < c->nit && c->it[i]->k == NL_I_EQ) i++;
        const ms_expr *e = NULL;
        if (i + 1 == c->nit && c->it[i]->k == NL_I_EXPR) e = c->it[i]->expr;
        else if (i < c->nit) {
            const char *txt = "";
            for (int q = i; q < c->nit; q++) txt = ms_sprintf(a, "%s%s", txt, nl_item_text(c->it[q]));
            e = nl_parse_expr_string(a, dg, txt, c->it[i]->loc);
            if (!e) return -1;
        } else {
            ms_error(dg, &c->it[form]->loc, "'%s' of '%s' needs an expression", c->it[form]->text, L.name);
            return -1;
        }
        if (from_expr(&L, e) < 0) return -1;
    }
    emit(&L, L.name, c->it[1]->text, c->it[2]->text, vout, &cards);
    *out = (ms_lowered **)cards.v;
    *nout = cards.n;
    return 1;
}
