#include "elab.h"
#include <ctype.h>
#include <glob.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../core/common.h"
#include "../core/quantity.h"
#include "../core/store.h"
#include "../elements/body.h"
#include "../elements/registry.h"
#include "../elements/zfeafield.h"
#include "../util/path.h"
#include "../util/sivalue.h"
#include "../util/strdist.h"
#include "../util/xalloc.h"
#include "dots.h"
#include "lower.h"


#define MAX_DEPTH 50
/* The multiplier of an instance (its m= times its parents'), a parameter of
 * its scope under a name no netlist can write. */
#define MVAR "<m>"

/* The deck's own values, evaluated piece by piece as the design grows, so
 * that a bad value is reported where the netlist reads it. */
typedef struct checker {
    ms_eval ev;
    double *val;
    unsigned char *state;
    int cap;
    ms_medium med;
    int numdgt;
    ms_calls calls;
    ms_store *store;
} checker;

typedef struct elab {
    const nl_deck *k;
    ms_design *d;
    ms_diag *dg;
    ms_arena *t;                 /* scratch: names and maps of the expansion */
    checker ck;
    ms_strmap digested;          /* data files already in the design's digest (once each, in reading order) */
    ms_strmap defined;           /* "scope/name" of each .param and .func definition -> its index in defs,
                                  * and "assignment@scope" of those seen */
    ms_vec defs;                 /* const nl_assign * */
    int parasitics_noted;        /* LTspice's Rser= and the like, said once */
    int wline_noted;             /* HSPICE's W line, said once */
    int list_noted;              /* tc=a,b with no blank, said once */
    int ltonly_noted;            /* LTspice's forms without AC effect that ngspice rejects, said once */
    /* an element card's parameters while it is bound (one card at a time;
     * the element takes copies): reused, so that a deck of many elements
     * does not leave a set of them per element in the arena */
    ms_pvalue *bpv;
    unsigned char *bgiven;
    ms_loc *bploc;
    const char **bsval;
    size_t bcap;
} elab;

/* A data file the deck names joins the design's digest (docs/scale.md). */
static void digest_file(elab *x, const char *path)
{
    if (ms_strmap_get(&x->digested, path) >= 0) return;
    ms_strmap_put(&x->digested, ms_strdup(x->t, path), 1);
    x->d->digest = ms_path_digest(x->d->digest, path);
}

/* The checker's evaluator, with room for every slot defined so far. */
static ms_eval *chk(elab *x)
{
    checker *c = &x->ck;
    int n = ms_params_count(x->d->params);
    if (!c->ev.P) {
        ms_eval_init(&c->ev, x->d->params, NULL, NULL, x->dg);
        c->store = ms_store_new();   /* area() of a card once, however many values read it */
        c->calls = (ms_calls){x->d, c->store};
        ms_eval_calls(&c->calls, &c->ev);
    }
    if (n > c->cap) {
        int cap = n > 2 * c->cap ? n : 2 * c->cap;
        c->val = ms_xrealloc(c->val, (size_t)cap * sizeof *c->val);
        c->state = ms_xrealloc(c->state, (size_t)cap);
        memset(c->state + c->cap, 0, (size_t)(cap - c->cap));
        c->cap = cap;
    }
    c->ev.val = c->val;
    c->ev.state = c->state;
    return &c->ev;
}

static void check_elem(elab *x, int i)
{
    const ms_delem *de = ms_design_elem(x->d, i);
    int np = ms_type_nparams(de->e.type);
    double *p = ms_xcalloc((size_t)np + 1, sizeof *p);
    ms_elem **refs = ms_xcalloc((size_t)np + 1, sizeof *refs);
    ms_elem e = de->e;
    e.p = p;
    e.ref = refs;
    e.med = &x->ck.med;
    ms_eval_elem(de, &e, chk(x));
    ms_free(p);
    ms_free(refs);
}

static void check_models(elab *x)
{
    ms_eval *ev = chk(x);
    ms_eval_medium(x->d, ev, &x->ck.med, &x->ck.numdgt);
    for (int i = 0; i < x->d->models.n; i++) {
        const ms_modelcard *mc = x->d->models.v[i];
        for (int j = 0; j < mc->n; j++)     /* the data files a card names are part of the deck's digest */
            for (const char *const *fk = mc->type ? mc->type->file_keys : NULL; fk && *fk; fk++)
                if (!strcmp(mc->kv[j].key, *fk) && !mc->pv[j].e) {
                    char *path = ms_path_beside(mc->loc.file ? mc->loc.file->path : NULL, mc->kv[j].text);
                    digest_file(x, path);
                    ms_free(path);
                }
        ms_kv *kv = ms_xcalloc((size_t)mc->n + 1, sizeof *kv);
        ms_modelval m;
        ms_eval_model(mc, ev, kv, &m);
        ms_free(kv);
    }
}

/* An instance of a subcircuit being expanded; the top level is one. */
typedef struct inst {
    const char *prefix;          /* "" at top level, "x1." inside x1 */
    ms_vec taken;                /* the .if blocks decided in this instance: block, branch + 1 pairs */
    int mult;                    /* a multiplier (X ... m=) applies: the scope's MVAR */
    const nl_subckt *def;
    ms_strmap ports;             /* port name -> circuit node */
    ms_scope *scope;
    int scope_index;
    const struct inst *parent;
} inst;

/* The next piece of the evaluation order, checked at once. */
static void push_step(elab *x, int scope, int elem)
{
    ms_evalstep *st = ms_alloc(x->d->arena, sizeof *st);
    st->scope = scope;
    st->elem = elem;
    ms_vec_push(NULL, &x->d->order, st);
    if (scope >= 0) ms_eval_scope(chk(x), x->d->scopes.v[scope]);
    else check_elem(x, elem);
}

static int new_scope(elab *x, const ms_scope *parent, ms_scope **out)
{
    *out = ms_scope_new(x->d->params, parent);
    ms_vec_push(x->d->arena, &x->d->scopes, *out);
    return x->d->scopes.n - 1;
}

static int map_node(elab *x, const inst *in, const nl_item *it)
{
    char *name = ms_strlower(x->t, it->text);
    if (!strcmp(name, "0") || !strcmp(name, "gnd")) return 0;
    int n = ms_strmap_get(&in->ports, name);
    if (n >= 0) return n;
    if (ms_strmap_get(&x->d->globals, name) >= 0) return ms_design_node(x->d, name, &it->loc);
    return ms_design_node(x->d, in->prefix[0] ? ms_sprintf(x->t, "%s%s", in->prefix, name) : name, &it->loc);
}

static void expand(elab *x, inst *in, int depth);

/* The branch of block b that this instance takes (-1: none), its conditions
 * evaluated in the instance's scope once and recorded for the variants. */
static int if_taken(elab *x, inst *in, const nl_ifblock *b)
{
    for (int i = 0; i + 1 < in->taken.n; i += 2)
        if (in->taken.v[i] == b) return (int)(intptr_t)in->taken.v[i + 1] - 1;
    int r = -1;
    for (int j = 0; j < b->cond.n && r < 0; j++) {
        const ms_expr *e = b->cond.v[j];
        if (!e) { r = j; break; }
        double v = 0;
        if (ms_expr_eval(e, in->scope, chk(x), &v) < 0) continue;
        ms_ifcond *ic = ms_alloc(x->d->arena, sizeof *ic);
        *ic = (ms_ifcond){e, in->scope, v != 0, *(const ms_loc *)b->condloc.v[j]};
        ms_vec_push(x->d->arena, &x->d->ifconds, ic);
        if (v != 0) r = j;
    }
    ms_vec_push(x->t, &in->taken, (void *)b);
    ms_vec_push(x->t, &in->taken, (void *)(intptr_t)(r + 1));
    return r;
}

/* A card inside .if blocks is read when every block around it takes its branch. */
static int card_active(elab *x, inst *in, const nl_card *c)
{
    const nl_ifblock *b = c->ifb;
    int br = c->ifbranch;
    for (; b; br = b->parent_branch, b = b->parent)
        if (if_taken(x, in, b) != br) return 0;
    return 1;
}

static const ms_param *find_param(const ms_elem_type *t, const char *name)
{
    for (const ms_param *p = t->params; p && p->name; p++)
        if (!strcmp(p->name, name)) return p;
    return NULL;
}

/* Of the n names of list, the first (in the list's order) that names a
 * parameter the card gave: its index (*pp the parameter), -1 if none. By
 * the given parameters, few on most cards, not by the list. */
static int first_given_of(const ms_elem_type *t, const unsigned char *given, const char *const *list, int n,
                          const ms_param **pp)
{
    int best = -1;
    for (const ms_param *p = t->params; p && p->name; p++) {
        if (!given[p->id] || find_param(t, p->name) != p) continue;   /* a name's first entry, as a lookup finds */
        for (int k = 0; k < n && (best < 0 || k < best); k++)
            if (!strcmp(list[k], p->name)) { best = k; *pp = p; }
    }
    return best;
}

static const ms_param *find_pos(const ms_elem_type *t, int pos)
{
    for (const ms_param *p = t->params; p && p->name; p++)
        if (p->pos == pos) return p;
    return NULL;
}

/* The .model a name means inside an instance: its own (subcircuit-local,
 * "x1.name"), an enclosing instance's, else the top level's. */
static const char *model_name(elab *x, const inst *in, const char *name)
{
    for (const inst *up = in; up && up->prefix[0]; up = up->parent) {
        const char *local = ms_sprintf(x->t, "%s%s", up->prefix, name);
        if (ms_design_find_model(x->d, local) >= 0) return ms_strdup(x->d->arena, local);
    }
    return name;
}

/* A transient function of a source, without AC effect (ngspice; SINE is
 * LTspice's name of SIN, which ngspice reads too). */
static int is_tran(const char *w)
{
    static const char *const tran[] = {"sin", "sine", "pulse", "exp", "pwl", "sffm", "am", "trnoise", "trrandom", NULL};
    for (int q = 0; tran[q]; q++)
        if (!strcasecmp(w, tran[q])) return 1;
    return 0;
}

/* The index after the ')' that closes the '(' at item i. */
static int skip_group(const nl_card *c, int i)
{
    int depth = 0;
    for (; i < c->nit; i++) {
        depth += (c->it[i]->k == NL_I_LPAREN) - (c->it[i]->k == NL_I_RPAREN);
        if (depth == 0) return i + 1;
    }
    return i;
}

static int word_is(const nl_card *c, int i, const char *w)
{
    return i < c->nit && nl_is_word(c->it[i]) && !strcasecmp(c->it[i]->text, w);
}

/* LTspice's forms that ngspice 39 rejects and that have no effect in AC
 * (part data, PWL REPEAT, Trigger=, ...): one note a deck, at the first. */
static void note_ltonly(elab *x, const ms_loc *loc, const char *what, const char *tname, const char *name)
{
    if (x->ltonly_noted++) return;
    ms_note(x->dg, loc, "%s on %s '%s' is LTspice's, without effect in AC (ngspice 39 rejects it): msspice ignores it, "
            "and every such LTspice form of the deck", what, tname, name);
}

/* The transient function at item i (its name) of a source of type t: its
 * arguments in parentheses or, without them, its values up to the next
 * keyword (ngspice: "AC 1 SIN 0 1 1k", "5 ac 2 pulse 4 7 1"); for PWL also
 * ngspice's r= td= and LTspice's REPEAT FOR n (...) ENDREPEAT, REPEAT
 * FOREVER, FILE=, TIME_SCALE_FACTOR= and VALUE_SCALE_FACTOR=. None has an
 * effect in AC. Returns the index after it. */
static int skip_tran(elab *x, const nl_card *c, int i, const ms_elem_type *t, const char *fullname)
{
    int pwl = word_is(c, i, "pwl"), start = ++i;
    if (pwl)
        for (;;) {
            int lt = word_is(c, i, "repeat") || word_is(c, i, "file") || word_is(c, i, "time_scale_factor") ||
                     word_is(c, i, "value_scale_factor");
            if (lt)
                note_ltonly(x, &c->it[i]->loc, ms_sprintf(x->t, "PWL %s", c->it[i]->text), t->name, fullname);
            if (word_is(c, i, "repeat") || word_is(c, i, "forever") || word_is(c, i, "endrepeat")) i++;
            else if (word_is(c, i, "for") && i + 1 < c->nit) i += 2;
            else if (i < c->nit && c->it[i]->k == NL_I_LPAREN) i = skip_group(c, i);
            else if (nl_is_key(c, i) && i + 2 < c->nit &&
                     (word_is(c, i, "r") || word_is(c, i, "td") || word_is(c, i, "file") ||
                      word_is(c, i, "time_scale_factor") || word_is(c, i, "value_scale_factor")))
                i += 3;
            else break;
        }
    else if (i < c->nit && c->it[i]->k == NL_I_LPAREN) i = skip_group(c, i);
    if (i > start) return i;
    while (i < c->nit && nl_is_value(c->it[i]) && !nl_is_key(c, i)) {
        const char *w = nl_is_word(c->it[i]) ? ms_strlower(x->t, c->it[i]->text) : NULL;
        const ms_param *kw = w ? find_param(t, w) : NULL;
        if ((kw && (kw->flags & MS_PF_ARGS)) || (w && is_tran(w))) break;
        i++;
    }
    return i;
}

/* One parameter of an element being bound. */
typedef struct binding {
    const ms_elem_type *t;
    const char *name;            /* the element's full name */
    ms_pvalue *pv;
    unsigned char *given;
    ms_loc *ploc;
    const char **sval;
} binding;

/* An empty binding of an element of type t named name, in the elaboration's
 * reused buffers (valid until the next one). */
static binding blank(elab *x, const ms_elem_type *t, const char *name)
{
    size_t npa = (size_t)(ms_type_nparams(t) ? ms_type_nparams(t) : 1);
    if (npa > x->bcap) {
        x->bcap = 2 * npa;
        x->bpv = ms_alloc(x->t, x->bcap * sizeof *x->bpv);
        x->bgiven = ms_alloc(x->t, x->bcap);
        x->bploc = ms_alloc(x->t, x->bcap * sizeof *x->bploc);
        x->bsval = ms_alloc(x->t, x->bcap * sizeof *x->bsval);
    }
    memset(x->bpv, 0, npa * sizeof *x->bpv);
    memset(x->bgiven, 0, npa);
    memset(x->bploc, 0, npa * sizeof *x->bploc);
    memset(x->bsval, 0, npa * sizeof *x->bsval);
    return (binding){t, name, x->bpv, x->bgiven, x->bploc, x->bsval};
}

/* The bound element added to the design (NULL: its name is taken). */
static ms_delem *add_bound(elab *x, const binding *b, ms_loc loc, int *node)
{
    return ms_design_add_elem(x->d, b->t, b->name, loc, node, &(ms_pset){b->pv, b->given, b->ploc, b->sval});
}

/* A Y-device value written {8L} or {name}, name a parameter whose value
 * is a number (through other names): the unit rules apply to that number as
 * if it were written on the card, the message naming the parameter; its
 * text is kept for the plausible-range warning. 0, or -1 after an error. */
static int si_through(elab *x, ms_pvalue *pv, const ms_param *p, const ms_loc *at)
{
    const char *via;
    int slot;
    const ms_expr *e = ms_design_number_of(x->d, pv->e, pv->s, &via, &slot);
    if (!e || !e->text) return 0;
    pv->text = e->text;
    pv->via = via;
    int before = x->dg->nerr;
    ms_si_text(x->dg, at, p->name, e->text, p->unit);
    if (via && x->dg->nerr > before) {
        ms_loc l = ms_params_loc(x->d->params, slot);
        ms_note(x->dg, &l, "'%s' is the value of parameter '%s' here", e->text, via);
    }
    return x->dg->nerr > before ? -1 : 0;
}

static int set_param(elab *x, binding *b, const ms_param *p, int id, const nl_item *it, const inst *in,
                     const ms_loc *where)
{
    int text = p->type == MS_P_FILE || p->type == MS_P_WORD;   /* may be a "quoted string" */
    if (!nl_is_value(it) && !(text && it->k == NL_I_STRING)) {
        ms_error(x->dg, &it->loc, "expected a value for '%s', found '%s'", p->name, nl_item_text(it));
        return -1;
    }
    if (b->given[id]) {
        ms_error(x->dg, where ? where : &it->loc, "parameter '%s' of '%s' is given twice", p->name, b->name);
        return -1;
    }
    b->ploc[id] = it->loc;
    if (p->type == MS_P_REAL) {
        /* Y-device values are SI: a unit word after the number is an error (SPICE letters keep SPICE's reading) */
        int ydev = strlen(b->t->prefix) > 1, si = ydev && it->k == NL_I_WORD;
        if (si && ms_si_text(x->dg, &it->loc, p->name, it->text, p->unit) < 0) return -1;
        const ms_expr *e = nl_item_expr(it, x->d->arena, x->dg);
        if (!e) return -1;
        b->pv[id] = (ms_pvalue){e, in->scope, si ? ms_strdup(x->d->arena, it->text) : NULL, NULL};
        if (ydev && !si && si_through(x, &b->pv[id], p, &it->loc) < 0) return -1;
    } else if (p->type == MS_P_FILE) {
        if (it->k != NL_I_WORD && it->k != NL_I_STRING) {
            ms_error(x->dg, &it->loc, "'%s' of '%s' must be a file name", p->name, b->name);
            return -1;
        }
        char *path = ms_path_beside(it->loc.file ? it->loc.file->path : NULL, it->text);
        b->sval[id] = ms_strdup(x->d->arena, path);
        if (p->flags & MS_PF_GLOB) {   /* a pattern: every file it names */
            glob_t g;
            if (!glob(path, 0, NULL, &g))
                for (size_t k = 0; k < g.gl_pathc; k++) digest_file(x, g.gl_pathv[k]);
            else digest_file(x, path);
            globfree(&g);
        } else digest_file(x, path);
        ms_free(path);
    } else {
        if (it->k != NL_I_WORD && !(p->type == MS_P_WORD && it->k == NL_I_STRING)) {
            ms_error(x->dg, &it->loc, "'%s' of '%s' must be a name", p->name, b->name);
            return -1;
        }
        const char *v = ms_strlower(x->d->arena, it->text);
        b->sval[id] = p->type == MS_P_ELEM && in->prefix[0] ? ms_sprintf(x->d->arena, "%s%s", in->prefix, v) : v;
        if (p->type == MS_P_MODEL) b->sval[id] = model_name(x, in, v);
    }
    b->given[id] = 1;
    return 0;
}

/* The values a file named on the card gives (ms_elem_type.file_values), as
 * constants written where the file is named. 0, or -1 after reporting. */
static int file_values(elab *x, binding *b, const inst *in)
{
    int np = ms_type_nparams(b->t);
    double *v = ms_alloc(x->t, (size_t)(np ? np : 1) * sizeof *v);
    const char **w = ms_alloc(x->t, (size_t)(np ? np : 1) * sizeof *w);
    for (int i = 0; i < np; i++) v[i] = NAN, w[i] = NULL;
    if (b->t->file_values(b->sval, b->given, b->ploc, x->dg, v, w)) return -1;
    const ms_param *fp = NULL;
    for (const ms_param *p = b->t->params; p && p->name; p++)
        if (p->type == MS_P_FILE && b->given[p->id]) fp = p;
    if (!fp) return 0;
    ms_loc at = b->ploc[fp->id];
    for (const ms_param *p = b->t->params; p && p->name; p++) {
        int id = p->id;
        if (b->given[id] || (isnan(v[id]) && !w[id])) continue;
        if (p->type == MS_P_REAL) b->pv[id] = (ms_pvalue){ms_expr_num(x->d->arena, v[id], at), in->scope, NULL};
        else b->sval[id] = ms_strdup(x->d->arena, w[id]);
        b->given[id] = 1;
        b->ploc[id] = at;
    }
    return 0;
}

/* .options rseries= (ngspice): the inductor's second terminal moves to a
 * node of its own, NAME_intern__ as ngspice names it, and a resistor of
 * that value, "rseries(NAME)", joins it to the terminal's node. */
static void add_rseries(elab *x, ms_delem *ind, const inst *in, const char *lname)
{
    const ms_optvalue *o = &x->d->opt_rseries;
    int *node = ms_alloc(x->d->arena, 2 * sizeof *node);
    node[1] = ind->e.node[1];
    node[0] = ms_design_node(x->d, ms_sprintf(x->t, "%s%s_intern__", in->prefix, lname), &ind->e.loc);
    ((int *)ind->e.node)[1] = node[0];
    binding b = blank(x, &el_resistor, ms_sprintf(x->t, "rseries(%s)", ind->e.name));
    const ms_param *p = find_pos(&el_resistor, 0);
    b.pv[p->id] = o->v;
    b.given[p->id] = 1;
    b.ploc[p->id] = o->loc;
    ms_delem *de = add_bound(x, &b, o->loc, node);
    if (!de) return;
    push_step(x, -1, de->e.index);
}

/* Element card: <name> <nodes...> <values...> [key=value...], or for
 * extended types Y<TYPE> <name> <nodes...> key=value... */
static void bind_elem_as(elab *x, const nl_card *c, inst *in, const ms_elem_type *t)
{
    ms_arena *A = x->d->arena;
    const nl_item *first = c->it[0];
    if (!t) {
        if (tolower((unsigned char)first->text[0]) == 'y')
        {
            const char *names[64];
            int nn = 0;
            for (int q = 0; el_types[q] && nn < 64; q++)
                if (strlen(el_types[q]->prefix) > 1) names[nn++] = el_types[q]->prefix;
            const char *near = ms_nearest(first->text, names, nn);
            if (near) ms_error(x->dg, &first->loc, "unknown element type '%s': did you mean '%s'?", first->text, near);
            else ms_error(x->dg, &first->loc, "unknown element type '%s'", first->text);
        }
        else
            ms_error(x->dg, &first->loc, "unknown element '%s': no element type starts with '%c'", first->text,
                     first->text[0]);
        return;
    }
    int i = 1;
    const nl_item *nameit = first;
    if (strlen(t->prefix) > 1) {
        if (c->nit < 2 || !nl_is_word(c->it[1]) || (c->nit > 2 && c->it[2]->k == NL_I_EQ)) {
            ms_error(x->dg, &first->loc, "%s needs an instance name", t->prefix);
            return;
        }
        nameit = c->it[1];
        i = 2;
    }
    const char *lname = ms_strlower(x->t, nameit->text);
    const char *fullname = in->prefix[0] ? ms_sprintf(x->t, "%s%s", in->prefix, lname) : lname;
    binding b = blank(x, t, fullname);
    int *node = ms_alloc(A, (size_t)(t->nterm ? t->nterm : 1) * sizeof(int));
    /* SPICE2 and SPICE3 separate fields by commas and parentheses too:
     * "E1 4 0 3,5 1e5", "va1 (a1 0) ac 1" */
    int open = 0;
    for (int n = 0; n < t->nterm; n++, i++) {
        while (i < c->nit && (c->it[i]->k == NL_I_COMMA || c->it[i]->k == NL_I_LPAREN ||
                              (open && c->it[i]->k == NL_I_RPAREN))) {
            open += (c->it[i]->k == NL_I_LPAREN) - (c->it[i]->k == NL_I_RPAREN);
            i++;
        }
        if (i >= c->nit || !nl_is_word(c->it[i]) || (i + 1 < c->nit && c->it[i + 1]->k == NL_I_EQ)) {
            const ms_loc *l = i < c->nit ? &c->it[i]->loc : &c->it[c->nit - 1]->loc;
            ms_error(x->dg, l, "%s '%s' needs %d nodes, found %d", t->name, lname, t->nterm, n);
            return;
        }
        node[n] = map_node(x, in, c->it[i]);
    }
    for (; open > 0 && i < c->nit && (c->it[i]->k == NL_I_RPAREN || c->it[i]->k == NL_I_COMMA); i++)
        open -= c->it[i]->k == NL_I_RPAREN;
    int pos = 0, nerr0 = x->dg->nerr, bad = 0;
    while (i < c->nit) {
        const nl_item *it = c->it[i];
        if (nl_is_key(c, i)) {
            char *key = ms_strlower(x->t, it->text);
            if (!strcmp(key, "trigger") && find_param(t, "ac")) {
                note_ltonly(x, &it->loc, "Trigger=", t->name, fullname);
                /* LTspice's Trigger=EXPR restarts a transient function: its items up to the next keyword */
                for (i += 2; i < c->nit && !nl_is_key(c, i); i++) {
                    const ms_param *kw = nl_is_word(c->it[i]) ? find_param(t, ms_strlower(x->t, c->it[i]->text)) : NULL;
                    if (kw && (kw->flags & MS_PF_ARGS)) break;
                }
                continue;
            }
            const ms_param *p = find_param(t, key);
            if (!p) {
                const char *names[64];
                int nn = 0;
                for (const ms_param *q = t->params; q && q->name && nn < 64; q++) names[nn++] = q->name;
                const char *near = ms_nearest(key, names, nn);
                if (near)
                    ms_error(x->dg, &it->loc, "unknown parameter '%s' for %s '%s': did you mean '%s'?", key, t->name, lname,
                             near);
                else ms_error(x->dg, &it->loc, "unknown parameter '%s' for %s '%s'", key, t->name, lname);
                i += 3;
                continue;
            }
            if (i + 2 >= c->nit) {
                ms_error(x->dg, &c->it[i + 1]->loc, "missing value after '%s='", key);
                break;
            }
            bad |= set_param(x, &b, p, p->id, c->it[i + 2], in, &it->loc);
            i += 3;
            /* a list after the key: tc=tc1, tc2 (ngspice with a space after the comma, LTspice), T's IC=v1, i1, v2, i2 */
            for (int k = 1; k < p->nvals && !(p->flags & MS_PF_ARGS) && i + 1 < c->nit && c->it[i]->k == NL_I_COMMA &&
                            nl_is_value(c->it[i + 1]) && !nl_is_key(c, i + 1); k++, i += 2) {
                const ms_loc *cl = &c->it[i]->loc, *nx = &c->it[i + 1]->loc;
                if (!x->list_noted && !strcmp(p->name, "tc") && cl->line == nx->line && cl->col + 1 == nx->col) {
                    ms_note(x->dg, nx, "'%s=' lists its values with no blank after the comma: ngspice 39 rejects that "
                            "(it needs '%s=%s, %s'), LTspice reads the list, and so does msspice", p->name, p->name,
                            nl_item_text(c->it[i - 1]), nl_item_text(c->it[i + 1]));
                    x->list_noted = 1;
                }
                bad |= set_param(x, &b, p, p->id + k, c->it[i + 1], in, NULL);
            }
            continue;
        }
        if (nl_is_word(it)) {
            const ms_param *p = find_param(t, ms_strlower(x->t, it->text));
            if (p && (p->flags & MS_PF_ARGS)) {
                int got = 0;
                i++;
                while (got < p->nvals && i < c->nit && nl_is_value(c->it[i]) && !nl_is_key(c, i) &&
                       !(i + 1 < c->nit && c->it[i + 1]->k == NL_I_LPAREN)) {   /* SIN(...) ends "AC 1" */
                    const ms_param *kw = nl_is_word(c->it[i]) ? find_param(t, ms_strlower(x->t, c->it[i]->text)) : NULL;
                    if ((kw && (kw->flags & MS_PF_ARGS)) || (nl_is_word(c->it[i]) && is_tran(c->it[i]->text))) break;
                    bad |= set_param(x, &b, p, p->id + got, c->it[i], in, NULL);
                    got++, i++;
                    if (got < p->nvals && i + 1 < c->nit && c->it[i]->k == NL_I_COMMA) i++;   /* AC 1, 45 */
                }
                if (!p->nvals) {             /* a flag (LTspice's noiseless, load) */
                    note_ltonly(x, &it->loc, p->name, t->name, fullname);
                    continue;
                }
                if (p->flags & MS_PF_WARN)   /* values optional (DISTOF1 [mag [phase]]) */
                    ms_warning(x->dg, &it->loc, "'%s' of '%s' is ignored: msspice runs AC analysis only", p->name, fullname);
                else if (!got && !strcmp(p->name, "ac")) {   /* ngspice: AC alone is magnitude 1 */
                    nl_item one = {NL_I_WORD, "1", NULL, it->loc};
                    bad |= set_param(x, &b, p, p->id, &one, in, NULL);
                } else if (!got) ms_error(x->dg, &it->loc, "'%s' needs a value", p->name);
                continue;
            }
            if (is_tran(it->text) && find_param(t, "ac")) {   /* no AC effect (ngspice): skipped */
                i = skip_tran(x, c, i, t, fullname);
                continue;
            }
            if (i + 1 < c->nit && c->it[i + 1]->k == NL_I_LPAREN) {
                const char *txt = "";
                int end = skip_group(c, i + 1);
                for (int q = i; q < end; q++) txt = ms_sprintf(x->t, "%s%s", txt, nl_item_text(c->it[q]));
                ms_error(x->dg, &it->loc, "expression '%s' must be written in braces, as {%s}", txt, txt);
                i = end;
                continue;
            }
        }
        /* a word that names a .model of the type's model kind is its model (R1 a b 1k rmod, C1 a b cmod 1n) */
        if (nl_is_word(it)) {
            const ms_param *mp = NULL;
            for (const ms_param *q = t->params; q && q->name; q++)
                if (q->type == MS_P_MODEL && q->pos < 0 && q->model_type) mp = q;
            int mi = mp ? ms_design_find_model(x->d, model_name(x, in, ms_strlower(x->t, it->text))) : -1;
            if (mi >= 0 && ((const ms_modelcard *)x->d->models.v[mi])->type == mp->model_type) {
                bad |= set_param(x, &b, mp, mp->id, it, in, NULL);
                i++;
                continue;
            }
        }
        const ms_param *p = find_pos(t, pos);
        if (!p) {
            ms_error(x->dg, &it->loc, "unexpected '%s' for %s '%s'", nl_item_text(it), t->name, lname);
            i++;
            continue;
        }
        bad |= set_param(x, &b, p, p->id, it, in, NULL);
        pos++, i++;
    }
    if (x->dg->nerr != nerr0 || bad) {
        ms_strmap_put(&x->d->failed, ms_strdup(x->d->arena, fullname), 1);
        return;
    }
    const ms_param *mp = find_param(t, "m");
    if (in->prefix[0] && mp && b.given[mp->id])
        ms_warning(x->dg, &b.ploc[mp->id], "m= of '%s' inside a subcircuit: msspice applies it, times the multipliers around "
                   "it (ngspice 39 applies a top-level instance's m= only)", fullname);
    if (in->mult) {
        /* X ... m=N: parallel copies of what carries current (ngspice: R C L G F I); a voltage
         * output (E H V) keeps its voltage */
        const ms_expr *mv = ms_expr_var(A, MVAR, nameit->loc);
        if (t->flags & MS_EF_SENSES)
            ms_warning(x->dg, &nameit->loc, "'%s' in a multiplied instance senses a source of the instance, which carries "
                       "the current of all the copies: as in ngspice 39, its output is m times that of separate copies",
                       fullname);
        if (mp && (t->flags & MS_EF_M_COPIES)) {
            if (b.given[mp->id]) b.pv[mp->id].e = ms_expr_bin(A, MB_MUL, b.pv[mp->id].e, mv, nameit->loc);
            else { b.pv[mp->id] = (ms_pvalue){mv, in->scope, NULL}; b.given[mp->id] = 1; b.ploc[mp->id] = nameit->loc; }
        } else if (t->flags & MS_EF_COUPLES) {
            ms_warning(x->dg, &nameit->loc, "'%s' couples inductors of a multiplied instance: msspice couples the "
                       "divided inductances with the same k (ngspice 39 keeps the mutual inductance of the undivided ones)",
                       fullname);
        } else if (!(t->flags & MS_EF_M_KEEPS)) {
            ms_error(x->dg, &nameit->loc, "the instance multiplier m= cannot multiply %s '%s'", t->name, fullname);
            return;
        }
    }
    if (t->file_values && file_values(x, &b, in)) {
        ms_strmap_put(&x->d->failed, ms_strdup(x->d->arena, fullname), 1);
        return;
    }
    for (const ms_param *p = t->params; p && p->name; p++)
        if (!b.given[p->id] && (p->flags & MS_PF_REQ))
            ms_error(x->dg, &nameit->loc, "%s '%s' needs parameter '%s' (%s)", t->name, fullname, p->name, p->help);
    if (!x->parasitics_noted && (t->flags & MS_EF_LT_PARASITICS)) {
        static const char *const par[] = {"rser", "lser", "rlshunt", "rpar", "cpar"},
                                 *const shown[] = {"Rser", "Lser", "RLshunt", "Rpar", "Cpar"};
        const ms_param *p;
        int k = first_given_of(t, b.given, par, 5, &p);
        if (k >= 0) {
            ms_note(x->dg, &b.ploc[p->id], "%s= on %s '%s' is LTspice's (ngspice 39 rejects it): msspice simulates "
                    "it as LTspice does, and so every Rser=, Lser=, RLshunt=, Rpar= and Cpar= of the deck",
                    shown[k], t->name, fullname);
            x->parasitics_noted = 1;
        }
    }
    if (!x->ltonly_noted && (t->flags & MS_EF_LT_KEYS)) {
        static const char *const lt[] = {"noiseless", "tol", "pwr", "mfg", "pn", "type", "v", "irms", "ipk", "load",
                                         "tripdv", "tripdt", "wavefile", "chan"},
                                 *const shown[] = {"noiseless", "tol=", "pwr=", "mfg=", "pn=", "type=", "V=", "Irms=",
                                                   "Ipk=", "load", "tripdv=", "tripdt=", "wavefile=", "chan="};
        const ms_param *p;
        int k = first_given_of(t, b.given, lt, 14, &p);
        if (k >= 0) note_ltonly(x, &b.ploc[p->id], shown[k], t->name, fullname);
    }
    if (t == &el_rlgc && !x->wline_noted) {
        ms_note(x->dg, &nameit->loc, "W line '%s' is HSPICE's RLGC line: ngspice 39 reads a W line as a current-controlled "
                "switch, and has no such line: msspice computes it as the O line of the same R, L, G, C", fullname);
        x->wline_noted = 1;
    }
    ms_delem *de = add_bound(x, &b, nameit->loc, node);
    if (!de) {
        ms_error(x->dg, &nameit->loc, "element '%s' is defined twice", fullname);
        ms_note(x->dg, &ms_design_elem(x->d, ms_design_find_elem(x->d, fullname))->e.loc, "first defined here");
        return;
    }
    push_step(x, -1, de->e.index);
    if (t == &el_inductor && x->d->opt_rseries.v.e) add_rseries(x, de, in, lname);
}

typedef struct coefctx { elab *x; inst *in; } coefctx;

static int coef_nonzero(void *ctx, const nl_item *it)
{
    coefctx *cc = ctx;
    const ms_expr *e = nl_item_expr(it, cc->x->d->arena, cc->x->dg);
    double v;
    if (!e || ms_expr_eval(e, cc->in->scope, chk(cc->x), &v) < 0) return -1;
    return v != 0;
}

static void bind_elem(elab *x, const nl_card *c, inst *in)
{
    ms_lowered **low;
    int n;
    coefctx cc = {x, in};
    int r = ms_lower_source(c, x->d->arena, x->dg, coef_nonzero, &cc, &low, &n);
    if (r < 0) {
        const char *full = ms_strlower(x->t, c->it[0]->text);
        ms_strmap_put(&x->d->failed, in->prefix[0] ? ms_sprintf(x->d->arena, "%s%s", in->prefix, full)
                                                     : ms_strdup(x->d->arena, full), 1);
        return;
    }
    if (r == 0) { bind_elem_as(x, c, in, el_lookup(c->it[0]->text)); return; }
    for (int i = 0; i < n; i++) bind_elem_as(x, low[i]->card, in, low[i]->type);
}

/* A name a .param or .func line defines in scope s, defined already by
 * another there (on the same line or another, as a parameter or as a
 * function): the last one replaces the first everywhere in the scope (a
 * function and a parameter live side by side), which is rarely meant. */
static void defined_twice(elab *x, const nl_assign *a, const ms_scope *s)
{
    const char *seen = ms_sprintf(x->t, "%p@%p", (const void *)a, (const void *)s);
    if (ms_strmap_get(&x->defined, seen) >= 0) return;   /* the top level's lines are defined twice over */
    ms_strmap_put(&x->defined, seen, 0);
    const char *key = ms_sprintf(x->t, "%p/%s", (const void *)s, a->name);
    int i = ms_strmap_get(&x->defined, key);
    if (i < 0) {
        ms_strmap_put(&x->defined, key, x->defs.n);
        ms_vec_push(x->t, &x->defs, (void *)a);
        return;
    }
    const nl_assign *first = x->defs.v[i];
    x->defs.v[i] = (void *)a;
    int fa = first->nargs >= 0, fb = a->nargs >= 0;
    if (fa == fb)
        ms_warning(x->dg, &a->loc, "%s '%s' is defined twice: this definition replaces the earlier one everywhere in "
                   "its scope", fb ? "function" : "parameter", a->name);
    else
        ms_warning(x->dg, &a->loc, "'%s' is defined as a %s here and as a %s before: %s() calls the function, '%s' "
                   "alone reads the parameter", a->name, fb ? "function" : "parameter", fa ? "function" : "parameter",
                   a->name, a->name);
    ms_note(x->dg, &first->loc, "the earlier definition of '%s'", a->name);
}

/* The numbers of a .param or .func value that carry letters: SPICE reads
 * the number and its scale suffix and ignores the rest, so "8L" is 8 and
 * "12gram" 1.2e10; said where the letters are no unit that reads right.
 * "25mm/N" is 25m divided by a parameter n: said too, before n is found
 * undefined. */
static void unit_words(elab *x, const ms_expr *e, const char *where)
{
    while (e) {   /* along the left operands iteratively: a sum of 10,000 terms is that deep */
        switch (e->k) {
        case ME_NUM: if (e->text) ms_si_unitless(x->dg, &e->loc, where, e->text); return;
        case ME_VAR: return;
        case ME_CALL:
            for (int i = 0; i < e->nargs; i++) unit_words(x, e->args[i], where);
            return;
        case ME_NEG: case ME_NOT: e = e->a; continue;
        case ME_COND: unit_words(x, e->c, where); unit_words(x, e->b, where); e = e->a; continue;
        case ME_BIN:
            if (e->op == MB_DIV && e->a->k == ME_NUM && e->a->text && e->b->k == ME_VAR) {
                char *both = ms_sprintf(x->t, "%s/%s", e->a->text, e->b->name), sp[160];
                if (ms_si_spelling(both, sp, sizeof sp)) {   /* "25mm/N": a unit, which SPICE does not read */
                    ms_warning(x->dg, &e->a->loc, "%s: '%s' is %g divided by a parameter '%s' (SPICE reads no unit "
                               "after a number): in SI, %s", where, both, e->a->num, e->b->name, sp);
                    return;
                }
            }
            unit_words(x, e->b, where);
            e = e->a;
            continue;
        }
        return;
    }
}

static void define_params(elab *x, const nl_card *c, ms_scope *s)
{
    for (int i = 0; i < c->nas; i++) {
        const nl_assign *a = c->as[i];
        defined_twice(x, a, s);
        unit_words(x, a->e, ms_sprintf(x->t, "%s '%s'", a->nargs >= 0 ? "function" : "parameter", a->name));
        if (a->nargs >= 0) ms_scope_func(s, a->name, a->nargs, a->argn, a->e, a->loc);
        else ms_scope_param(s, a->name, a->e, s, a->loc);
    }
}

/* X<name> <nodes...> <subckt> [params:] [k=v ...] */
/* The item of an X card that names its subcircuit: the last word before
 * the first k=v (and a "params:"); 0 if there is none. *keys: the first
 * k=v's key (nit if none). */
static int instance_name_at(const nl_card *c, int *keys)
{
    int j = c->nit;
    for (int i = 1; i < c->nit; i++)
        if (c->it[i]->k == NL_I_EQ) { j = i - 1; break; }
    *keys = j;
    int nm = j - 1;
    while (nm >= 1 && nl_is_word(c->it[nm]) && !strcasecmp(c->it[nm]->text, "params:")) nm--;
    return nm >= 1 && nl_is_word(c->it[nm]) ? nm : 0;
}

/* How many elements and instances a definition expands to, its nested
 * instances included (memo: definitions already counted; a definition being
 * counted, or one nested too deep, counts as nothing: bind_instance reports
 * those). Checked before anything is expanded, so that a deck whose
 * instances multiply past any circuit msspice can solve is an error at
 * once, not minutes of expansion. */
typedef struct sizememo { const nl_subckt *def; double n; } sizememo;

static double expansion_size(const nl_subckt *def, int depth, ms_vec *memo, ms_arena *a)
{
    for (int i = 0; i < memo->n; i++) {
        const sizememo *m = memo->v[i];
        if (m->def == def) return m->n;
    }
    sizememo *m = ms_alloc(a, sizeof *m);
    *m = (sizememo){def, 0};
    ms_vec_push(a, memo, m);   /* 0 while it is counted: a cycle adds nothing */
    double n = 0;
    for (int i = 0; i < def->body.n && depth < MAX_DEPTH; i++) {
        const nl_card *c = def->body.v[i];
        if (c->k != NL_C_ELEM) continue;
        n += 1;
        int keys, nm = tolower((unsigned char)c->it[0]->text[0]) == 'x' ? instance_name_at(c, &keys) : 0;
        const nl_subckt *sub = nm ? nl_find_subckt(def, ms_strlower(a, c->it[nm]->text)) : NULL;
        if (sub) n += expansion_size(sub, depth + 1, memo, a);
    }
    m->n = n;
    return n;
}

/* An X card with the commas and parentheses of its node list dropped (SPICE
 * separates fields by them: "X1 (a b) filt"); c itself if it has none. */
static const nl_card *instance_fields(elab *x, const nl_card *c)
{
    int end = c->nit, n = 0;
    for (int i = 1; i < c->nit; i++)
        if (c->it[i]->k == NL_I_EQ) { end = i - 1; break; }
    for (int i = 1; i < end; i++) n += c->it[i]->k == NL_I_COMMA || c->it[i]->k == NL_I_LPAREN || c->it[i]->k == NL_I_RPAREN;
    if (!n) return c;
    nl_card *f = ms_alloc(x->t, sizeof *f);
    *f = *c;
    f->it = ms_alloc(x->t, (size_t)c->nit * sizeof *f->it);
    f->nit = 0;
    for (int i = 0; i < c->nit; i++)
        if (i >= end || !(c->it[i]->k == NL_I_COMMA || c->it[i]->k == NL_I_LPAREN || c->it[i]->k == NL_I_RPAREN))
            f->it[f->nit++] = c->it[i];
    return f;
}

static void bind_instance(elab *x, const nl_card *c, inst *in, int depth)
{
    c = instance_fields(x, c);
    const char *xname = ms_strlower(x->t, c->it[0]->text);
    int j, nm = instance_name_at(c, &j);
    if (!nm) {
        ms_error(x->dg, &c->it[0]->loc, "instance '%s' needs a subcircuit name", xname);
        return;
    }
    const char *sname = ms_strlower(x->t, c->it[nm]->text);
    const nl_subckt *def = nl_find_subckt(in->def, sname);
    if (!def) {
        ms_error(x->dg, &c->it[nm]->loc, "unknown subcircuit '%s'", sname);
        return;
    }
    for (const inst *up = in; up; up = up->parent)
        if (up->def == def) {
            ms_error(x->dg, &c->it[0]->loc, "subcircuit '%s' instantiates itself", sname);
            return;
        }
    if (depth >= MAX_DEPTH) {
        ms_error(x->dg, &c->it[0]->loc, "subcircuits nested more than %d deep", MAX_DEPTH);
        return;
    }
    int nnodes = nm - 1;
    if (nnodes != def->nport) {
        ms_error(x->dg, &c->it[0]->loc, "instance '%s' connects %d node%s, subcircuit '%s' has %d port%s", xname,
                 nnodes, nnodes == 1 ? "" : "s", sname, def->nport, def->nport == 1 ? "" : "s");
        ms_note(x->dg, &def->loc, "'%s' is defined here", sname);
        return;
    }
    for (int i = 1; i <= nnodes; i++)
        if (!nl_is_word(c->it[i])) {
            ms_error(x->dg, &c->it[i]->loc, "expected a node name, found '%s'", nl_item_text(c->it[i]));
            return;
        }
    inst sub = {0};
    sub.prefix = ms_sprintf(x->t, "%s%s.", in->prefix, xname);
    sub.def = def;
    sub.parent = in;
    ms_strmap_init(&sub.ports);
    for (int i = 0; i < nnodes; i++) {
        const char *pn = ms_strlower(x->t, def->port[i]->text);
        int node = map_node(x, in, c->it[i + 1]);
        /* a port named gnd is ground inside, whatever the instance connects there (ngspice) */
        if (!strcmp(pn, "gnd")) {
            if (node != 0)
                ms_warning(x->dg, &c->it[i + 1]->loc, "port '%s' of '%s' is the ground node: '%s' connected there is not "
                           "connected to anything inside '%s' (as in ngspice)", def->port[i]->text, sname,
                           c->it[i + 1]->text, xname);
            continue;
        }
        ms_strmap_put(&sub.ports, pn, node);
    }
    /* Defaults are evaluated in the instance's own scope, overrides in the caller's. */
    sub.scope_index = new_scope(x, def->parent == &x->k->top ? x->d->global : in->scope, &sub.scope);
    int ok = 1;
    for (int i = 0; i < def->npitem; i += 3) {
        const nl_item *kit = def->pitem[i];
        if (!nl_is_word(kit) || i + 2 >= def->npitem || def->pitem[i + 1]->k != NL_I_EQ) {
            ms_error(x->dg, &kit->loc, "subcircuit parameters must be written name=value");
            ok = 0;
            break;
        }
        const ms_expr *e = nl_item_expr(def->pitem[i + 2], x->d->arena, x->dg);
        if (!e) { ok = 0; break; }
        ms_scope_param(sub.scope, ms_strlower(x->t, kit->text), e, sub.scope, kit->loc);
    }
    const ms_expr *mexpr = NULL;
    ms_loc mloc = c->it[0]->loc;
    for (int i = j; ok && i < c->nit; i += 3) {
        const nl_item *kit = c->it[i];
        if (!nl_is_word(kit) || i + 2 >= c->nit || c->it[i + 1]->k != NL_I_EQ) {
            ms_error(x->dg, &kit->loc, "instance parameters must be written name=value");
            break;
        }
        const char *pn = ms_strlower(x->t, kit->text);
        if (!strcmp(pn, "m") && ms_scope_find_local(sub.scope, pn) < 0) {   /* the multiplier (unless a parameter) */
            mexpr = nl_item_expr(c->it[i + 2], x->d->arena, x->dg);
            mloc = kit->loc;
            continue;
        }
        if (ms_scope_find_local(sub.scope, pn) < 0) {
            ms_error(x->dg, &kit->loc, "subcircuit '%s' has no parameter '%s'", sname, pn);
            continue;
        }
        const ms_expr *e = nl_item_expr(c->it[i + 2], x->d->arena, x->dg);
        if (e) ms_scope_param(sub.scope, pn, e, in->scope, kit->loc);
    }
    if (mexpr || in->mult) {
        const ms_expr *pe = in->mult ? ms_expr_var(x->d->arena, MVAR, mloc) : NULL;
        if (mexpr && in->prefix[0])
            ms_warning(x->dg, &mloc, "m= of '%s' inside a subcircuit: msspice applies it, times the multipliers around it "
                       "(ngspice 39 applies a top-level instance's m= only)", ms_sprintf(x->t, "%s%s", in->prefix, xname));
        ms_scope_param(sub.scope, MVAR, mexpr && pe ? ms_expr_bin(x->d->arena, MB_MUL, pe, mexpr, mloc) : mexpr ? mexpr : pe,
                       in->scope, mloc);
        sub.mult = 1;
    }
    if (ok) expand(x, &sub, depth + 1);
    ms_strmap_free(&sub.ports);
}

static void expand(elab *x, inst *in, int depth)
{
    const nl_subckt *def = in->def;
    for (int i = 0; i < def->body.n; i++) {
        const nl_card *c = def->body.v[i];
        if (c->k == NL_C_PARAM || c->k == NL_C_FUNC) define_params(x, c, in->scope);
    }
    push_step(x, in->scope_index, -1);   /* failed parameters stay silent where used */
    /* a subcircuit's own .model cards, one set per instance ("x1.name"), in its scope */
    for (int i = 0; in->prefix[0] && i < def->body.n; i++) {
        const nl_card *c = def->body.v[i];
        if (c->k != NL_C_DOT || strcasecmp(c->dot, ".model") || !card_active(x, in, c)) continue;
        ms_modelcard *mc = ms_model_read(x->d, c, in->scope, in->prefix, x->dg);
        if (!mc) continue;
        ms_kv *kv = ms_xcalloc((size_t)mc->n + 1, sizeof *kv);
        ms_modelval m;
        ms_eval_model(mc, chk(x), kv, &m);
        ms_free(kv);
    }
    for (int i = 0; i < def->body.n; i++) {
        const nl_card *c = def->body.v[i];
        if (c->k != NL_C_ELEM || !card_active(x, in, c)) continue;
        if (tolower((unsigned char)c->it[0]->text[0]) == 'x') bind_instance(x, c, in, depth);
        else bind_elem(x, c, in);
    }
}

/* .options rshunt= and cshunt= (ngspice): a resistor and a capacitor from
 * every node to ground, named "rshunt(NODE)" and "cshunt(NODE)" (no card
 * can write such a name), their values the option's expression. */
static void add_shunts(elab *x)
{
    const ms_optvalue *opt[2] = {&x->d->opt_rshunt, &x->d->opt_cshunt};
    const ms_elem_type *type[2] = {&el_resistor, &el_capacitor};
    int nnodes = x->d->nnodes;
    for (int k = 0; k < 2; k++) {
        if (!opt[k]->v.e) continue;
        const ms_param *p = find_pos(type[k], 0);
        for (int n = 1; n < nnodes; n++) {
            int *node = ms_alloc(x->d->arena, 2 * sizeof *node);
            node[0] = n;
            const char *name = ms_sprintf(x->t, "%s(%s)", k ? "cshunt" : "rshunt", (const char *)x->d->nodes.v[n]);
            binding b = blank(x, type[k], name);
            b.pv[p->id] = opt[k]->v;
            b.given[p->id] = 1;
            b.ploc[p->id] = opt[k]->loc;
            ms_delem *de = add_bound(x, &b, opt[k]->loc, node);
            if (!de) continue;
            push_step(x, -1, de->e.index);
        }
    }
}

/* ------------------------------------------------------------ references */

static const char *article(const char *noun) { return strchr("aeiou", noun[0]) ? "an" : "a"; }

static void resolve_refs(elab *x)
{
    ms_design *dsn = x->d;
    for (int i = 0; i < dsn->elems.n; i++) {
        ms_delem *de = ms_design_elem(dsn, i);
        const ms_elem *e = &de->e;
        for (const ms_param *p = e->type->params; p && p->name; p++) {
            if (!de->e.given[p->id]) continue;
            const char *name = ms_sval(e, p->id);
            if (p->type == MS_P_ELEM) {
                int r = ms_design_find_elem(dsn, name);
                if (r < 0) {
                    if (!ms_design_failed_elem(dsn, name))
                        ms_error(x->dg, ms_ploc(e, p->id), "%s '%s' of '%s' is not in the circuit", p->ref_what, name, e->name);
                    continue;
                }
                const ms_elem_type *rt = ms_design_elem(dsn, r)->e.type;
                if (p->ref_type && rt != p->ref_type) {
                    ms_error(x->dg, ms_ploc(e, p->id), "'%s' of '%s' must be %s %s, not %s %s", name, e->name,
                             article(p->ref_type->name), p->ref_type->name, article(rt->name), rt->name);
                    continue;
                }
                *ms_delem_ref(de, p->id) = r;
            } else if (p->type == MS_P_MODEL) {
                int m = ms_design_find_model(dsn, name);
                if (m < 0) {
                    ms_error(x->dg, ms_ploc(e, p->id), "no .model '%s' for '%s'", name, e->name);
                    continue;
                }
                const ms_modelcard *mc = dsn->models.v[m];
                if (p->model_type && mc->type != p->model_type) {
                    ms_error(x->dg, ms_ploc(e, p->id), "model '%s' of '%s' is %s %s, not %s %s", mc->name, e->name,
                             article(mc->type->name), mc->type->name, article(p->model_type->name), p->model_type->name);
                    continue;
                }
                *ms_delem_ref(de, p->id) = m;
            }
        }
    }
}

/* The radiators on one enclosure are coupled through its field: an element
 * "coupling(NAME)" (no card can write the name) for each enclosure with two
 * or more, stamping their mutual terms (elements/radcouple.c). */
static void add_couplings(elab *x)
{
    ms_design *dsn = x->d;
    int ne = dsn->elems.n;
    for (int m = 0; m < dsn->models.n; m++) {
        const ms_modelcard *mc = dsn->models.v[m];
        if (mc->type != &el_model_enclosure) continue;
        int rad[EL_BODY_MAX], n = 0;
        for (int i = 0; i < ne; i++) {
            const ms_delem *de = ms_design_elem(dsn, i);
            if (el_radiator_body_model(de) != m) continue;
            if (n == EL_BODY_MAX) {
                ms_error(x->dg, &de->e.loc, "radiator '%s': enclosure '%s' has %d radiators already, as many as one "
                         "enclosure takes", de->e.name, mc->name, EL_BODY_MAX);
                break;
            }
            rad[n++] = i;
        }
        int dia_at[EL_BODY_MAX], nd = 0;
        for (int i = 0; i < ne; i++) {
            const ms_delem *de = ms_design_elem(dsn, i);
            if (el_zfea_body_model(de) != m) continue;
            if (n + nd == EL_BODY_MAX) {   /* the body's sources: its radiators and diaphragms together */
                ms_error(x->dg, &de->e.loc, "%s '%s': enclosure '%s' has %d radiators and diaphragms already, as "
                         "many as one enclosure takes", de->e.type->prefix, de->e.name, mc->name, EL_BODY_MAX);
                break;
            }
            dia_at[nd++] = i;
        }
        for (int q = 0; q < nd && (n || nd > 1); q++) {   /* a diaphragm on it, its radiators and other diaphragms */
            int i = dia_at[q];
            const ms_delem *dia = ms_design_elem(dsn, i);
            binding b = blank(x, &el_feacouple, ms_sprintf(x->t, "coupling(%s,%s)", mc->name, dia->e.name));
            b.given[0] = 1;
            b.sval[0] = dia->e.name;
            b.ploc[0] = dia->e.loc;
            for (int k = 0; k < n; k++) {
                const ms_delem *r = ms_design_elem(dsn, rad[k]);
                b.given[k + 1] = 1;
                b.sval[k + 1] = r->e.name;
                b.ploc[k + 1] = r->e.loc;
            }
            for (int c = 0, k = EL_BODY_MAX + 1; c < nd; c++) {   /* the other diaphragms, after the radiators' ids */
                if (c == q) continue;
                const ms_delem *o = ms_design_elem(dsn, dia_at[c]);
                b.given[k] = 1;
                b.sval[k] = o->e.name;
                b.ploc[k++] = o->e.loc;
            }
            ms_delem *de = add_bound(x, &b, mc->loc, NULL);
            if (!de) continue;
            *ms_delem_ref(de, 0) = i;
            for (int k = 0; k < n; k++) *ms_delem_ref(de, k + 1) = rad[k];
            for (int c = 0, k = EL_BODY_MAX + 1; c < nd; c++)
                if (c != q) *ms_delem_ref(de, k++) = dia_at[c];
            push_step(x, -1, de->e.index);
        }
        if (n < 2) continue;
        binding b = blank(x, &el_radcouple, ms_sprintf(x->t, "coupling(%s)", mc->name));
        for (int k = 0; k < n; k++) {
            const ms_delem *r = ms_design_elem(dsn, rad[k]);
            b.given[k] = 1;
            b.sval[k] = r->e.name;
            b.ploc[k] = r->e.loc;
        }
        ms_delem *de = add_bound(x, &b, mc->loc, NULL);
        if (!de) continue;
        for (int k = 0; k < n; k++) *ms_delem_ref(de, k) = rad[k];
        push_step(x, -1, de->e.index);
    }
}

/* ------------------------------------------------------------- driver */

typedef struct topctx { elab *x; inst *top; } topctx;

static int top_active(void *ctx, const nl_card *c)
{
    topctx *t = ctx;
    return card_active(t->x, t->top, c);
}

ms_design *ms_elab(const nl_deck *k, int flags, const ms_common *cm, ms_diag *dg)
{
    elab x = {.k = k, .d = ms_design_new(), .dg = dg, .t = ms_arena_new()};
    ms_strmap_init(&x.digested);
    ms_strmap_init(&x.defined);
    ms_design *dsn = x.d;
    dsn->title = ms_strdup(dsn->arena, k->title);
    dsn->topfile = k->topfile;
    dsn->digest = k->digest;
    for (int i = 0; i < k->top.body.n; i++) {
        const nl_card *c = k->top.body.v[i];
        if (c->k == NL_C_PARAM || c->k == NL_C_FUNC) define_params(&x, c, dsn->global);
    }
    inst top = {.prefix = "", .def = &k->top, .scope = dsn->global, .scope_index = 0};
    ms_strmap_init(&top.ports);
    topctx tc = {&x, &top};
    ms_dots_read(k, dsn, MS_DOT_BEFORE_ELEMENTS, dg, top_active, &tc);
    check_models(&x);
    ms_vec memo = {0};
    double size = expansion_size(&k->top, 0, &memo, x.t);
    long most = cm && cm->max_expanded > 0 ? cm->max_expanded : MS_MAX_EXPANDED;
    if (size > most)
        ms_error(dg, NULL, "the deck expands to %.4g elements and subcircuit instances, more than %ld: subcircuits "
                 "holding several instances of others multiply them level by level", size, most);
    else {
        expand(&x, &top, 0);
        add_shunts(&x);
    }
    ms_strmap_free(&top.ports);
    resolve_refs(&x);
    if (!dg->nerr) add_couplings(&x);
    ms_design_index_nodes(dsn);   /* every element is in */
    /* not expanded: the output lines would only report that the circuit has nothing */
    if (size <= most) ms_dots_read(k, dsn, MS_DOT_AFTER_ELEMENTS, dg, top_active, &tc);
    for (int k = 0; k < ms_design_nsweeps(dsn); k++) {
        double *f;
        ms_eval_sweep(ms_design_sweep(dsn, k), chk(&x), &f);
        ms_free(f);
    }
    ms_strmap_free(&x.digested);
    ms_strmap_free(&x.defined);
    ms_arena_free(&x.t);
    ms_free(x.ck.val);
    ms_free(x.ck.state);
    ms_store_free(&x.ck.store);
    if (dg->nerr) return dsn;   /* the final checks only for a deck without errors */
    ms_loc where = {k->topfile, 1, 1};
    if (!dsn->elems.n && !((flags & MS_ELAB_NO_ANALYSIS) && dsn->models.n)) {
        ms_error(dg, &where, "the deck has no elements");
        return dsn;
    }
    if (!dsn->sweep.given && !(flags & MS_ELAB_NO_ANALYSIS)) {
        ms_error(dg, &where, "no .ac analysis in the deck");
        return dsn;
    }
    if (!dsn->nprint) ms_print_default(dsn);
    /* the air speed in every port, watched for the vport warning */
    for (int i = 0; dsn->vport > 0 && i < dsn->elems.n; i++) {
        const ms_elem *e = &ms_design_elem(dsn, i)->e;
        if (!(e->type->flags & MS_EF_PORT)) continue;
        const char *args[1] = {e->name};
        ms_print *p = ms_print_bind(dsn, "u", args, &e->loc, 1, &e->loc, dg);
        if (p) ms_vec_push(dsn->arena, &dsn->portwatch, (void *)ms_print_add_measured(dsn, p));
    }
    return dsn;
}
