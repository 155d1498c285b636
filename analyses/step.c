#include "step.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../elements/registry.h"
#include "../util/xalloc.h"
#include "dots.h"
#include "doe.h"
#include "meas.h"

#define MAXVARIANTS 10000000

enum { K_LIST, K_LIN, K_DEC, K_OCT };

typedef struct stepline {
    const char *name;            /* lower case: the column's name */
    int slot;
    int kind;
    int nv;
    const ms_expr **v;
    ms_loc loc, nameloc;
    int hidden;                  /* temp, a source or a model's key (step_target): no .param */
} stepline;

struct ms_stepplan {
    int n;
    stepline line[MS_STEP_MAXLINES];
};

/* LTspice steps more than parameters: the circuit's temperature (.step temp),
 * a source's value (.step V1, its DC value: no AC effect) and a model's
 * parameter (.step RES rmod(r), written TYPE NAME(KEY)). Each is a hidden
 * parameter of the design, which the stepped value reads, its value at
 * first what the deck gives. The column's name is *name; -1 after an
 * error, else the slot. */
static int step_target(ms_design *dsn, const nl_card *c, int *pi, const char **name, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    int i = *pi;
    const nl_item *w = c->it[i];
    const char *lw = ms_strlower(A, w->text);
    if (!strcmp(lw, "temp")) {   /* the circuit's temperature: .temp, else .options temp, else 27 */
        *pi = i + 1;
        *name = "temp";
        ms_optvalue *o = &dsn->opt_ctemp;
        const ms_expr *was = o->v.e ? o->v.e : dsn->opt_temp.v.e ? dsn->opt_temp.v.e : ms_expr_num(A, 27, w->loc);
        int slot = ms_scope_param(dsn->global, "<step:temp>", was, o->v.e ? o->v.s : dsn->global, w->loc);
        o->v = (ms_pvalue){ms_expr_var(A, "<step:temp>", w->loc), dsn->global, NULL};
        if (!o->loc.file) o->loc = w->loc;
        return slot;
    }
    if (i + 4 < c->nit && c->it[i + 2]->k == NL_I_LPAREN && nl_is_word(c->it[i + 1]) && nl_is_word(c->it[i + 3]) &&
        c->it[i + 4]->k == NL_I_RPAREN) {   /* TYPE NAME(KEY): a model's parameter */
        const char *mname = ms_strlower(A, c->it[i + 1]->text), *key = ms_strlower(A, c->it[i + 3]->text);
        int m = ms_design_find_model(dsn, mname);
        if (m < 0) { ms_error(dg, &c->it[i + 1]->loc, "no .model '%s' to step", mname); return -1; }
        ms_modelcard *mc = dsn->models.v[m];
        if (el_model_lookup(w->text) != mc->type) {
            ms_error(dg, &w->loc, "model '%s' is of type %s, not %s", mname, mc->type->name, w->text);
            return -1;
        }
        *pi = i + 5;
        *name = ms_sprintf(A, "%s(%s)", mname, key);
        const char *hidden = ms_sprintf(A, "<step:%s>", *name);
        int j = 0;
        while (j < mc->n && strcmp(mc->kv[j].key, key)) j++;
        if (j == mc->n) {   /* a key the card does not give: it joins the card */
            ms_kv *kv = ms_alloc(A, (size_t)(mc->n + 1) * sizeof *kv);
            ms_pvalue *pv = ms_alloc(A, (size_t)(mc->n + 1) * sizeof *pv);
            memcpy(kv, mc->kv, (size_t)mc->n * sizeof *kv);
            memcpy(pv, mc->pv, (size_t)mc->n * sizeof *pv);
            kv[j] = (ms_kv){.key = key, .text = "{...}", .loc = c->it[i + 3]->loc, .vloc = c->it[i + 3]->loc};
            mc->kv = kv;
            mc->pv = pv;
            mc->n++;
        }
        const ms_expr *was = mc->pv[j].e;
        int slot = ms_scope_param(dsn->global, hidden, was ? was : ms_expr_num(A, 0, w->loc), was ? mc->pv[j].s : dsn->global,
                                  w->loc);
        mc->pv[j] = (ms_pvalue){ms_expr_var(A, hidden, c->it[i + 3]->loc), dsn->global, NULL};
        return slot;
    }
    int e = ms_design_find_elem(dsn, lw);
    if (e >= 0 && (ms_design_elem(dsn, e)->e.type->flags & (MS_EF_VSOURCE | MS_EF_ISOURCE))) {
        *pi = i + 1;
        *name = lw;
        ms_warning(dg, &w->loc, "'.step %s' steps the DC value of %s, which changes nothing in an AC analysis: every "
                   "variant is the same (step a parameter that its AC value or the circuit reads)", w->text, lw);
        return ms_scope_param(dsn->global, ms_sprintf(A, "<step:%s>", lw), ms_expr_num(A, 0, w->loc), dsn->global, w->loc);
    }
    ms_error(dg, &w->loc, ".step steps a parameter (param NAME), temp, an independent source (V1) or a model's "
             "parameter (TYPE MODEL(KEY)), found '%s'", w->text);
    return -1;
}

/* .step [dec|oct|lin] param NAME values... (and the targets of step_target) */
static void read_step(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (dsn->doe) { ms_error(dg, &c->loc, ".step and .doe do not go together: the .doe's runs are the variants"); return; }
    if (!dsn->steps) dsn->steps = ms_alloc(A, sizeof *dsn->steps);
    struct ms_stepplan *sp = dsn->steps;
    int i = 0, kind = K_LIST;
    if (i < c->nit && nl_is_word(c->it[i])) {
        const char *w = c->it[i]->text;
        if (!strcasecmp(w, "dec")) { kind = K_DEC; i++; }
        else if (!strcasecmp(w, "oct")) { kind = K_OCT; i++; }
        else if (!strcasecmp(w, "lin")) { kind = K_LIN; i++; }
    }
    if (i >= c->nit || !nl_is_word(c->it[i])) {
        ms_error(dg, i < c->nit ? &c->it[i]->loc : &c->loc,
                 ".step steps parameters: write '.step param NAME ...' (list, start stop incr, or dec/oct)");
        return;
    }
    int target = -1;
    const nl_item *nameit = c->it[i];
    const char *name;
    if (strcasecmp(c->it[i]->text, "param")) {
        int k = i;
        if ((target = step_target(dsn, c, &k, &name, dg)) < 0) return;
        i = k;
    } else {
        i++;
        if (i >= c->nit || !nl_is_word(c->it[i])) { ms_error(dg, &c->loc, ".step param needs a parameter name"); return; }
        nameit = c->it[i++];
        name = ms_strlower(A, nameit->text);
    }
    if (i < c->nit && nl_is_word(c->it[i]) && !strcasecmp(c->it[i]->text, "list")) {
        if (kind != K_LIST) { ms_error(dg, &c->it[i]->loc, "'list' and '%s' do not go together", c->it[0]->text); return; }
        i++;
    } else if (kind == K_LIST) kind = K_LIN;
    int nv = c->nit - i;
    if (kind == K_LIST && nv < 1) { ms_error(dg, &c->loc, ".step param %s list needs at least one value", name); return; }
    if (kind != K_LIST && nv != 3) {
        ms_error(dg, &c->loc, kind == K_LIN ? ".step param %s needs a start, a stop and an increment (or 'list')"
                                           : ".step %s param %s needs a start, a stop and a point count",
                 kind == K_LIN ? name : c->it[0]->text, name);
        return;
    }
    const ms_expr **v = ms_alloc(A, (size_t)nv * sizeof *v);
    for (int j = 0; j < nv; j++)
        if (!(v[j] = nl_item_expr(c->it[i + j], A, dg))) return;
    for (int j = 0; j < sp->n; j++)
        if (!strcmp(sp->line[j].name, name)) {
            ms_error(dg, &nameit->loc, "parameter '%s' is stepped twice", name);
            ms_note(dg, &sp->line[j].nameloc, "first stepped here");
            return;
        }
    if (sp->n == MS_STEP_MAXLINES) {
        ms_error(dg, &c->loc, "at most %d .step lines (nested, the first outermost)", MS_STEP_MAXLINES);
        return;
    }
    int slot = target >= 0 ? target : ms_scope_find_local(dsn->global, name);
    /* LTspice steps names that no .param defines: define it, with the
     * first value, so that the deck evaluates on its own */
    if (slot < 0) slot = ms_scope_param(dsn->global, name, v[0], dsn->global, nameit->loc);
    sp->line[sp->n++] = (stepline){name, slot, kind, nv, v, c->loc, nameit->loc, target >= 0};
}

void ms_define_varied(ms_design *dsn, const nl_item *name, const nl_item *v)
{
    const char *n = ms_strlower(dsn->arena, name->text);
    if (ms_scope_find_local(dsn->global, n) >= 0 || !nl_is_value(v)) return;
    ms_diag q;   /* quiet: the card's own reading reports its errors */
    ms_diag_init(&q);
    q.quiet = 1;
    const ms_expr *e = nl_item_expr(v, dsn->arena, &q);
    ms_diag_free(&q);
    if (e) ms_scope_param(dsn->global, n, e, dsn->global, name->loc);
}

void ms_define_keys(ms_design *dsn, const nl_card *c, const char *const *skip)
{
    for (int i = 0; i + 2 < c->nit; i++) {
        if (!nl_is_key(c, i)) continue;
        int skipped = 0;
        for (int j = 0; skip && skip[j]; j++) {
            size_t n = strlen(skip[j]);
            skipped |= skip[j][n - 1] == '.' ? !strncasecmp(c->it[i]->text, skip[j], n)
                                             : !strcasecmp(c->it[i]->text, skip[j]);
        }
        if (!skipped) ms_define_varied(dsn, c->it[i], c->it[i + 2]);
    }
}

/* .step [dec|oct|lin] param NAME [list] FIRST ...: NAME, if no .param defines it */
static void define_step(ms_design *dsn, const nl_card *c)
{
    int i = 0;
    if (i < c->nit && nl_is_word(c->it[i]) &&
        (!strcasecmp(c->it[i]->text, "dec") || !strcasecmp(c->it[i]->text, "oct") || !strcasecmp(c->it[i]->text, "lin")))
        i++;
    if (i + 2 >= c->nit || !nl_is_word(c->it[i]) || strcasecmp(c->it[i]->text, "param") || !nl_is_word(c->it[i + 1]))
        return;
    const nl_item *name = c->it[i + 1];
    i += 2;
    if (nl_is_word(c->it[i]) && !strcasecmp(c->it[i]->text, "list")) i++;
    if (i < c->nit) ms_define_varied(dsn, name, c->it[i]);
}

int ms_step_is_stepped(const ms_design *dsn, int slot)
{
    for (int j = 0; dsn->steps && j < dsn->steps->n; j++)
        if (dsn->steps->line[j].slot == slot) return 1;
    return 0;
}

/* A stepped name that nothing reads is a typo, or a parameter shadowed in
 * a subcircuit: say so, as every variant would be the same. */
static void finish_step(ms_design *dsn, ms_diag *dg)
{
    for (int j = 0; dsn->steps && j < dsn->steps->n; j++) {
        const stepline *l = &dsn->steps->line[j];
        if (!l->hidden && !ms_design_reads(dsn, l->slot) && !ms_meas_reads(dsn, l->slot))
            ms_warning(dg, &l->nameloc, "stepped parameter '%s' is read by nothing in the deck: every variant is the same",
                       l->name);
    }
}

const ms_dot ms_dot_step = {".step", MS_DOT_AFTER_ELEMENTS, 2, 0, read_step, finish_step, define_step};

/* The values of one line, from its evaluated numbers x[nv]. */
static int line_values(const stepline *l, const double *x, double **out, ms_diag *dg)
{
    *out = NULL;
    if (l->kind == K_LIST) {
        *out = ms_xmalloc((size_t)l->nv * sizeof **out);
        memcpy(*out, x, (size_t)l->nv * sizeof **out);
        return l->nv;
    }
    double a = x[0], b = x[1], s = x[2], dn;
    if (l->kind == K_LIN) {
        if (s == 0 || (b != a && (b - a) / s < 0)) {
            ms_error(dg, &l->loc, ".step param %s: the increment %g does not lead from %g to %g", l->name, s, a, b);
            return -1;
        }
        dn = floor((b - a) / s + 1e-9) + 1;
    } else {
        if (!(a > 0) || !(b >= a)) {
            ms_error(dg, &l->loc, ".step %s param %s needs 0 < start <= stop (got %g, %g)", l->kind == K_DEC ? "dec" : "oct",
                     l->name, a, b);
            return -1;
        }
        if (s != floor(s) || s < 1) {
            ms_error(dg, &l->loc, ".step %s param %s: the point count must be a positive integer (got %g)",
                     l->kind == K_DEC ? "dec" : "oct", l->name, s);
            return -1;
        }
        dn = floor(s * (l->kind == K_DEC ? log10(b / a) : log2(b / a)) + 1e-9) + 1;
    }
    if (dn > MAXVARIANTS) { ms_error(dg, &l->loc, ".step param %s gives %.0f values: too many", l->name, dn); return -1; }
    int n = (int)dn;
    *out = ms_xmalloc((size_t)n * sizeof **out);
    /* each value from its index, so that no rounding accumulates */
    for (int k = 0; k < n; k++)
        (*out)[k] = l->kind == K_LIN ? a + k * s : a * pow(l->kind == K_DEC ? 10.0 : 2.0, k / s);
    return n;
}

int ms_step_variants(const ms_design *dsn, const ms_override *base, int nbase, ms_variants *out, ms_common *cm)
{
    memset(out, 0, sizeof *out);
    out->n = 1;
    const struct ms_stepplan *sp = dsn->steps;
    if (dsn->doe) return ms_doe_variants(dsn, base, nbase, out, cm) < 0 ? -1 : 0;
    int nac = dsn->acslot >= 0 ? ms_design_nsweeps(dsn) : 0;   /* several .ac lines: the outermost column "ac" */
    if ((!sp || !sp->n) && !nac) return 0;
    if (!sp || !sp->n) {
        out->n = nac;
        out->nstep = 1;
        out->name[0] = "ac";
        out->slot[0] = dsn->acslot;
        out->val = ms_xmalloc((size_t)nac * sizeof *out->val);
        for (int v = 0; v < nac; v++) out->val[v] = v + 1;
        return 0;
    }
    ms_values *bv = ms_design_eval(dsn, base, nbase, cm);
    if (bv->nerr) { ms_values_free(&bv); return -1; }
    ms_eval ev;
    ms_values_evaluator(bv, &ev, cm->d);
    double *vals[MS_STEP_MAXLINES] = {0};
    int cnt[MS_STEP_MAXLINES], rc = 0;
    double total = 1;
    for (int j = 0; j < sp->n && !rc; j++) {
        const stepline *l = &sp->line[j];
        double *x = ms_xmalloc((size_t)l->nv * sizeof *x);
        for (int q = 0; q < l->nv && !rc; q++)
            if (ms_expr_eval(l->v[q], dsn->global, &ev, &x[q])) rc = -1;
        if (!rc && (cnt[j] = line_values(l, x, &vals[j], cm->d)) < 0) rc = -1;
        ms_free(x);
        if (!rc) total *= cnt[j];
    }
    ms_values_free(&bv);
    if (nac) total *= nac;
    if (!rc && total > MAXVARIANTS) {
        ms_error(cm->d, &sp->line[0].loc, "the .step lines give %.0f variants: too many (at most %d)", total, MAXVARIANTS);
        rc = -1;
    }
    if (!rc) {
        int n = (int)total, a = nac ? 1 : 0, ns = sp->n + a;
        out->n = n;
        out->nstep = ns;
        out->val = ms_xmalloc((size_t)n * (size_t)ns * sizeof *out->val);
        if (a) { out->name[0] = "ac"; out->slot[0] = dsn->acslot; }
        for (int j = 0; j < sp->n; j++) { out->name[a + j] = sp->line[j].name; out->slot[a + j] = sp->line[j].slot; }
        /* the first line outermost: its index changes slowest; the .ac lines outside them all */
        for (int v = 0; v < n; v++) {
            int rest = v;
            for (int j = sp->n - 1; j >= 0; j--) {
                out->val[(size_t)v * ns + a + j] = vals[j][rest % cnt[j]];
                rest /= cnt[j];
            }
            if (a) out->val[(size_t)v * ns] = rest + 1;
        }
    }
    for (int j = 0; j < sp->n; j++) ms_free(vals[j]);
    return rc;
}

void ms_variants_free(ms_variants *v)
{
    ms_free(v->val);
    memset(v, 0, sizeof *v);
}
