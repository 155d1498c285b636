/* .meas ac NAME ...: ngspice's measurements of an AC sweep (ngspice manual,
 * chapter on .meas; the rules as ngspice 39 computes them are in
 * docs/meas.md), plus STD, MEAN, MAXAT and MINAT for loudspeaker figures:
 *
 *   FIND q AT=x                   q at x, interpolated linearly in frequency
 *   FIND q WHEN cond              q where cond holds
 *   WHEN cond                     the frequency where cond holds
 *     cond: q=val | q=q2, [RISE=n | FALL=n | CROSS=n | LAST], [FROM=f1] [TO=f2] [TD=t]
 *   MAX MIN PP AVG MAXAT MINAT MEAN STD q [FROM=f1] [TO=f2]   over the band's points
 *   RMS INTEG q [FROM=f1] [TO=f2]  over the band, its ends interpolated
 *   TRIG q VAL=v1 count | TRIG AT=x   TARG q VAL=v2 count | TARG AT=x   targ - trig
 *   PARAM=expr                    an expression of measures and parameters
 *
 * q is any .print quantity (v() and i() give their real part, as ngspice's).
 * Values (val, AT, FROM, TO, PARAM) are expressions of the deck's top-level
 * parameters and of other measures, which are computed when first needed:
 * `WHEN spl(front)=ref-3` after `ref MAX spl(front)` is a -3 dB point. A
 * measure that cannot be found is empty and warned about, never a number. */
#include "meas.h"
#include "../util/units.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../core/quantity.h"
#include "../util/sivalue.h"
#include "../util/xalloc.h"
#include "dots.h"
#include "target.h"
#include "print.h"
#include "step.h"

typedef enum {
    K_FIND_AT, K_FIND_WHEN, K_WHEN, K_MAX, K_MIN, K_MAXAT, K_MINAT, K_PP, K_AVG, K_MEAN, K_STD, K_RMS, K_INTEG,
    K_TRIGTARG, K_PARAM, K_DEV, K_DEVMAX
} mkind;

enum { D_CROSS, D_RISE, D_FALL };
#define LAST (-1)                /* count: the last crossing */

/* A crossing condition, or a fixed frequency (AT=). */
typedef struct cond {
    const ms_print *q, *q2;      /* q = q2, or q = val */
    const ms_expr *val, *at;
    int dir, n;                  /* n = 0: the first of either direction */
    const ms_expr *from, *to;
    ms_loc loc;
} cond;

typedef struct measure {
    const char *name;
    ms_loc loc;
    mkind k;
    const ms_print *q;           /* FIND, and the band functions */
    const ms_expr *at, *from, *to, *param;
    cond w, trig, targ;          /* WHEN (FIND..WHEN), TRIG/TARG */
    int target, wtarget;         /* DEV, DEVMAX: the target and the weights' target (-1: none) */
    const ms_expr *weight;       /* DEV, DEVMAX: WEIGHT= an expression of freq (NULL: 1, or wtarget's) */
} measure;

typedef struct ms_measset { ms_vec m; int lt_noted; } ms_measset;

static const struct { const char *word; mkind k; } funcs[] = {
    {"find", K_FIND_AT}, {"when", K_WHEN}, {"max", K_MAX}, {"min", K_MIN}, {"maxat", K_MAXAT}, {"max_at", K_MAXAT},
    {"minat", K_MINAT}, {"min_at", K_MINAT}, {"pp", K_PP}, {"avg", K_AVG}, {"mean", K_MEAN}, {"std", K_STD},
    {"rms", K_RMS}, {"integ", K_INTEG}, {"trig", K_TRIGTARG}, {"param", K_PARAM}, {"dev", K_DEV},
    {"devmax", K_DEVMAX},
};

/* ------------------------------------------------------------ reading */

typedef struct reader { ms_design *d; const nl_card *c; int i; ms_diag *dg; } reader;

static int at_end(const reader *r) { return r->i >= r->c->nit; }
static const nl_item *cur(const reader *r) { return r->c->it[r->i]; }
static int is_word(const reader *r, const char *w) { return !at_end(r) && nl_is_word(cur(r)) && !strcasecmp(cur(r)->text, w); }

/* LTspice's forms of .meas that ngspice 39 rejects: one note a deck */
static void lt_form(reader *r, const ms_loc *loc, const char *what)
{
    if (r->d->meas->lt_noted++) return;
    ms_note(r->dg, loc, "%s is LTspice's form of .meas, which ngspice 39 rejects: msspice reads it as LTspice does, "
            "and every LTspice form of the deck's measures", what);
}

/* A value written as a bare expression (1/sqrt(2), 2*25): LTspice
 * evaluates it, and so does ngspice 39 when it starts with a name (b*2);
 * starting with a number, ngspice reads that number only. */
static void bare_value(reader *r, int from, int to)
{
    if (to - from == 1 && r->c->it[from]->k == NL_I_EXPR) return;   /* {...} or '...' */
    double v;
    const char *trap;
    const char *text = "";
    for (int k = from; k < to; k++) text = ms_sprintf(r->d->arena, "%s%s", text, nl_item_text(r->c->it[k]));
    if (ms_parse_number(text, &v, &trap) == 1) return;
    /* starting with a name (b*2, sqrt(hh)/2), ngspice evaluates it as well */
    const char *t0 = text + strspn(text, "+-");
    if (isalpha((unsigned char)*t0) || *t0 == '_') return;
    /* ngspice's reading: the number the text starts with (1 of 1/sqrt(2)) */
    size_t n = strspn(text, "+-");
    n += strcspn(text + n, "+-*/^(),");
    while (n > 0 && (text[n - 1] == 'e' || text[n - 1] == 'E') && (text[n] == '+' || text[n] == '-'))
        n += 1 + strcspn(text + n + 1, "+-*/^(),");   /* 1e-3*x: the exponent's sign */
    char *lead = ms_strndup(r->d->arena, text, n);
    if (n && ms_parse_number(lead, &v, &trap) == 1)
        ms_warning(r->dg, &r->c->it[from]->loc, "'%s' is a bare expression: msspice evaluates it as LTspice does, where "
                   "ngspice 39 reads its leading number %s only (write {%s} for the same value in both)", text, lead, text);
    else
        ms_warning(r->dg, &r->c->it[from]->loc, "'%s' is a bare expression: msspice evaluates it as LTspice does, where "
                   "ngspice 39 reads no number (write {%s} for the same value in both)", text, text);
}

static const ms_print *quantity(reader *r)
{
    if (at_end(r)) { ms_error(r->dg, &r->c->loc, "'.meas': an output quantity such as vdb(out) is missing"); return NULL; }
    const ms_loc at = cur(r)->loc;
    ms_print *p = ms_read_quantity(r->d, r->c, &r->i, r->dg);
    if (!p) { r->i = -1; return NULL; }
    if (p->ox) lt_form(r, &at, ms_sprintf(r->d->arena, "the measured expression '%s' (ngspice 39: no such vector)", p->col));
    return ms_print_add_measured(r->d, p);
}

/* A word the lexer kept whole as one value (132cm2, 1kz) checked against
 * unit (NULL: none to hold it to): a unit word after a number is an error
 * with the SI spelling (AT=1kz), as on a Y-device. */
static int unit_ok(reader *r, int from, int to, const char *key, const char *unit)
{
    const nl_item *v = r->c->it[from];
    return !unit || to != from + 1 || !nl_is_word(v) || ms_si_text(r->dg, &v->loc, key, v->text, unit) >= 0;
}

/* KEY=value, or LTspice's KEY value, at the reader: the value as an
 * expression (r moves past it), held to unit. */
static const ms_expr *key_value(reader *r, const nl_item **key, const char *unit)
{
    *key = cur(r);
    int eq = r->i + 1 < r->c->nit && r->c->it[r->i + 1]->k == NL_I_EQ;
    if (r->i + 1 + eq >= r->c->nit || (!eq && !nl_is_value(r->c->it[r->i + 1]))) {
        ms_error(r->dg, &(*key)->loc, "'%s' needs a value: write %s=VALUE", (*key)->text, (*key)->text);
        return NULL;
    }
    if (!eq) lt_form(r, &(*key)->loc, ms_sprintf(r->d->arena, "'%s' without '='", (*key)->text));
    r->i += 1 + eq;
    int from = r->i;
    const ms_expr *e = nl_items_expr(r->c, &r->i, r->d->arena, r->dg);
    if (e && !unit_ok(r, from, r->i, ms_strlower(r->d->arena, (*key)->text), unit)) return NULL;
    if (e && strcasecmp((*key)->text, "param")) bare_value(r, from, r->i);
    return e;
}

const ms_ptable ms_meas_args[] = {
    {.name = "at", .type = MS_P_REAL, .unit = "Hz", .pos = -1, .help = "frequency of FIND ... AT=, as FROM= and TO="},
    {.name = "val", .type = MS_P_REAL, .unit = "", .pos = -1,
     .help = "level of a crossing, in the quantity's unit (dB for spl, ohm for zm, ...)"},
    {.name = "from", .type = MS_P_REAL, .unit = "Hz", .pos = -1, .help = "start of the band a measure looks in"},
    {.name = "to", .type = MS_P_REAL, .unit = "Hz", .pos = -1, .help = "end of the band a measure looks in"},
    {.name = "td", .type = MS_P_REAL, .unit = "s", .pos = -1, .help = "a delay (transient; no effect in AC)"},
    {.name = "rise", .type = MS_P_INT, .unit = "", .pos = -1, .help = "the Nth rising crossing (or LAST)"},
    {.name = "fall", .type = MS_P_INT, .unit = "", .pos = -1, .help = "the Nth falling crossing (or LAST)"},
    {.name = "cross", .type = MS_P_INT, .unit = "", .pos = -1, .help = "the Nth crossing either way (or LAST)"},
    {NULL},
};

/* LTspice writes FROM, TO, AT, VAL and the counts without '=' too. */
static int is_key(const reader *r)
{
    if (nl_is_key(r->c, r->i)) return 1;
    for (const ms_ptable *k = ms_meas_args; k->name; k++)
        if (is_word(r, k->name) && r->i + 1 < r->c->nit && nl_is_value(r->c->it[r->i + 1])) return 1;
    return 0;
}

/* A crossing's count (RISE=, FALL=, CROSS=, LAST) given before: one is the most. */
static int count_twice(reader *r, const cond *c, const nl_item *it)
{
    if (!c->n) return 0;
    ms_error(r->dg, &it->loc, "'%s': the crossing is given twice (one of RISE=, FALL=, CROSS= or LAST)", it->text);
    return 1;
}

/* The options after a condition or a band: RISE/FALL/CROSS=n|LAST, LAST,
 * FROM=, TO=, TD= (no effect in AC), and VAL= where allowed; each once.
 * at: the AT= read before them (NULL: none). */
static int options(reader *r, cond *c, const ms_expr **from, const ms_expr **to, const ms_expr **val, int counts,
                   const ms_expr *at)
{
    while (!at_end(r)) {
        const nl_item *it = cur(r);
        if (!nl_is_word(it)) { ms_error(r->dg, &it->loc, "unexpected '%s' in .meas", nl_item_text(it)); return -1; }
        if (is_word(r, "targ")) return 0;
        if (counts && !strcasecmp(it->text, "last") && !nl_is_key(r->c, r->i)) {
            if (count_twice(r, c, it)) return -1;
            c->n = LAST;
            r->i++;
            continue;
        }
        if (!is_key(r)) {
            ms_error(r->dg, &it->loc, "unexpected '%s' in .meas: options are written KEY=VALUE", it->text);
            return -1;
        }
        const char *k = it->text;
        int dir = !strcasecmp(k, "rise") ? D_RISE : !strcasecmp(k, "fall") ? D_FALL : !strcasecmp(k, "cross") ? D_CROSS : -1;
        int eq = nl_is_key(r->c, r->i);
        if (dir >= 0 && counts) {
            const nl_item *v = r->i + 1 + eq < r->c->nit ? r->c->it[r->i + 1 + eq] : NULL;
            if (!v) { ms_error(r->dg, &it->loc, "'%s' needs a value: write %s=VALUE", k, k); return -1; }
            if (count_twice(r, c, it)) return -1;
            if (!eq) lt_form(r, &it->loc, ms_sprintf(r->d->arena, "'%s' without '='", k));
            c->dir = dir;
            if (nl_is_word(v) && !strcasecmp(v->text, "last")) c->n = LAST;
            else {
                char *end;
                long n = strtol(v->text ? v->text : "", &end, 10);
                if (!nl_is_word(v) || *end || n < 1 || n > 1000000000) {
                    ms_error(r->dg, &v->loc, "%s= takes a positive whole number or LAST, found '%s'", k, nl_item_text(v));
                    return -1;
                }
                c->n = (int)n;
            }
            r->i += 2 + eq;
            continue;
        }
        const nl_item *key;
        const ms_expr **slot = !strcasecmp(k, "from") && from ? from : !strcasecmp(k, "to") && to ? to
                             : !strcasecmp(k, "val") && val ? val : NULL;
        if (!strcasecmp(k, "td")) { if (!key_value(r, &key, "s")) return -1; continue; }   /* a delay: no meaning in AC */
        if (!strcasecmp(k, "at")) {
            if (at) ms_error(r->dg, &it->loc, "'%s' is given twice", k);
            else ms_error(r->dg, &it->loc, "'%s' has no place here: AT= follows FIND's quantity, or opens TRIG or TARG", k);
            return -1;
        }
        if (slot && *slot) { ms_error(r->dg, &it->loc, "'%s' is given twice", k); return -1; }
        if (!slot) {
            const ms_ptable *tab = ms_meas_args;
            char hint[80];
            const char *lk = ms_strlower(r->d->arena, k);
            ms_error(r->dg, &it->loc, "unknown .meas option '%s'%s", k,
                     ms_ptable_find(tab, lk) ? "" : ms_ptable_hint(&tab, 1, lk, hint, sizeof hint));
            return -1;
        }
        if (!(*slot = key_value(r, &key, slot == val ? (c->q ? ms_print_unit(c->q) : NULL) : "Hz"))) return -1;
    }
    return 0;
}

/* q=val or q=q2, then options. */
static int condition(reader *r, cond *c)
{
    c->loc = at_end(r) ? r->c->loc : cur(r)->loc;
    if (!(c->q = quantity(r))) return -1;
    if (at_end(r) || cur(r)->k != NL_I_EQ) {
        ms_error(r->dg, &c->loc, "a condition is written QUANTITY=VALUE, as vdb(out)=-3");
        return -1;
    }
    r->i++;
    if (at_end(r)) { ms_error(r->dg, &c->loc, "a value is missing after '='"); return -1; }
    const nl_item *v = cur(r);
    int real;
    /* another quantity, or an expression of parameters and measures (LTspice: 1/sqrt(2), vmax/sqrt(2)) */
    if (nl_is_word(v) && r->i + 1 < r->c->nit && r->c->it[r->i + 1]->k == NL_I_LPAREN &&
        (ms_quantity_known(ms_strlower(r->d->arena, v->text)) || ms_oexpr_func(ms_strlower(r->d->arena, v->text), &real) >= 0)) {
        if (!(c->q2 = quantity(r))) return -1;
    } else {
        int from = r->i;
        if (!(c->val = nl_items_expr(r->c, &r->i, r->d->arena, r->dg))) return -1;
        if (!unit_ok(r, from, r->i, "value", ms_print_unit(c->q))) return -1;
        bare_value(r, from, r->i);
    }
    return options(r, c, &c->from, &c->to, NULL, 1, NULL);
}

/* One side of TRIG/TARG: q VAL=v count, or AT=x. */
static int side(reader *r, cond *c, const char *what)
{
    c->loc = at_end(r) ? r->c->loc : cur(r)->loc;
    if (is_word(r, "at")) {
        const nl_item *key;
        return (c->at = key_value(r, &key, "Hz")) ? options(r, c, NULL, NULL, NULL, 0, c->at) : -1;
    }
    if (!(c->q = quantity(r))) return -1;
    if (options(r, c, &c->from, &c->to, &c->val, 1, NULL)) return -1;
    if (!c->val) { ms_error(r->dg, &c->loc, "%s needs VAL=", what); return -1; }
    if (!c->n) { ms_error(r->dg, &c->loc, "%s needs RISE=, FALL=, CROSS= or LAST (or AT=)", what); return -1; }
    return 0;
}

/* DEV q TARGET=NAME [FROM=f1] [TO=f2] [WEIGHT={expr}|WEIGHT=NAME] */
static int deviation(reader *r, measure *m)
{
    m->target = m->wtarget = -1;
    if (!(m->q = quantity(r))) return -1;
    while (!at_end(r)) {
        const nl_item *it = cur(r);
        if (!nl_is_key(r->c, r->i)) {
            ms_error(r->dg, &it->loc, "unexpected '%s' in .meas: DEV takes TARGET=, FROM=, TO= and WEIGHT=", nl_item_text(it));
            return -1;
        }
        const char *k = it->text;
        const nl_item *v = r->i + 2 < r->c->nit ? r->c->it[r->i + 2] : NULL;
        if (!strcasecmp(k, "target") || (!strcasecmp(k, "weight") && v && nl_is_word(v) &&
                                         ms_target_find(r->d, ms_strlower(r->d->arena, v->text)) >= 0)) {
            if (!v || !nl_is_word(v)) { ms_error(r->dg, &it->loc, "'%s' needs the name of a .target", k); return -1; }
            int t = ms_target_find(r->d, ms_strlower(r->d->arena, v->text));
            if (t < 0) { ms_error(r->dg, &v->loc, "no .target '%s'", v->text); return -1; }
            if (!strcasecmp(k, "target")) m->target = t;
            else m->wtarget = t;
            r->i += 3;
            continue;
        }
        const nl_item *key;
        const ms_expr **slot = !strcasecmp(k, "from") ? &m->from : !strcasecmp(k, "to") ? &m->to
                             : !strcasecmp(k, "weight") ? &m->weight : NULL;
        if (!slot) { ms_error(r->dg, &it->loc, "unknown option '%s' of DEV (TARGET=, FROM=, TO=, WEIGHT=)", k); return -1; }
        if (!(*slot = key_value(r, &key, slot == &m->weight ? NULL : "Hz"))) return -1;
        if (slot == &m->weight && ms_freq_expr_check(r->d, m->weight, r->dg)) return -1;
    }
    if (m->target < 0) { ms_error(r->dg, &m->loc, "measure '%s': DEV needs TARGET=NAME, a .target", m->name); return -1; }
    return 0;
}

static int is_ident(const char *s)
{
    if (!(*s == '_' || (*s >= 'a' && *s <= 'z'))) return 0;
    for (; *s; s++)
        if (!(*s == '_' || (*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9'))) return 0;
    return 1;
}

int ms_meas_add_param(ms_design *dsn, const char *name, const ms_expr *e, ms_loc loc, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (!dsn->meas) dsn->meas = ms_alloc(A, sizeof *dsn->meas);
    for (int i = 0; i < dsn->meas->m.n; i++)
        if (!strcmp(((measure *)dsn->meas->m.v[i])->name, name)) {
            ms_error(dg, &loc, "measure '%s' is defined twice", name);
            return -1;
        }
    measure *m = ms_alloc(A, sizeof *m);
    m->name = ms_strdup(A, name);
    m->loc = loc;
    m->k = K_PARAM;
    m->param = e;
    ms_vec_push(A, &dsn->meas->m, m);
    return dsn->meas->m.n - 1;
}

static void read_meas(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    static const char *const analyses[] = {"ac", "dc", "tran", "op", "tf", "noise", "sp", "disto", "pz", "sens", NULL};
    int b = 1;   /* the name's item: LTspice leaves the analysis out (".meas f3 WHEN ...") */
    if (c->nit < 1 || !nl_is_word(c->it[0])) { ms_error(dg, &c->loc, "'%s' needs an analysis type: %s ac NAME ...", c->dot, c->dot); return; }
    int known = 0;
    for (int k = 0; analyses[k]; k++) known |= !strcasecmp(c->it[0]->text, analyses[k]);
    if (!known && c->nit >= 2 && nl_is_word(c->it[1]))
        for (size_t j = 0; j < sizeof funcs / sizeof funcs[0]; j++)
            if (!strcasecmp(c->it[1]->text, funcs[j].word)) b = 0;
    if (b && strcasecmp(c->it[0]->text, "ac")) {
        if (known) ms_warning(dg, &c->it[0]->loc, "'%s %s' is ignored: msspice runs AC analysis only", c->dot, c->it[0]->text);
        else ms_error(dg, &c->it[0]->loc, "'%s' needs an analysis type: %s ac NAME ...", c->dot, c->dot);
        return;
    }
    if (c->nit < b + 1 || !nl_is_word(c->it[b]) || !is_ident(ms_strlower(A, c->it[b]->text))) {
        ms_error(dg, c->nit >= b + 1 ? &c->it[b]->loc : &c->loc, "'%s ac' needs a measure name (letters, digits and _)", c->dot);
        return;
    }
    if (!dsn->meas) dsn->meas = ms_alloc(A, sizeof *dsn->meas);
    if (!b) {
        reader r0 = {dsn, c, 0, dg};
        lt_form(&r0, &c->it[0]->loc, "a .meas without its analysis type");
    }
    measure *m = ms_alloc(A, sizeof *m);
    m->name = ms_strlower(A, c->it[b]->text);
    m->loc = c->it[b]->loc;
    for (int i = 0; i < dsn->meas->m.n; i++)
        if (!strcmp(((measure *)dsn->meas->m.v[i])->name, m->name)) {
            ms_error(dg, &m->loc, "measure '%s' is defined twice", m->name);
            ms_note(dg, &((measure *)dsn->meas->m.v[i])->loc, "first defined here");
            return;
        }
    if (c->nit < b + 2 || !nl_is_word(c->it[b + 1])) {
        ms_error(dg, &c->loc, "measure '%s' needs a function: FIND, WHEN, MAX, MIN, PP, AVG, RMS, INTEG, TRIG, PARAM, ...", m->name);
        return;
    }
    const nl_item *fw = c->it[b + 1];
    int k = -1;
    for (size_t j = 0; j < sizeof funcs / sizeof funcs[0]; j++)
        if (!strcasecmp(fw->text, funcs[j].word)) k = (int)funcs[j].k;
    if (k < 0) {
        ms_error(dg, &fw->loc, "unknown .meas function '%s' (FIND, WHEN, MAX, MIN, MAXAT, MINAT, PP, AVG, MEAN, STD, RMS, INTEG, "
                 "TRIG/TARG, DEV, DEVMAX, PARAM)", fw->text);
        return;
    }
    m->k = (mkind)k;
    reader r = {dsn, c, b + 2, dg};
    int bad = 0;
    switch (m->k) {
    case K_PARAM: {
        const nl_item *key;
        r.i = b + 1;   /* PARAM=expr, and LTspice's PARAM {expr} */
        if (!(m->param = key_value(&r, &key, NULL))) bad = 1;
        break;
    }
    case K_FIND_AT:
        if (!(m->q = quantity(&r))) { bad = 1; break; }
        if (is_word(&r, "at")) {
            const nl_item *key;
            const ms_expr *from = NULL, *to = NULL;
            if (!(m->at = key_value(&r, &key, "Hz")) || options(&r, &m->w, &from, &to, NULL, 0, m->at)) bad = 1;
            else if (from || to) ms_warning(dg, &m->loc, "measure '%s': FROM and TO have no effect on FIND ... AT=", m->name);
        } else if (is_word(&r, "when")) {
            m->k = K_FIND_WHEN;
            r.i++;
            bad = condition(&r, &m->w) != 0;
        } else {
            ms_error(dg, at_end(&r) ? &fw->loc : &cur(&r)->loc, "FIND %s needs AT=x or WHEN condition", m->q->col);
            bad = 1;
        }
        break;
    case K_WHEN: bad = condition(&r, &m->w) != 0; break;
    case K_TRIGTARG:
        if (side(&r, &m->trig, "TRIG")) { bad = 1; break; }
        if (!is_word(&r, "targ")) { ms_error(dg, &c->loc, "measure '%s': TRIG needs a TARG", m->name); bad = 1; break; }
        r.i++;
        bad = side(&r, &m->targ, "TARG") != 0;
        break;
    case K_DEV: case K_DEVMAX: bad = deviation(&r, m) != 0; break;
    default:
        if (!(m->q = quantity(&r)) || options(&r, &m->w, &m->from, &m->to, NULL, 0, NULL)) bad = 1;
    }
    if (!bad && r.i >= 0 && !at_end(&r)) {
        ms_error(dg, &cur(&r)->loc, "unexpected '%s' in .meas", nl_item_text(cur(&r)));
        bad = 1;
    }
    if (!bad) ms_vec_push(A, &dsn->meas->m, m);
}

/* Every name in the measures' expressions is a measure, a top-level
 * parameter or pi; no measure depends on itself. */
typedef struct names {
    const ms_design *d;
    ms_diag *dg;
    int *deps, ndeps, cap;       /* the measures a measure reads */
} names;

static int find_measure(const ms_measset *S, const char *name)
{
    for (int i = 0; i < S->m.n; i++)
        if (!strcmp(((const measure *)S->m.v[i])->name, name)) return i;
    return -1;
}

static void visit_name(const ms_expr *var, void *ctx)
{
    names *nm = ctx;
    int j = find_measure(nm->d->meas, var->name);
    if (j >= 0) {
        if (nm->ndeps == nm->cap) {
            nm->cap = nm->cap ? 2 * nm->cap : 8;
            nm->deps = ms_xrealloc(nm->deps, (size_t)nm->cap * sizeof *nm->deps);
        }
        nm->deps[nm->ndeps++] = j;
    } else if (ms_scope_resolve(nm->d->global, var->name) < 0 && strcmp(var->name, "pi"))
        ms_error(nm->dg, &var->loc, "undefined parameter '%s' (not a measure, not a top-level .param)", var->name);
}

/* Every expression of a measure (NULL where absent): NEXPR of them. */
#define NEXPR 15
static void exprs_of(const measure *m, const ms_expr **all)
{
    const ms_expr *e[NEXPR] = {m->at, m->from, m->to, m->param, m->w.val, m->w.from, m->w.to, m->trig.val,
                               m->trig.at, m->trig.from, m->trig.to, m->targ.val, m->targ.at, m->targ.from, m->targ.to};
    memcpy(all, e, sizeof e);
}

static void visit_exprs(const measure *m, names *nm)
{
    const ms_expr *all[NEXPR];
    exprs_of(m, all);
    for (int i = 0; i < NEXPR; i++)
        if (all[i]) ms_expr_vars(all[i], visit_name, nm);
}

int ms_meas_reads(const ms_design *dsn, int slot)
{
    for (int i = 0; i < ms_meas_count(dsn); i++) {
        const ms_expr *all[NEXPR];
        const measure *m = dsn->meas->m.v[i];
        exprs_of(m, all);
        for (int k = 0; k < NEXPR; k++)
            if (all[k] && ms_expr_reads(all[k], dsn->global, slot)) return 1;
        if (m->weight && ms_expr_reads(m->weight, dsn->global, slot)) return 1;
    }
    return ms_target_reads(dsn, slot);
}

static int uses_ref(const ms_expr *e, const ms_scope *s, int depth);

int ms_meas_uses_ref(const ms_design *dsn)
{
    for (int i = 0; i < ms_meas_count(dsn); i++) {
        const ms_expr *all[NEXPR];
        exprs_of(dsn->meas->m.v[i], all);
        for (int k = 0; k < NEXPR; k++)
            if (uses_ref(all[k], dsn->global, 0)) return 1;
    }
    return 0;
}

/* Depth-first: 1 if a path from i comes back to a measure on the path. */
static int on_cycle(const names *dep, int i, unsigned char *color)
{
    if (color[i] == 1) return 1;
    if (color[i] == 2) return 0;
    color[i] = 1;
    for (int j = 0; j < dep[i].ndeps; j++)
        if (on_cycle(dep, dep[i].deps[j], color)) return 1;
    color[i] = 2;
    return 0;
}

static void finish_meas(ms_design *dsn, ms_diag *dg)
{
    const ms_measset *S = dsn->meas;
    if (!S) return;
    int n = S->m.n;
    names *dep = ms_xcalloc((size_t)n + 1, sizeof *dep);
    for (int i = 0; i < n; i++) {
        dep[i] = (names){dsn, dg, NULL, 0, 0};
        visit_exprs(S->m.v[i], &dep[i]);
    }
    for (int i = 0; i < n; i++) {
        const measure *m = S->m.v[i];
        int slot = ms_scope_find_local(dsn->global, m->name);
        if (slot >= 0 && ms_step_is_stepped(dsn, slot))
            ms_error(dg, &m->loc, "measure '%s' has the name of a stepped parameter (the measure file would hold two '%s' columns)",
                     m->name, m->name);
        else if (slot >= 0)
            ms_warning(dg, &m->loc, "measure '%s' has the name of a .param: in measures and PARAM= expressions '%s' is the measure",
                       m->name, m->name);
    }
    unsigned char *color = ms_xcalloc((size_t)n + 1, 1);
    for (int i = 0; i < n; i++) {
        memset(color, 0, (size_t)n);
        if (on_cycle(dep, i, color)) {
            const measure *m = S->m.v[i];
            ms_error(dg, &m->loc, "measure '%s' is defined in terms of itself", m->name);
        }
    }
    ms_free(color);
    for (int i = 0; i < n; i++) ms_free(dep[i].deps);
    ms_free(dep);
}

const ms_dot ms_dot_meas = {".meas", MS_DOT_AFTER_ELEMENTS, 3, 0, read_meas, finish_meas};
const ms_dot ms_dot_measure = {".measure", MS_DOT_AFTER_ELEMENTS, 3, 0, read_meas, finish_meas};

int ms_meas_count(const ms_design *dsn) { return dsn->meas ? dsn->meas->m.n : 0; }


const char *ms_meas_name(const ms_design *dsn, int i) { return ((const measure *)dsn->meas->m.v[i])->name; }

/* ------------------------------------------------------------ evaluation */

enum { S_NEW, S_BUSY, S_DONE, S_FAILED };

typedef struct mctx {
    const ms_design *d;
    const ms_values *v;
    const ms_result *r;
    const char *label;
    ms_diag *dg;
    ms_eval ev;
    double *out;
    unsigned char *state;
    const double *f;
    int n;
    const char *missing;         /* the measure without a value that the last expression read */
    const double *ref;           /* the reference design's measures (NULL: this run is the reference) */
    int (*prev_call)(const void *, struct ms_eval *, const ms_expr *, double *);   /* the evaluator's own functions */
    const void *prev_ctx;
} mctx;

static void measure_one(mctx *x, int i);

static int lookup(void *ctx, const char *name, double *out)
{
    mctx *x = ctx;
    const ms_measset *S = x->d->meas;
    for (int i = 0; i < S->m.n; i++)
        if (!strcmp(((const measure *)S->m.v[i])->name, name)) {
            if (x->state[i] == S_BUSY) {
                ms_error(x->dg, &((const measure *)S->m.v[i])->loc, "measure '%s' is defined in terms of itself", name);
                x->state[i] = S_FAILED;
                return -1;
            }
            measure_one(x, i);
            if (x->state[i] != S_DONE) { x->missing = name; return -1; }
            *out = x->out[i];
            return 0;
        }
    return 1;
}

/* ref(NAME): measure NAME of the reference design, the deck's own values
 * run once; in that run itself, the measure's own value. */
static int meas_call(const void *ctx, ms_eval *ev, const ms_expr *call, double *out)
{
    mctx *x = (mctx *)ctx;      /* the measuring run (cctx of ms_meas_eval's evaluator) */
    if (strcmp(call->name, "ref")) return x->prev_call ? x->prev_call(x->prev_ctx, ev, call, out) : 1;
    const ms_measset *S = x->d->meas;
    if (call->nargs != 1 || call->args[0]->k != ME_VAR) {
        ms_error(x->dg, &call->loc, "ref() takes the name of a measure, as ref(f0)");
        return -1;
    }
    for (int i = 0; i < S->m.n; i++)
        if (!strcmp(((const measure *)S->m.v[i])->name, call->args[0]->name)) {
            if (!x->ref) return lookup(x, call->args[0]->name, out);
            if (isnan(x->ref[i])) {
                x->missing = call->args[0]->name;
                return -1;
            }
            *out = x->ref[i];
            return 0;
        }
    ms_error(x->dg, &call->args[0]->loc, "ref(): no measure '%s'", call->args[0]->name);
    return -1;
}

/* ref() in e, or in the body of a user function e calls */
static int uses_ref(const ms_expr *e, const ms_scope *s, int depth)
{
    if (!e || depth > 64) return 0;
    if (e->k == ME_CALL) {
        if (!strcmp(e->name, "ref")) return 1;
        if (uses_ref(ms_scope_func_body(s, e->name), s, depth + 1)) return 1;
        for (int i = 0; i < e->nargs; i++) if (uses_ref(e->args[i], s, depth)) return 1;
    }
    return uses_ref(e->a, s, depth) || uses_ref(e->b, s, depth) || uses_ref(e->c, s, depth);
}

/* The value of the quantity's column at point k. */
static double y(const mctx *x, const ms_print *q, int k) { return x->r->val[(size_t)k * (size_t)x->r->ncols + q->col0]; }

static double lerp(const mctx *x, const ms_print *q, int k0, int k1, double at)
{
    double f0 = x->f[k0], f1 = x->f[k1], y0 = y(x, q, k0), y1 = y(x, q, k1);
    return y0 + (at - f0) * (y1 - y0) / (f1 - f0);
}

/* q at frequency `at`: linear in the first interval of the sweep that holds it. */
static int value_at(const mctx *x, const ms_print *q, double at, double *out)
{
    if (x->n == 1 && at == x->f[0]) { *out = y(x, q, 0); return 0; }
    for (int k = 1; k < x->n; k++) {
        double a = x->f[k - 1], b = x->f[k];
        if ((a <= at && at <= b) || (b <= at && at <= a)) { *out = a == b ? y(x, q, k) : lerp(x, q, k - 1, k, at); return 0; }
    }
    return -1;
}

/* Equal within 100 units in the last place (the integer distance of the two
 * IEEE 754 patterns): how ngspice snaps a band's end to a sweep point. */
static int almost_equal(double a, double b)
{
    int64_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    if (ia < 0) ia = INT64_MIN - ia;
    if (ib < 0) ib = INT64_MIN - ib;
    return llabs(ia - ib) <= 100;
}

/* An expression of the variant's parameters and the measures. */
static int expr(mctx *x, const ms_expr *e, double *out) { return ms_expr_eval(e, x->d->global, &x->ev, out); }

typedef struct band { int from_given, to_given; double from, to; } band;

static int get_band(mctx *x, const ms_expr *from, const ms_expr *to, band *b)
{
    memset(b, 0, sizeof *b);
    if (from) { if (expr(x, from, &b->from)) return -1; b->from_given = 1; }
    if (to) { if (expr(x, to, &b->to)) return -1; b->to_given = 1; }
    return 0;
}

static int inside(const band *b, double f) { return (!b->from_given || f >= b->from) && (!b->to_given || f <= b->to); }

/* The frequency where the condition holds: the crossing of q through val
 * (or of q - q2 through zero) between consecutive points of the band, as a
 * straight line in frequency; the n-th rise, fall or crossing, the last, or
 * the first of either. A point exactly on the level counts where it is. */
static int crossing(mctx *x, const cond *c, const char **why, double *out)
{
    band b;
    double val = 0;
    if (get_band(x, c->from, c->to, &b) || (c->val && expr(x, c->val, &val))) { *why = "a value of its own failed"; return -1; }
    int have = 0, above = 0, rise = 0, fall = 0, cross = 0, found = 0;
    double pf = 0, pv = 0, pv2 = 0, last = NAN;
    for (int k = 0; k < x->n; k++) {
        double s = x->f[k];
        if (b.from_given && s < b.from) continue;
        if (b.to_given && s > b.to) break;
        double v = y(x, c->q, k), v2 = c->q2 ? y(x, c->q2, k) : val;
        if (isnan(v) || isnan(v2)) { *why = "the band holds a point without a solution"; return -1; }
        if (!have) { above = !(v < v2); have = 1; pf = s; pv = v; pv2 = v2; continue; }
        int ev = 0;
        if (!above && v >= v2) { above = 1; rise++; cross++; ev = D_RISE; }
        else if (above && v <= v2) { above = 0; fall++; cross++; ev = D_FALL; }
        if (ev) {
            int cnt = c->dir == D_CROSS ? cross : c->dir == ev ? (ev == D_RISE ? rise : fall) : 0;
            if (cnt && (c->n == LAST || c->n == cnt || (c->n == 0 && cnt == 1))) {
                /* the straight line between the two points through the level */
                double num = c->q2 ? pv2 - pv : val - pv, den = c->q2 ? (v - pv) - (v2 - pv2) : v - pv;
                double at = den == 0 ? pf : pf + num * (s - pf) / den;
                if (c->n != LAST) { *out = at; return 0; }
                last = at;
                found = 1;
            }
        }
        pf = s; pv = v; pv2 = v2;
    }
    if (found) { *out = last; return 0; }
    *why = "no such crossing in the sweep";
    return -1;
}

static int frequency_of(mctx *x, const cond *c, const char **why, double *out)
{
    if (c->at) {
        if (expr(x, c->at, out)) { *why = "its AT= value failed"; return -1; }
        return 0;
    }
    return crossing(x, c, why, out);
}

/* The frequency of the extremum at point k: the vertex of the parabola in
 * frequency through k and its neighbours in the band (it lies between
 * them, since y(k) is the largest, or smallest, of the three), so that it
 * moves continuously as the curve does; at the band's ends, or where the
 * three points lie on a line, the point itself. */
static double vertex(mctx *x, const measure *m, const band *b, int k)
{
    if (k == 0 || k == x->n - 1 || !inside(b, x->f[k - 1]) || !inside(b, x->f[k + 1])) return x->f[k];
    double f0 = x->f[k - 1], f1 = x->f[k], f2 = x->f[k + 1];
    double y0 = y(x, m->q, k - 1), y1 = y(x, m->q, k), y2 = y(x, m->q, k + 1);
    /* Newton's form: y = y0 + d1 (f - f0) + d2 (f - f0)(f - f1), zero slope at the vertex */
    double d1 = (y1 - y0) / (f1 - f0), d2 = ((y2 - y1) / (f2 - f1) - d1) / (f2 - f0);
    if (d2 == 0 || !isfinite(d2)) return f1;
    double v = 0.5 * (f0 + f1) - d1 / (2 * d2);
    return v < f0 ? f0 : v > f2 ? f2 : v;
}

/* MAX MIN PP AVG MEAN STD over the band's points (no interpolation); MAXAT
 * and MINAT at the vertex through the extreme point and its neighbours. */
static int over_points(mctx *x, const measure *m, const char **why, double *out)
{
    band b;
    if (get_band(x, m->from, m->to, &b)) { *why = "a value of its own failed"; return -1; }
    int n = 0, prev = -1, imax = -1, imin = -1;
    double sum = 0, area = 0, f0 = 0, f1 = 0;
    for (int k = 0; k < x->n; k++) {
        if (!inside(&b, x->f[k])) continue;
        double v = y(x, m->q, k);
        if (isnan(v)) { *why = "the band holds a point without a solution"; return -1; }
        if (imax < 0 || v >= y(x, m->q, imax)) imax = k;   /* on a tie the later point, as ngspice */
        if (imin < 0 || v <= y(x, m->q, imin)) imin = k;
        if (prev >= 0) area += 0.5 * (v + y(x, m->q, prev)) * (x->f[k] - x->f[prev]);
        else f0 = x->f[k];
        f1 = x->f[k];
        sum += v;
        prev = k;
        n++;
    }
    if (!n) { *why = "no sweep point in its band"; return -1; }
    double mean = sum / n, ss = 0;
    switch (m->k) {
    case K_MAX: *out = y(x, m->q, imax); return 0;
    case K_MIN: *out = y(x, m->q, imin); return 0;
    case K_MAXAT: *out = vertex(x, m, &b, imax); return 0;
    case K_MINAT: *out = vertex(x, m, &b, imin); return 0;
    case K_PP: *out = y(x, m->q, imax) - y(x, m->q, imin); return 0;
    case K_MEAN: *out = mean; return 0;
    case K_AVG:   /* the trapezoid over frequency, over the band's span */
        if (n < 2 || f1 == f0) { *why = "fewer than two sweep points in its band"; return -1; }
        *out = area / (f1 - f0);
        return 0;
    default:      /* STD: the sample standard deviation (thesis eq. 64) */
        if (n < 2) { *why = "fewer than two sweep points in its band"; return -1; }
        for (int k = 0; k < x->n; k++)
            if (inside(&b, x->f[k])) { double dv = y(x, m->q, k) - mean; ss += dv * dv; }
        *out = sqrt(ss / (n - 1));
        return 0;
    }
}

/* INTEG and RMS: the band's points with its ends interpolated (snapped to a
 * point within 100 ulps), integrated by Simpson's 3/8 and 1/3 rules over
 * runs of equal steps and by the trapezoid elsewhere, as ngspice does. */
static int integral(mctx *x, const measure *m, int ngspice, const char **why, double *out)
{
    band b;
    if (get_band(x, m->from, m->to, &b)) { *why = "a value of its own failed"; return -1; }
    double *X = ms_xmalloc(((size_t)x->n + 2) * sizeof *X), *Y = ms_xmalloc(((size_t)x->n + 2) * sizeof *Y);
    int n = 0, started = 0, rms = m->k == K_RMS;
#define PUT(xx, yy) do { double yv = (yy); X[n] = (xx); Y[n++] = rms ? yv * yv : yv; } while (0)
    for (int k = 0; k < x->n; k++) {
        double s = x->f[k];
        if (b.from_given && s < b.from) continue;
        int beyond = b.to_given && s > b.to;
        if (!started) {
            started = 1;
            if (b.from_given && k > 0 && !almost_equal(s, b.from)) {
                PUT(b.from, lerp(x, m->q, k - 1, k, b.from));
                if (ngspice) {   /* ngspice 39 drops the band's first point: nothing left, 0 */
                    if (!beyond) continue;
                    *out = 0;
                    ms_free(X);
                    ms_free(Y);
                    return 0;
                }
            }
        }
        if (beyond) {
            if (k > 0 && !almost_equal(s, b.to)) PUT(b.to, lerp(x, m->q, k - 1, k, b.to));
            else PUT(s, y(x, m->q, k));
            break;
        }
        PUT(s, y(x, m->q, k));
    }
#undef PUT
    int rc = 0;
    if (n < 2) { *why = "its band holds no span of the sweep"; rc = -1; }
    double sum = 0;
    for (int i = 0; !rc && i < n - 1;) {
        double w0 = X[i + 1] - X[i];
        if (i + 3 <= n - 1 && almost_equal(w0, X[i + 2] - X[i + 1]) && almost_equal(w0, X[i + 3] - X[i + 2])) {
            sum += 3 * w0 * (Y[i] + 3 * (Y[i + 1] + Y[i + 2]) + Y[i + 3]) / 8;
            i += 3;
        } else if (i + 2 <= n - 1 && almost_equal(w0, X[i + 2] - X[i + 1])) {
            sum += w0 * (Y[i] + 4 * Y[i + 1] + Y[i + 2]) / 3;
            i += 2;
        } else {
            sum += w0 * (Y[i] + Y[i + 1]) / 2;
            i += 1;
        }
    }
    if (!rc && isnan(sum)) { *why = "the band holds a point without a solution"; rc = -1; }
    if (!rc) *out = rms ? sqrt(sum / (X[n - 1] - X[0])) : sum;
    ms_free(X);
    ms_free(Y);
    return rc;
}

typedef struct fpt { double f; int k; } fpt;
static int by_f(const void *a, const void *b)
{
    double x = ((const fpt *)a)->f, y = ((const fpt *)b)->f;
    return (x > y) - (x < y);
}

/* DEV and DEVMAX: the deviation d = q - target at the band's points (0 Hz
 * left out), weighted: the RMS sqrt(int w d^2 dln f / int w dln f) by the
 * trapezoid over ln f (so that every octave counts alike, whatever the
 * sweep's spacing), or the largest w |d|. */
static int deviation_value(mctx *x, const measure *m, const char **why, double *out)
{
    band b;
    if (get_band(x, m->from, m->to, &b)) { *why = "a value of its own failed"; return -1; }
    fpt *p = ms_xmalloc(((size_t)x->n + 1) * sizeof *p);
    int n = 0, rc = 0;
    for (int k = 0; k < x->n; k++)
        if (inside(&b, x->f[k]) && x->f[k] > 0) p[n++] = (fpt){x->f[k], k};
    qsort(p, (size_t)n, sizeof *p, by_f);
    double *f = ms_xmalloc(((size_t)n + 1) * 3 * sizeof *f), *t = f + n + 1, *w = t + n + 1;
    for (int i = 0; i < n; i++) f[i] = p[i].f, w[i] = 1;
    if (!n) { *why = "no sweep point in its band"; rc = -1; }
    if (!rc) rc = ms_target_eval(x->d, m->target, &x->ev, f, n, t, why);
    if (!rc && m->wtarget >= 0) rc = ms_target_eval(x->d, m->wtarget, &x->ev, f, n, w, why);
    for (int i = 0; !rc && m->weight && i < n; i++)
        if (ms_freq_expr_eval(x->d, m->weight, &x->ev, f[i], &w[i])) { *why = "its WEIGHT= has no value"; rc = -1; }
    double num = 0, den = 0, big = 0;
    for (int i = 0; !rc && i < n; i++) {
        double d = y(x, m->q, p[i].k) - t[i];
        if (isnan(d)) { *why = "the band holds a point without a solution"; rc = -1; break; }
        if (!(w[i] >= 0)) { *why = "a weight is negative"; rc = -1; break; }
        big = fmax(big, w[i] * fabs(d));
        t[i] = d;   /* t holds the deviations from here */
        if (i) {
            double du = log(f[i] / f[i - 1]);
            num += 0.5 * (w[i] * d * d + w[i - 1] * t[i - 1] * t[i - 1]) * du;
            den += 0.5 * (w[i] + w[i - 1]) * du;
        }
    }
    if (!rc && n == 1) num = w[0] * t[0] * t[0], den = w[0];
    if (!rc && m->k == K_DEV && !(den > 0)) { *why = "its weights are 0 over the band"; rc = -1; }
    if (!rc) *out = m->k == K_DEV ? sqrt(num / den) : big;
    ms_free(p);
    ms_free(f);
    return rc;
}

static void measure_one(mctx *x, int i)
{
    if (x->state[i] != S_NEW) return;
    x->state[i] = S_BUSY;
    const measure *m = x->d->meas->m.v[i];
    const char *why = "";
    double v = NAN, at;
    int r = -1;
    x->missing = NULL;
    switch (m->k) {
    case K_PARAM: r = expr(x, m->param, &v); if (r) why = "its expression has no value"; break;
    case K_FIND_AT:
        if (expr(x, m->at, &at)) why = "its AT= value failed";
        else if ((r = value_at(x, m->q, at, &v))) why = "AT= lies outside the sweep";
        break;
    case K_FIND_WHEN:
        if (!crossing(x, &m->w, &why, &at) && (r = value_at(x, m->q, at, &v))) why = "the crossing lies outside the sweep";
        break;
    case K_WHEN: r = crossing(x, &m->w, &why, &v); break;
    case K_TRIGTARG: {
        double t0, t1;
        cond tr = m->trig, tg = m->targ;
        /* one FROM serves both sides (ngspice) */
        if (!tr.from) tr.from = tg.from;
        if (!tg.from) tg.from = tr.from;
        if (frequency_of(x, &tr, &why, &t0)) { why = "its TRIG has no crossing"; break; }
        if (frequency_of(x, &tg, &why, &t1)) { why = "its TARG has no crossing"; break; }
        v = t1 - t0;
        r = 0;
        break;
    }
    case K_RMS: case K_INTEG: {
        double vng;
        const char *whyng;
        r = integral(x, m, 0, &why, &v);
        if (!r && !integral(x, m, 1, &whyng, &vng) && vng != v)
            ms_warning(x->dg, &m->loc, "measure '%s'%s%s: FROM= falls between two sweep points, where ngspice 39 drops "
                       "the band's first point and gives %.10g; msspice keeps it", m->name,
                       x->label ? " in variant " : "", x->label ? x->label : "", vng);
        break;
    }
    case K_DEV: case K_DEVMAX: r = deviation_value(x, m, &why, &v); break;
    default: r = over_points(x, m, &why, &v); break;
    }
    if (!r && !isfinite(v)) { r = -1; why = "its value is not a finite number"; }
    if (r) {
        char need[160];
        if (x->missing) {   /* a value of its own read a measure that has none */
            snprintf(need, sizeof need, "it reads measure '%s', which was not found", x->missing);
            why = need;
        }
        x->state[i] = S_FAILED;
        ms_warning(x->dg, &m->loc, "measure '%s' not found%s%s: %s", m->name, x->label ? " in variant " : "",
                   x->label ? x->label : "", why);
        x->missing = NULL;
        return;
    }
    x->missing = NULL;
    x->out[i] = v;
    x->state[i] = S_DONE;
}

/* The measuring run's context over out[] with the states st[]. */
static void measuring(mctx *x, const ms_design *dsn, const ms_values *v, const ms_result *r, double *out,
                      unsigned char *st, const char *label, const double *ref, ms_diag *dg)
{
    *x = (mctx){dsn, v, r, label, dg};
    ms_values_evaluator(v, &x->ev, dg);
    x->ev.lookup = lookup;
    x->ev.ctx = x;
    x->ref = ref;
    x->prev_call = x->ev.callfb;
    x->prev_ctx = x->ev.cctx;
    x->ev.callfb = meas_call;
    x->ev.cctx = x;
    x->out = out;
    x->state = st;
    x->f = v->sweep.f;
    x->n = v->sweep.n;
}

int ms_meas_expr(const ms_design *dsn, const ms_values *v, const double *out, const unsigned char *ok, const double *ref,
                 const ms_expr *e, double *val, ms_diag *dg)
{
    int n = ms_meas_count(dsn);
    unsigned char *st = ms_xmalloc((size_t)n + 1);
    for (int i = 0; i < n; i++) st[i] = ok[i] ? S_DONE : S_FAILED;
    mctx x;
    measuring(&x, dsn, v, NULL, (double *)out, st, NULL, ref, dg);   /* out is only read: every state is final */
    int r = expr(&x, e, val);
    ms_free(st);
    return r;
}

void ms_meas_eval(const ms_design *dsn, const ms_values *v, const ms_result *r, double *out, unsigned char *ok,
                  const char *label, const double *ref, ms_diag *dg)
{
    int n = ms_meas_count(dsn);
    if (!n) return;
    mctx x;
    measuring(&x, dsn, v, r, out, ms_xcalloc((size_t)n, 1), label, ref, dg);
    for (int i = 0; i < n; i++) {
        measure_one(&x, i);
        ok[i] = x.state[i] == S_DONE;
        if (!ok[i]) out[i] = NAN;
    }
    ms_free(x.state);
}
