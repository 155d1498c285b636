/* .print ac ITEM ... | .plot ac ITEM ...: the printed columns, bound to the
 * design's nodes and elements (core/quantity.c). An item is a quantity
 * (vdb(out), spl(front, r=2)), gd(QUANTITY), or an output expression as
 * ngspice evaluates its vectors: numbers, quantities, bare node names
 * (out is v(out)), - + * / ^ and the functions of ms_oexpr_func
 * (db(v(out)/v(in)), mag(i(v1))). Items are separated by blanks or commas;
 * as in ngspice, a binary operator joins what stands around it, blanks or
 * not (v(a) -v(b) is one item). */
#include <ctype.h>
#include <math.h>
#include <string.h>
#include <strings.h>
#include "../core/quantity.h"
#include "../parser/card.h"
#include "../util/strdist.h"
#include "../util/units.h"
#include "../util/xalloc.h"
#include "dots.h"
#include "print.h"

/* The items of a card from one index on, as one text: items that touched
 * in the line touch here, others are one blank apart; where[k] is where
 * character k was written, item[k] its item. It stops at an '=' outside
 * parentheses (a .meas condition) and at an expression in braces. */
typedef struct otext {
    char *s;
    ms_loc *where;
    int *item;
    int n;
} otext;

static int touches(const nl_item *a, const nl_item *b)
{
    const char *t = nl_item_text(a);
    return a->loc.file == b->loc.file && a->loc.line == b->loc.line && a->loc.col + (int)strlen(t) == b->loc.col &&
           a->k != NL_I_STRING;
}

static void text_of(const nl_card *c, int i, ms_arena *A, otext *t)
{
    size_t cap = 1;
    for (int k = i; k < c->nit; k++)
        cap += (c->it[k]->k == NL_I_EXPR ? strlen(ms_expr_format(A, c->it[k]->expr)) + 2 : strlen(nl_item_text(c->it[k]))) + 1;
    t->s = ms_alloc(A, cap);
    t->where = ms_alloc(A, cap * sizeof *t->where);
    t->item = ms_alloc(A, cap * sizeof *t->item);
    t->n = 0;
    int depth = 0;
    for (int k = i; k < c->nit; k++) {
        const nl_item *it = c->it[k];
        if ((it->k == NL_I_EXPR && depth == 0) || it->k == NL_I_STRING || (it->k == NL_I_EQ && depth == 0)) break;
        depth += (it->k == NL_I_LPAREN) - (it->k == NL_I_RPAREN);
        if (k > i && !touches(c->it[k - 1], it)) {
            t->s[t->n] = ' ';
            t->where[t->n] = it->loc;
            t->item[t->n++] = k;
        }
        /* an argument's {expression} (spl(..., angle={ang})), as its text */
        const char *w = it->k == NL_I_EXPR ? ms_sprintf(A, "{%s}", ms_expr_format(A, it->expr)) : nl_item_text(it);
        for (int j = 0; w[j]; j++) {
            t->s[t->n] = w[j];
            t->where[t->n] = (ms_loc){it->loc.file, it->loc.line, it->loc.col + j};
            t->item[t->n++] = k;
        }
    }
    t->s[t->n] = 0;
    t->where[t->n] = c->nit ? c->it[c->nit - 1]->loc : c->loc;
    t->item[t->n] = c->nit;
}

typedef struct oparse {
    ms_design *d;
    ms_diag *dg;
    ms_arena *A;
    const nl_card *c;
    otext t;
    int pos;
    int err;                     /* 1: a syntax error (the line stops), 2: an item left out with a warning, 3: an error of one item (the line goes on) */
    int single;                  /* the item is one quantity (its own column name), not an expression */
    int depth;                   /* of nested sums: parentheses and arguments */
} oparse;

static char at(const oparse *o) { return o->t.s[o->pos]; }
static void blanks(oparse *o) { while (at(o) == ' ') o->pos++; }
static const ms_loc *loc_at(const oparse *o, int k) { return &o->t.where[k]; }

static void fail(oparse *o, int k, const char *fmt, const char *arg)
{
    if (!o->err) ms_error(o->dg, loc_at(o, k), fmt, arg);
    o->err = 1;
}

static int namech(char ch) { return ch && !strchr(" +-*/^(),=", ch); }

static ms_oexpr *node(oparse *o, int op, const ms_oexpr *a, const ms_oexpr *b)
{
    ms_oexpr *e = ms_alloc(o->d->arena, sizeof *e);
    e->op = op;
    e->a = a;
    e->b = b;
    e->cplx = (a && a->cplx) || (b && b->cplx);
    return e;
}

/* The arguments of a quantity's call, at '(' + 1: words separated by
 * commas or blanks, and k=v (passed on as "k=v"). */
static int quantity_args(oparse *o, const char *name, int k0, const char **args, ms_loc *argloc, int *na)
{
    *na = 0;
    for (;;) {
        while (at(o) == ' ' || at(o) == ',') o->pos++;
        if (at(o) == ')') { o->pos++; return 0; }
        if (!at(o)) { fail(o, k0, "missing ')' after '%s('", name); return -1; }
        int s = o->pos;
        while (namech(at(o))) o->pos++;
        if (o->pos == s) { fail(o, s, "unexpected '%s' in an output quantity", (char[]){at(o), 0}); return -1; }
        if (at(o) == '=') {   /* k=v: the value too, signs and all; {an expression} to its brace */
            o->pos++;
            if (at(o) == '{') {
                int depth = 0;
                do {
                    depth += at(o) == '{' ? 1 : at(o) == '}' ? -1 : 0;
                    o->pos++;
                } while (at(o) && depth > 0);
                if (depth) { fail(o, s, "missing '}' in an argument of '%s('", name); return -1; }
            } else
                while (at(o) && !strchr(" ,)", at(o))) o->pos++;
        }
        argloc[*na] = *loc_at(o, s);
        args[(*na)++] = ms_strlower(o->A, ms_strndup(o->A, o->t.s + s, (size_t)(o->pos - s)));
    }
}

static const ms_oexpr *sum(oparse *o);
static const ms_oexpr *sum_terms(oparse *o);

/* r={...}, angle={...}, phi={...}: parsed here, evaluated per variant (a
 * stepped angle is a polar family). 0, or -1 after reporting. */
static int listen_exprs(oparse *o, ms_print *q)
{
    const ms_expr *e[3] = {NULL, NULL, NULL};
    int any = 0;
    for (int k = 0; k < 3; k++) {
        const char *t = q->listen_text[k];
        if (!t) continue;
        size_t n = strlen(t);
        if (!(e[k] = nl_parse_expr_string(o->d->arena, o->dg, ms_strndup(o->A, t + 1, n - 2), q->listen_loc[k])))
            return -1;
        any = 1;
    }
    if (any) ms_print_listen_expr(o->d, q, e);
    return 0;
}

/* gnucap's probes of elements (v, i and these): ngspice has none of them */
static int gnucap_probe(const char *n)
{
    static const char *const p[] = {"p", "pd", "ps", "f", "ev", "df", "nv", "eiv", "y", "r", "z", "zraw", "vin", "vo",
                                    "vou", "vout", "in", "input", "istamp", "ioffset", "ipassive", "iloss", NULL};
    for (int i = 0; p[i]; i++)
        if (!strcmp(n, p[i])) return 1;
    return 0;
}

/* ngspice's @name[quantity]: a quantity that the element's type offers
 * (msspice elements lists them), a column of its own name as an
 * expression's; name is the word as read, lower case, from s. */
static const ms_oexpr *element_quantity(oparse *o, int s, const char *name)
{
    const char *lb = strchr(name, '['), *rb = lb ? strchr(lb, ']') : NULL;
    if (!lb || lb == name + 1 || !rb || rb == lb + 1 || rb[1]) {
        fail(o, s, "'%s': an element's quantity is written @name[quantity], as @d1[xmax]", name);
        return NULL;
    }
    const char *args[2] = {ms_strndup(o->A, name + 1, (size_t)(lb - name - 1)),
                           ms_strndup(o->A, lb + 1, (size_t)(rb - lb - 1))};
    ms_loc argloc[2] = {*loc_at(o, s + 1), *loc_at(o, s + (int)(lb - name) + 1)};
    ms_print *q = ms_print_bind(o->d, "@", args, argloc, 2, loc_at(o, s), o->dg);
    if (!q) { o->err = 3; return NULL; }
    o->single = 0;
    ms_oexpr *e = node(o, MS_OX_Q, NULL, NULL);
    e->q = q;
    e->cplx = q->part == MS_PART_CPLX;
    return e;
}

static const ms_oexpr *primary(oparse *o)
{
    blanks(o);
    int s = o->pos;
    if (at(o) == '(') {
        o->pos++;
        const ms_oexpr *e = sum(o);
        blanks(o);
        if (at(o) != ')') { fail(o, s, "missing ')' after '%s'", "("); return NULL; }
        o->pos++;
        o->single = 0;
        return e;
    }
    while (namech(at(o))) o->pos++;
    if (o->pos == s) {
        fail(o, s, at(o) ? "expected an output quantity such as v(node), found '%s'" : "an output quantity such as v(node) is missing%s",
             at(o) ? (char[]){at(o), 0} : "");
        return NULL;
    }
    char *word = ms_strndup(o->A, o->t.s + s, (size_t)(o->pos - s));
    /* 1e-3 and 2.5E+4: the exponent's sign is the number's */
    if ((isdigit((unsigned char)word[0]) || word[0] == '.') && (at(o) == '-' || at(o) == '+') &&
        (word[o->pos - s - 1] == 'e' || word[o->pos - s - 1] == 'E') && isdigit((unsigned char)o->t.s[o->pos + 1])) {
        o->pos++;
        while (namech(at(o))) o->pos++;
        word = ms_strndup(o->A, o->t.s + s, (size_t)(o->pos - s));
    }
    char *name = ms_strlower(o->A, word);
    if (name[0] == '@') return element_quantity(o, s, name);
    double v;
    const char *trap;
    if (at(o) != '(') {
        o->single = 0;
        if (ms_parse_number(word, &v, &trap) == 1) {
            ms_oexpr *e = node(o, MS_OX_NUM, NULL, NULL);
            e->num = v;
            return e;
        }
        /* a bare name is a node's voltage (ngspice's vectors are named by node) */
        if (ms_design_find_node(o->d, name) >= 0) {
            const char *args[1] = {name};
            ms_print *q = ms_print_bind(o->d, "v", args, loc_at(o, s), 1, loc_at(o, s), o->dg);
            if (!q) { o->err = 3; return NULL; }
            ms_oexpr *e = node(o, MS_OX_Q, NULL, NULL);
            e->q = q;
            e->cplx = 1;
            return e;
        }
        if (!strcmp(name, "frequency")) return node(o, MS_OX_FREQ, NULL, NULL);
        if (!strcmp(name, "pi")) {
            ms_oexpr *e = node(o, MS_OX_NUM, NULL, NULL);
            e->num = M_PI;
            return e;
        }
        const char *near = strlen(name) >= 2 ? ms_nearest(name, (const char *const *)o->d->nodes.v, o->d->nnodes) : NULL;
        if (near) ms_error(o->dg, loc_at(o, s), "no node '%s' in the circuit: did you mean '%s'?", name, near);
        else ms_error(o->dg, loc_at(o, s), "no node '%s' in the circuit", name);
        o->err = 3;
        return NULL;
    }
    int k0 = s;
    o->pos++;
    int real, fn = ms_oexpr_func(name, &real);
    if (fn >= 0 && ms_quantity_known(name)) {
        /* im(v1) is the current's magnitude, im(v(a)) the imaginary part (ngspice) */
        int p = o->pos;
        while (o->t.s[p] == ' ') p++;
        while (namech(o->t.s[p])) p++;
        while (o->t.s[p] == ' ') p++;
        if (o->t.s[p] != '(') fn = -1;
    }
    if (fn >= 0) {   /* a function of an expression */
        o->single = 0;
        int a0 = o->pos;
        const ms_oexpr *a = sum(o);
        if (!a) return NULL;
        blanks(o);
        if (at(o) != ')') { fail(o, k0, "missing ')' after '%s('", name); return NULL; }
        o->pos++;
        if (a->op == MS_OX_NUM && ms_design_find_node(o->d, ms_strlower(o->A, ms_strndup(o->A, o->t.s + a0, (size_t)(o->pos - 1 - a0)))) >= 0) {
            char *arg = ms_strndup(o->A, o->t.s + a0, (size_t)(o->pos - 1 - a0));
            ms_warning(o->dg, loc_at(o, s), "'%s(%s)' reads %s as a number, as ngspice does (a constant): gnucap's "
                       "%s(%s) of node %s is %s(v(%s))", name, arg, arg, name, arg, arg, name, arg);
        }
        ms_oexpr *e = node(o, MS_OX_FUNC, a, NULL);
        e->fn = fn;
        e->cplx = !real && (a->cplx || !strcmp(name, "j"));
        return e;
    }
    if (fn == -2) {
        fail(o, s, "'%s()' needs the whole sweep: msspice evaluates output expressions point by point", name);
        return NULL;
    }
    const char *args[64];
    ms_loc argloc[64];
    int na;
    if (!ms_quantity_known(name)) {
        if (gnucap_probe(name) && !quantity_args(o, name, k0, args, argloc, &na)) {
            ms_warning(o->dg, loc_at(o, s), "'%s(...)' is gnucap's probe of an element: ngspice has no such output (it "
                       "rejects the whole line), and msspice leaves it out", name);
            o->err = 2;
            return NULL;
        }
        ms_print_bind(o->d, name, NULL, loc_at(o, s), 0, loc_at(o, s), o->dg);   /* the error, with its did-you-mean */
        o->err = 3;
        return NULL;
    }
    if (!strcmp(name, "gd") || !strcmp(name, "egd")) {
        fail(o, s, "%s() takes a quantity and is an item of its own, as in gd(v(out))", name);
        return NULL;
    }
    if (quantity_args(o, name, k0, args, argloc, &na)) return NULL;
    if (na == 1 && !strcmp(args[0], "nodes") && name[0] == 'v' && ms_design_find_node(o->d, "nodes") < 0) {
        ms_warning(o->dg, loc_at(o, s), "'%s(nodes)' is gnucap's, every node's voltage: ngspice has no such output (it "
                   "rejects the whole line), and msspice leaves it out", name);
        o->err = 2;
        return NULL;
    }
    ms_print *q = ms_print_bind(o->d, name, args, argloc, na, loc_at(o, s), o->dg);
    if (!q) { o->err = 3; return NULL; }
    if (listen_exprs(o, q)) { o->err = 3; return NULL; }
    ms_oexpr *e = node(o, MS_OX_Q, NULL, NULL);
    e->q = q;
    e->cplx = q->part == MS_PART_CPLX;
    return e;
}

/* ^ and ** bind tighter than unary minus, right to left */
static const ms_oexpr *power(oparse *o)
{
    const ms_oexpr *a = primary(o);
    if (!a) return NULL;
    blanks(o);
    if (at(o) == '^' || (at(o) == '*' && o->t.s[o->pos + 1] == '*')) {
        o->pos += at(o) == '^' ? 1 : 2;
        o->single = 0;
        blanks(o);
        int neg = at(o) == '-';
        if (neg || at(o) == '+') o->pos++;
        const ms_oexpr *b = power(o);
        if (!b) return NULL;
        return node(o, MS_OX_POW, a, neg ? node(o, MS_OX_NEG, b, NULL) : b);
    }
    return a;
}

static const ms_oexpr *unary(oparse *o)
{
    blanks(o);
    if (at(o) == '-' || at(o) == '+') {
        int neg = at(o) == '-';
        o->pos++;
        o->single = 0;
        const ms_oexpr *a = unary(o);
        return a && neg ? node(o, MS_OX_NEG, a, NULL) : a;
    }
    return power(o);
}

static const ms_oexpr *product(oparse *o)
{
    const ms_oexpr *a = unary(o);
    for (;;) {
        if (!a) return NULL;
        blanks(o);
        char op = at(o);
        if ((op != '*' && op != '/') || o->t.s[o->pos + 1] == '*') return a;
        o->pos++;
        o->single = 0;
        const ms_oexpr *b = unary(o);
        if (!b) return NULL;
        a = node(o, op == '*' ? MS_OX_MUL : MS_OX_DIV, a, b);
    }
}

static const ms_oexpr *sum_terms(oparse *o)
{
    const ms_oexpr *a = product(o);
    for (;;) {
        if (!a) return NULL;
        blanks(o);
        char op = at(o);
        if (op != '+' && op != '-') return a;
        o->pos++;
        o->single = 0;
        const ms_oexpr *b = product(o);
        if (!b) return NULL;
        a = node(o, op == '+' ? MS_OX_ADD : MS_OX_SUB, a, b);
    }
}

/* as deep as the deck grammar's own expressions go, well inside the stack */
#define MAX_DEPTH 1000

static const ms_oexpr *sum(oparse *o)
{
    if (o->depth >= MAX_DEPTH) { fail(o, o->pos, "%s nested too deeply", "expression"); return NULL; }
    o->depth++;
    const ms_oexpr *a = sum_terms(o);
    o->depth--;
    return a;
}

/* The item that ends at character `end`: the index after its last item
 * (-1 if it ends inside one, which is reported). */
static int items_to(oparse *o, int start, int end)
{
    while (end > start && o->t.s[end - 1] == ' ') end--;
    int k = o->t.item[end > start ? end - 1 : start];
    if (end < o->t.n && o->t.item[end] == k && o->t.s[end] != ' ') {
        ms_error(o->dg, loc_at(o, end), "unexpected '%s' in an output quantity", (char[]){o->t.s[end], 0});
        return -1;
    }
    return k + 1;
}

ms_print *ms_read_quantity(ms_design *dsn, const nl_card *c, int *pi, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    int i = *pi;
    const nl_item *f = c->it[i];
    if (!nl_is_word(f) && f->k != NL_I_LPAREN) {
        ms_error(dg, &f->loc, "expected an output quantity such as v(node), found '%s'", nl_item_text(f));
        *pi = -1;
        return NULL;
    }
    /* gd(QUANTITY), egd(QUANTITY): the group delay of a complex quantity and its excess, items of their own */
    int excess = !strcasecmp(f->text, "egd");
    if ((excess || !strcasecmp(f->text, "gd")) && i + 1 < c->nit && c->it[i + 1]->k == NL_I_LPAREN) {
        const char *gn = excess ? "egd" : "gd";
        oparse o = {dsn, dg, A, c, {0}, 0, 0, 1};
        text_of(c, i + 2, A, &o.t);
        blanks(&o);
        int s = o.pos;
        while (namech(at(&o))) o.pos++;
        const char *g = ms_strlower(A, ms_strndup(A, o.t.s + s, (size_t)(o.pos - s)));
        const char *args[64];
        ms_loc argloc[64];
        int na;
        if (o.pos == s || at(&o) != '(') {
            ms_error(dg, &f->loc, "%s() takes a quantity, as in %s(v(out))", gn, gn);
            *pi = -1;
            return NULL;
        }
        int k0 = o.pos++;
        if (quantity_args(&o, g, k0, args, argloc, &na)) { *pi = -1; return NULL; }
        blanks(&o);
        if (at(&o) != ')') {
            ms_error(dg, &f->loc, "missing ')' after '%s('", gn);
            *pi = -1;
            return NULL;
        }
        o.pos++;
        *pi = items_to(&o, 0, o.pos);
        return *pi < 0 ? NULL : ms_print_bind_gd(dsn, g, args, argloc, na, &f->loc, dg, excess);
    }
    oparse o = {dsn, dg, A, c, {0}, 0, 0, 1};
    text_of(c, i, A, &o.t);
    const ms_oexpr *e = sum(&o);
    if (o.err) {
        /* past the item: to the next blank outside parentheses */
        int depth = 0;
        while (at(&o) && (depth || at(&o) != ' ')) depth += (at(&o) == '(') - (at(&o) == ')'), o.pos++;
        *pi = o.err >= 2 ? items_to(&o, 0, o.pos) : -1;   /* 2: left out, 3: an error of the item alone */
        return NULL;
    }
    *pi = items_to(&o, 0, o.pos);
    if (*pi < 0) return NULL;
    if (o.single && e->op == MS_OX_Q) return (ms_print *)e->q;   /* one quantity: named as it always was */
    /* the column: the item as written, lower case, without blanks */
    char *col = ms_alloc(A, (size_t)o.pos + 1);
    int n = 0;
    for (int k = 0; k < o.pos; k++)
        if (o.t.s[k] != ' ') col[n++] = (char)tolower((unsigned char)o.t.s[k]);
    col[n] = 0;
    return ms_print_expr(dsn, col, e, &f->loc);
}

/* SPICE2's plot limits after an item, "(0,80)" or "(-180, 180)": no
 * meaning for a table (ngspice's own line printer rejects them on a log
 * axis). The index after them, or i. */
static int plot_limits(const nl_card *c, int i)
{
    int k = i, nums = 0;
    if (k >= c->nit || c->it[k]->k != NL_I_LPAREN) return i;
    for (k++; k < c->nit && c->it[k]->k != NL_I_RPAREN; k++) {
        double v;
        const char *trap;
        if (c->it[k]->k == NL_I_COMMA) continue;
        if (!nl_is_word(c->it[k]) || ms_parse_number(c->it[k]->text, &v, &trap) != 1) return i;
        nums++;
    }
    return k < c->nit && nums >= 1 && nums <= 2 ? k + 1 : i;
}

/* .print [ac] item [,] item ...; .plot the same (a table here too).
 * Without an analysis type the quantities are AC's (ngspice prints them
 * for the analysis run); a line for another analysis is ignored. */
static void read_print(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    static const char *const other[] = {"tran", "dc", "op", "noise", "disto", "tf", "pz", "sens", "sp", NULL};
    int i = 0, plot = !strcasecmp(c->dot, ".plot");
    /* "ac(" is a function of the item; "ac (v(2))" the analysis type and an item */
    if (c->nit >= 1 && nl_is_word(c->it[0]) &&
        !(1 < c->nit && c->it[1]->k == NL_I_LPAREN && c->it[1]->loc.line == c->it[0]->loc.line &&
          c->it[1]->loc.col == c->it[0]->loc.col + (int)strlen(c->it[0]->text))) {
        for (int k = 0; other[k]; k++)
            if (!strcasecmp(c->it[0]->text, other[k])) {
                ms_warning(dg, &c->it[0]->loc, "'%s %s' is ignored: msspice runs AC analysis only", c->dot, c->it[0]->text);
                return;
            }
        if (!strcasecmp(c->it[0]->text, "ac")) i = 1;
    }
    if (i >= c->nit) { ms_error(dg, &c->loc, "'%s' needs at least one output quantity, as v(out)", c->dot); return; }
    /* ngspice 39 reads a first item in parentheses as the analysis type, and
     * ignores a line none of whose items names a vector outside parentheses */
    if (c->it[i]->k == NL_I_LPAREN) {
        int plain = 0, depth = 0;
        for (int k = i; k < c->nit && !plain; k++) {
            depth += (c->it[k]->k == NL_I_LPAREN) - (c->it[k]->k == NL_I_RPAREN);
            plain = depth == 0 && nl_is_word(c->it[k]);
        }
        if (!i || !plain) {
            ms_warning(dg, &c->it[i]->loc, "the line is ignored, as ngspice 39 ignores it: %s (write the item without its "
                       "outer parentheses, or after another)",
                       !i ? "without an analysis type, it reads a first item in parentheses as the type"
                          : "no item names a vector outside parentheses (\"no nodes given\")");
            return;
        }
    }
    while (i < c->nit) {
        if (c->it[i]->k == NL_I_COMMA) { i++; continue; }   /* ngspice accepts commas between items */
        ms_print *p = ms_read_quantity(dsn, c, &i, dg);
        if (i < 0) return;
        if (p) ms_print_add(dsn, p, 1);
        if (plot) i = plot_limits(c, i);
    }
}

const ms_dot ms_dot_print = {".print", MS_DOT_AFTER_ELEMENTS, 1, 0, read_print};
const ms_dot ms_dot_plot = {".plot", MS_DOT_AFTER_ELEMENTS, 1, 0, read_print};
