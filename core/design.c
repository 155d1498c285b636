#include "design.h"
#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/impulse.h"
#include "../util/sivalue.h"
#include "../util/units.h"
#include "../util/xalloc.h"
#include "common.h"
#include "quantity.h"
#include "medium.h"
#include "quantity.h"
#include "geometry.h"
#include "validity.h"

ms_design *ms_design_new(void)
{
    ms_arena *a = ms_arena_new();
    ms_design *dsn = ms_alloc(a, sizeof *dsn);
    dsn->arena = a;
    dsn->title = "";
    dsn->params = ms_params_new(a);
    dsn->global = ms_scope_new(dsn->params, NULL);
    dsn->acslot = -1;
    ms_vec_push(a, &dsn->scopes, dsn->global);
    ms_strmap_init(&dsn->nodemap);
    ms_strmap_init(&dsn->elemmap);
    ms_strmap_init(&dsn->modelmap);
    ms_strmap_init(&dsn->failed);
    ms_strmap_init(&dsn->globals);
    ms_vec_push(NULL, &dsn->nodes, "0");
    ms_vec_push(NULL, &dsn->nodelocs, ms_alloc(a, sizeof(ms_loc)));
    dsn->nnodes = 1;
    dsn->vport = 17;               /* m/s peak: a usual limit against audible port noise */
    return dsn;
}

void ms_design_free(ms_design **d)
{
    if (!d || !*d) return;
    ms_strmap_free(&(*d)->nodemap);
    ms_strmap_free(&(*d)->elemmap);
    ms_strmap_free(&(*d)->modelmap);
    ms_strmap_free(&(*d)->failed);
    ms_strmap_free(&(*d)->globals);
    ms_vec_free(&(*d)->nodes);
    ms_vec_free(&(*d)->nodelocs);
    ms_vec_free(&(*d)->elems);
    ms_vec_free(&(*d)->order);
    ms_arena *a = (*d)->arena;
    *d = NULL;
    ms_arena_free(&a);
}

static int is_ground(const char *s) { return !strcmp(s, "0") || !strcmp(s, "gnd"); }

int ms_design_find_node(const ms_design *dsn, const char *name)
{
    if (is_ground(name)) return 0;
    return ms_strmap_get(&dsn->nodemap, name);
}

int ms_design_node(ms_design *dsn, const char *name, const ms_loc *loc)
{
    int k = ms_design_find_node(dsn, name);
    if (k >= 0) return k;
    const char *key = ms_strdup(dsn->arena, name);
    ms_loc *l = ms_alloc(dsn->arena, sizeof *l);
    if (loc) *l = *loc;
    ms_vec_push(NULL, &dsn->nodes, (void *)key);
    ms_vec_push(NULL, &dsn->nodelocs, l);
    ms_strmap_put(&dsn->nodemap, key, dsn->nnodes);
    return dsn->nnodes++;
}

int ms_design_find_elem(const ms_design *dsn, const char *name) { return ms_strmap_get(&dsn->elemmap, name); }
int ms_design_failed_elem(const ms_design *dsn, const char *name) { return ms_strmap_get(&dsn->failed, name) >= 0; }

/* a map, not a scan: every instance of a subcircuit adds its own models,
 * and every element of every instance looks its model up */
int ms_design_find_model(const ms_design *dsn, const char *name) { return ms_strmap_get(&dsn->modelmap, name); }

void ms_design_add_model(ms_design *dsn, ms_modelcard *m)
{
    if (ms_strmap_get(&dsn->modelmap, m->name) < 0) ms_strmap_put(&dsn->modelmap, m->name, dsn->models.n);
    ms_vec_push(dsn->arena, &dsn->models, m);
}

ms_delem *ms_design_add_elem(ms_design *dsn, const ms_elem_type *t, const char *name, ms_loc loc, int *node,
                             const ms_pset *ps)
{
    if (ms_strmap_get(&dsn->elemmap, name) >= 0) return NULL;
    int np = ms_type_nparams(t), ns = 0;
    for (int id = 0; ps && id < np; id++) ns += ps->given[id] != 0;
    /* one block: the element, then its values, locations, text values, references and given flags */
    size_t sz = sizeof(ms_delem) + (size_t)ns * (sizeof(ms_pvalue) + sizeof(ms_loc) + sizeof(char *) + sizeof(int)) +
                (size_t)np + 1;
    ms_delem *de = ms_alloc(dsn->arena, sz);
    ms_pvalue *pv = (ms_pvalue *)(de + 1);
    ms_loc *ploc = (ms_loc *)(pv + ns);
    const char **sval = (const char **)(ploc + ns);
    int *ref = (int *)(sval + ns);
    unsigned char *given = (unsigned char *)(ref + ns);
    for (int id = 0, k = 0; ps && id < np; id++)
        if ((given[id] = ps->given[id] != 0)) {
            pv[k] = ps->pv[id];
            ploc[k] = ps->ploc[id];
            sval[k] = ps->sval[id];
            ref[k] = -1;
            k++;
        }
    de->nset = ns;
    de->pv = pv;
    de->ref = ref;
    ms_elem *e = &de->e;
    e->type = t;
    e->name = ms_strdup(dsn->arena, name);
    e->loc = loc;
    e->index = dsn->elems.n;
    e->nnode = t->nterm;
    e->node = node;
    e->given = given;
    e->locs = ploc;
    e->svals = sval;
    ms_strmap_put(&dsn->elemmap, e->name, dsn->elems.n);
    ms_vec_push(NULL, &dsn->elems, de);
    return de;
}

int ms_param_rank(const unsigned char *given, int id)
{
    int k = 0;
    for (int i = 0; i < id; i++) k += given[i] != 0;
    return k;
}

const ms_loc *ms_ploc(const ms_elem *e, int id)
{
    static const ms_loc none;
    return e->given[id] ? &e->locs[ms_param_rank(e->given, id)] : &none;
}

const char *ms_sval(const ms_elem *e, int id) { return e->given[id] ? e->svals[ms_param_rank(e->given, id)] : NULL; }

const ms_pvalue *ms_delem_pv(const ms_delem *de, int id)
{
    return de->e.given[id] ? &de->pv[ms_param_rank(de->e.given, id)] : NULL;
}

void ms_delem_refs(const ms_delem *de, ms_elem *el, ms_elem **refs)
{
    const ms_elem_type *t = de->e.type;
    int np = ms_type_nrefs(t);
    for (int id = 0, k = 0; id < np; id++) {
        if (!de->e.given[id]) continue;
        int r = de->ref[k++];
        const ms_param *q = ms_param_by_id(t, id);
        if (r >= 0 && q && q->type == MS_P_ELEM) refs[id] = &el[r];
    }
}

int *ms_delem_ref(const ms_delem *de, int id) { return de->e.given[id] ? &de->ref[ms_param_rank(de->e.given, id)] : NULL; }

const ms_expr *ms_design_number_of(const ms_design *dsn, const ms_expr *e, const ms_scope *s, const char **via, int *slot)
{
    *via = NULL;
    *slot = -1;
    for (int depth = 0; e && e->k == ME_VAR && depth < 16; depth++) {
        if ((*slot = ms_scope_resolve(s, e->name)) < 0) return NULL;
        *via = ms_params_name(dsn->params, *slot);
        e = ms_params_expr(dsn->params, *slot, &s);
    }
    return e && e->k == ME_NUM ? e : NULL;
}

int ms_design_reads(const ms_design *dsn, int slot)
{
    for (int i = 0; i < dsn->scopes.n; i++)
        if (ms_scope_reads(dsn->scopes.v[i], slot)) return 1;
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_delem *de = dsn->elems.v[i];
        for (int k = 0; k < de->nset; k++)
            if (de->pv[k].e && ms_expr_reads(de->pv[k].e, de->pv[k].s, slot)) return 1;
    }
    for (int i = 0; i < dsn->models.n; i++) {
        const ms_modelcard *mc = dsn->models.v[i];
        for (int j = 0; j < mc->n; j++)
            if (mc->pv[j].e && ms_expr_reads(mc->pv[j].e, mc->pv[j].s, slot)) return 1;
    }
    const ms_optvalue *opt[] = {&dsn->opt_temp, &dsn->opt_pressure, &dsn->opt_rho, &dsn->opt_c, &dsn->opt_numdgt,
                                &dsn->opt_ctemp, &dsn->opt_tnom, &dsn->opt_rshunt, &dsn->opt_cshunt, &dsn->opt_rseries,
                                &dsn->opt_scale};
    for (size_t i = 0; i < sizeof opt / sizeof opt[0]; i++)
        if (opt[i]->v.e && ms_expr_reads(opt[i]->v.e, opt[i]->v.s, slot)) return 1;
    for (int k = 0; k < ms_design_nsweeps(dsn); k++) {
        const ms_sweepspec *sw = ms_design_sweep(dsn, k);
        for (int i = 0; i < sw->nv; i++)
            if (ms_expr_reads(sw->v[i], sw->scope, slot)) return 1;
    }
    for (int i = 0; i < dsn->prints.n; i++) {   /* spl(..., angle={ang}): a polar family */
        const ms_print *p = dsn->prints.v[i];
        for (int k = 0; k < 3 && p->listen_slot >= 0; k++)
            if (p->listen_e[k] && ms_expr_reads(p->listen_e[k], dsn->global, slot)) return 1;
    }
    return 0;
}

int ms_design_nsweeps(const ms_design *dsn) { return dsn->sweep.given ? 1 + dsn->more_sweeps.n : 0; }

const ms_sweepspec *ms_design_sweep(const ms_design *dsn, int k)
{
    return k == 0 ? &dsn->sweep : (const ms_sweepspec *)dsn->more_sweeps.v[k - 1];
}

int ms_design_ncols(const ms_design *dsn)
{
    int n = 0;
    for (int i = 0; i < dsn->prints.n; i++) n += ms_print_width(dsn->prints.v[i]);
    return n;
}

/* ------------------------------------------------------------ evaluation */

static int value(const ms_pvalue *pv, ms_eval *ev, double *out) { return ms_expr_eval(pv->e, pv->s, ev, out); }

/* area(NAME) in an expression: the radiating area of that .model card as
 * this evaluation gives its values. */
static int model_call(const void *ctx, ms_eval *ev, const ms_expr *call, double *out)
{
    const ms_calls *cs = ctx;
    const ms_design *dsn = cs->d;
    if (strcmp(call->name, "area")) return 1;
    if (call->nargs != 1 || call->args[0]->k != ME_VAR) {
        ms_error(ev->d, &call->loc, "area() takes the name of a .model card, as area(dia)");
        return -1;
    }
    int i = ms_design_find_model(dsn, call->args[0]->name);
    if (i < 0) {
        ms_error(ev->d, &call->args[0]->loc, "area(): no .model '%s'", call->args[0]->name);
        return -1;
    }
    const ms_modelcard *mc = dsn->models.v[i];
    if (!mc->type->area) {
        ms_error(ev->d, &call->loc, "area(): a %s model has no radiating area", mc->type->name);
        return -1;
    }
    ms_kv *kv = ms_xcalloc((size_t)mc->n + 1, sizeof *kv);
    ms_modelval m;
    int r = ms_eval_model(mc, ev, kv, &m) ? -1 : mc->type->area(&m, ev->d, cs->store, out);
    ms_free(kv);
    return r;
}

void ms_eval_calls(const ms_calls *c, ms_eval *ev)
{
    ev->callfb = model_call;
    ev->cctx = c;
}

/* Range flags of the parameter table. */
static int check_ranges(const ms_elem *e, const ms_delem *de, ms_diag *dg)
{
    int n = 0;
    for (const ms_param *p = e->type->params; p && p->name; p++) {
        if (!e->given[p->id] || p->type != MS_P_REAL) continue;
        double v = e->p[p->id];
        ms_prule rule = ms_ptable_rule(p, v);
        const char *bad = rule == MS_PR_GT0 ? "must be positive" : rule == MS_PR_GE0 ? "must not be negative"
                        : rule == MS_PR_NZ ? "must not be zero" : NULL;
        if (bad) { ms_error(dg, ms_ploc(e, p->id), "parameter '%s' of '%s' %s (got %g)", p->name, e->name, bad, v); n++; }
        else if (ms_si_implausible(v, p->lo, p->hi)) {   /* every variant checks: format only when due */
            char owner[160];
            snprintf(owner, sizeof owner, "%s '%s'", e->type->name, e->name);
            /* the text as written, where this variant's value is what it reads as (not a -D or a step) */
            const ms_pvalue *pv = ms_delem_pv(de, p->id);
            const char *text = pv->text, *trap;
            double tv;
            if (text && !(ms_parse_number(text, &tv, &trap) == 1 && tv == v)) text = NULL;
            ms_si_plausible_via(dg, ms_ploc(e, p->id), p->name, owner, text, text ? pv->via : NULL, v, p->unit,
                                p->lo, p->hi);
        }
    }
    return n;
}

void ms_eval_medium(const ms_design *dsn, ms_eval *ev, ms_medium *m, int *numdgt)
{
    ms_diag *dg = ev->d;
    double x;
    ev->fallback = ms_medium_lookup;   /* rho and c: defined here, so not readable here */
    ev->fctx = NULL;
    m->temp = 20.0;
    m->pressure = 101325.0;
    m->fullspace = dsn->fullspace;
    int rho_given = 0, c_given = 0;
    *numdgt = 10;
    if (dsn->opt_numdgt.v.e && !value(&dsn->opt_numdgt.v, ev, &x)) {
        if (x != floor(x) || x < 1 || x > 17) ms_error(dg, &dsn->opt_numdgt.loc, "numdgt must be an integer from 1 to 17 (got %g)", x);
        else *numdgt = (int)x;
    }
    if (dsn->opt_temp.v.e && !value(&dsn->opt_temp.v, ev, &x)) {
        if (x <= -273.15) ms_error(dg, &dsn->opt_temp.loc, "temp must be above -273.15 C (got %g)", x);
        else m->temp = x;
    }
    /* the circuit's temperatures (R, C, L models): ngspice's .temp, else its .options temp */
    m->ctemp = m->tnom = 27.0;
    if (dsn->opt_temp.v.e) m->ctemp = m->temp;
    if (dsn->opt_ctemp.v.e && !value(&dsn->opt_ctemp.v, ev, &x)) {
        if (x <= -273.15) ms_error(dg, &dsn->opt_ctemp.loc, ".temp must be above -273.15 C (got %g)", x);
        else m->ctemp = x;
    }
    if (dsn->opt_tnom.v.e && !value(&dsn->opt_tnom.v, ev, &x)) {
        if (x <= -273.15) ms_error(dg, &dsn->opt_tnom.loc, "tnom must be above -273.15 C (got %g)", x);
        else m->tnom = x;
    }
    m->scale = 1;
    if (dsn->opt_scale.v.e && !value(&dsn->opt_scale.v, ev, &x)) {
        if (!(x > 0)) ms_error(dg, &dsn->opt_scale.loc, "scale must be positive (got %g)", x);
        else m->scale = x;
    }
    if (dsn->opt_pressure.v.e && !value(&dsn->opt_pressure.v, ev, &x)) {
        if (x <= 0) ms_error(dg, &dsn->opt_pressure.loc, "pressure must be positive (got %g)", x);
        else {
            m->pressure = x;
            ms_si_plausible(dg, &dsn->opt_pressure.loc, "pressure", "the medium", dsn->opt_pressure.v.text, x, "Pa", 1e3, 1e7);
        }
    }
    if (dsn->opt_rho.v.e && !value(&dsn->opt_rho.v, ev, &x)) {
        if (x <= 0) ms_error(dg, &dsn->opt_rho.loc, "rho must be positive (got %g)", x);
        else {
            m->rho = x; rho_given = 1;
            ms_si_plausible(dg, &dsn->opt_rho.loc, "rho", "the medium", dsn->opt_rho.v.text, x, "kg/m^3", 0.05, 2000);
        }
    }
    if (dsn->opt_c.v.e && !value(&dsn->opt_c.v, ev, &x)) {
        if (x <= 0) ms_error(dg, &dsn->opt_c.loc, "c must be positive (got %g)", x);
        else {
            m->c = x; c_given = 1;
            ms_si_plausible(dg, &dsn->opt_c.loc, "c", "the medium", dsn->opt_c.v.text, x, "m/s", 50, 2000);
        }
    }
    ms_medium_resolve(m, rho_given, c_given);
    ev->fallback = ms_medium_lookup;
    ev->fctx = m;
}

int ms_eval_model(const ms_modelcard *mc, ms_eval *ev, ms_kv *kv, ms_modelval *m)
{
    int before = ev->d->nerr;
    m->name = mc->name;
    m->type = mc->type;
    m->loc = mc->loc;
    m->n = mc->n;
    m->kv = kv;
    for (int j = 0; j < mc->n; j++) {
        kv[j] = mc->kv[j];
        if (mc->pv[j].e) kv[j].isnum = !value(&mc->pv[j], ev, &kv[j].num);
    }
    if (ev->d->nerr == before && m->type->check) m->type->check(m, ev->d);
    return ev->d->nerr - before;
}

ms_status ms_eval_elem(const ms_delem *de, ms_elem *e, ms_eval *ev)
{
    double *p = (double *)e->p;
    int bad = 0;
    for (const ms_param *q = e->type->params; q && q->name; q++) {
        int top = q->id + (q->nvals > 1 ? q->nvals : 1);
        for (int id = q->id; id < top; id++)
            if (q->type == MS_P_REAL && de->e.given[id] && value(ms_delem_pv(de, id), ev, &p[id])) bad++;
    }
    if (bad || check_ranges(e, de, ev->d)) return MS_ERR_INPUT;
    return e->type->check ? e->type->check(e, ev->d) : MS_OK;
}

int ms_eval_sweep(const ms_sweepspec *sp, ms_eval *ev, double **f)
{
    *f = NULL;
    double *sv = ms_xcalloc((size_t)(sp->nv ? sp->nv : 1), sizeof *sv);
    int n = 0;
    for (int i = 0; i < sp->nv && n >= 0; i++)
        if (ms_expr_eval(sp->v[i], sp->scope, ev, &sv[i])) n = -1;
    if (n >= 0) n = ms_sweep_points(sp, sv, f, ev->d);
    ms_free(sv);
    return n;
}

ms_values *ms_design_eval(const ms_design *dsn, const ms_override *ov, int nov, ms_common *cm)
{
    ms_diag *dg = cm->d;
    int before = dg->nerr;
    ms_values *v = ms_xcalloc(1, sizeof *v);
    v->d = dsn;
    v->impulse = cm->impulse;
    int nslot = ms_params_count(dsn->params), ne = dsn->elems.n;
    v->param = ms_xcalloc((size_t)nslot, sizeof *v->param);
    v->pstate = ms_xcalloc((size_t)nslot, 1);
    ms_eval ev;
    ms_eval_init(&ev, dsn->params, v->param, v->pstate, dg);
    v->calls = (ms_calls){dsn, cm->store};
    ms_eval_calls(&v->calls, &ev);
    for (int i = 0; i < nov; i++) {
        if (ov[i].e) ms_eval_override(&ev, ov[i].slot, ov[i].e, dsn->global);
        else ms_eval_fix(&ev, ov[i].slot, ov[i].v);
    }
    /* element storage: values, references, the copies of the templates */
    size_t npv = 0, nrf = 0;
    for (int i = 0; i < ne; i++) {
        npv += (size_t)ms_type_nparams(ms_design_elem(dsn, i)->e.type);
        nrf += (size_t)ms_type_nrefs(ms_design_elem(dsn, i)->e.type);
    }
    v->pv = ms_xcalloc(npv + 1, sizeof *v->pv);
    v->refs = ms_xcalloc(nrf + 1, sizeof *v->refs);
    v->el = ms_xcalloc((size_t)ne, sizeof *v->el);
    double *pv = v->pv;
    ms_elem **refs = v->refs;
    for (int i = 0; i < ne; i++) {
        const ms_delem *de = dsn->elems.v[i];
        ms_elem *e = &v->el[i];
        *e = de->e;
        e->p = pv;
        e->ref = NULL;
        e->med = &v->med;
        if (ms_type_nrefs(e->type)) {
            e->ref = refs;
            ms_delem_refs(de, v->el, refs);
        }
        pv += ms_type_nparams(e->type);
        refs += ms_type_nrefs(e->type);
    }
    /* in the order the deck reads: options, models, then scopes and elements as expanded, the sweep */
    ms_eval_medium(dsn, &ev, &v->med, &v->numdgt);
    int nkv = 0;
    for (int i = 0; i < dsn->models.n; i++) nkv += ((ms_modelcard *)dsn->models.v[i])->n;
    v->model = ms_xcalloc((size_t)dsn->models.n, sizeof *v->model);
    v->kv = ms_xcalloc((size_t)nkv, sizeof *v->kv);
    for (int i = 0, k = 0; i < dsn->models.n; k += ((ms_modelcard *)dsn->models.v[i])->n, i++)
        ms_eval_model(dsn->models.v[i], &ev, v->kv + k, &v->model[i]);
    for (int i = 0; i < dsn->order.n; i++) {
        const ms_evalstep *st = dsn->order.v[i];
        if (st->scope >= 0) ms_eval_scope(&ev, dsn->scopes.v[st->scope]);
        else ms_eval_elem(dsn->elems.v[st->elem], &v->el[st->elem], &ev);
    }
    for (int i = 0; i < dsn->ifconds.n; i++) {
        const ms_ifcond *ic = dsn->ifconds.v[i];
        double c;
        if (ms_expr_eval(ic->e, ic->s, &ev, &c) == 0 && (c != 0) != ic->value)
            ms_error(dg, &ic->loc, "this variant's parameters make the condition %s: the elements a .if chooses are "
                     "decided once, by the deck's own values (write the variants as separate decks or elements)",
                     c != 0 ? "true" : "false");
    }
    if (dsn->sweep.given) {
        double k = 1;
        if (dsn->acslot >= 0 && ms_eval_slot(&ev, dsn->acslot, &k) == 0 && k == floor(k) && k >= 1 &&
            k <= ms_design_nsweeps(dsn))
            v->ac = (int)k - 1;
        int n = ms_eval_sweep(ms_design_sweep(dsn, v->ac), &ev, &v->f);
        if (n >= 0 && cm->impulse == 2) {   /* the time responses' 0 Hz point */
            ms_free(v->f);
            v->f = ms_xcalloc(1, sizeof *v->f);
            n = 1;
        } else if (n >= 0 && cm->impulse) {   /* the time responses' grid, from the sweep's band */
            double *g, df;
            int r = ms_impulse_grid(v->f, n, &g, &n, &df);
            if (r < 0) {
                ms_error(dg, &ms_design_sweep(dsn, v->ac)->loc, "--impulse: the sweep has no frequency above 0 Hz");
                n = -1;
            } else {
                if (r) ms_warning(dg, &ms_design_sweep(dsn, v->ac)->loc, "--impulse: the band's grid of df = fmin/2 would "
                                  "exceed %d points; df is %g Hz, a window of %g s", MS_IMPULSE_MAXHALF, df, 1 / df);
                ms_free(v->f);
                v->f = g;
            }
        }
        if (n >= 0) { v->sweep.n = n; v->sweep.f = v->f; }
    }
    if (dsn->nlisten) {
        v->listen = ms_xcalloc(3 * (size_t)dsn->nlisten, sizeof *v->listen);
        ms_print_eval_listen(v, &ev, dg);
    }
    v->nerr = dg->nerr - before;
    if (!v->nerr && !cm->impulse && !cm->checked) {   /* the impulse grid (--impulse) repeats a variant: no second warning */
        if (!dg->quiet && cm->validity_design != dsn) {   /* once per element and run (made on the main thread) */
            ms_free(cm->validity_told);
            cm->validity_told = ms_xcalloc((size_t)dsn->elems.n + 1, 1);
            cm->validity_design = dsn;
        }
        ms_check_validity(v, dg, cm->validity_design == dsn ? cm->validity_told : NULL);
        ms_check_geometry(v, dg, cm->validity_design == dsn ? cm->validity_told : NULL);
        ms_print_check(v, dg);
    }
    return v;
}

static void free_priv(ms_values *v)
{
    for (int i = 0; i < v->d->elems.n; i++) {
        ms_elem *e = &v->el[i];
        if (e->priv && e->type->destroy) e->type->destroy(e);
        e->priv = NULL;
    }
}

ms_status ms_values_prepare(ms_values *v, ms_common *cm, ms_store *store)
{
    ms_prep pp = {v, cm, store, cm->d};
    for (int i = 0; i < v->d->elems.n; i++) {
        ms_elem *e = &v->el[i];
        ms_status st = e->type->derive ? e->type->derive(e, &pp) : MS_OK;
        if (st) return st;
    }
    return MS_OK;
}

void ms_values_plan(ms_values *v, ms_common *cm, ms_store *store, ms_ahead *a)
{
    ms_prep pp = {v, cm, store, cm->d};
    for (int i = 0; i < v->d->elems.n; i++)
        if (v->el[i].type->plan) v->el[i].type->plan(&v->el[i], &pp, a);
}

void ms_values_free(ms_values **v)
{
    if (!v || !*v) return;
    free_priv(*v);
    ms_free((*v)->param); ms_free((*v)->pstate); ms_free((*v)->f); ms_free((*v)->pv); ms_free((*v)->refs);
    ms_free((*v)->el); ms_free((*v)->model); ms_free((*v)->kv); ms_free((*v)->listen);
    ms_free(*v);
    *v = NULL;
}

void ms_values_evaluator(const ms_values *v, ms_eval *ev, ms_diag *dg)
{
    ms_eval_init(ev, v->d->params, NULL, NULL, dg);
    ev->val = v->param;
    ev->state = v->pstate;
    ev->fallback = ms_medium_lookup;
    ev->fctx = &v->med;
    ms_eval_calls(&v->calls, ev);
}

const ms_sweep *ms_prep_sweep(const ms_prep *pp) { return &pp->v->sweep; }

const ms_modelval *ms_prep_model(const ms_prep *pp, const char *name)
{
    int i = ms_design_find_model(pp->v->d, name);
    return i < 0 ? NULL : &pp->v->model[i];
}

void ms_design_index_nodes(ms_design *dsn)
{
    int nn = dsn->nnodes, ne = dsn->elems.n;
    /* pass 0 counts into first[n + 2], pass 1 places at first[n + 1] (the
     * count before node n, then past its last): ascending, each once */
    int *first = ms_alloc(dsn->arena, ((size_t)nn + 2) * sizeof *first);
    int *last = ms_xmalloc(((size_t)nn + 1) * sizeof *last);
    int *elem = NULL;
    memset(first, 0, ((size_t)nn + 2) * sizeof *first);
    for (int pass = 0; pass < 2; pass++) {
        for (int n = 0; n <= nn; n++) last[n] = -1;
        for (int i = 0; i < ne; i++) {
            const ms_elem *e = &ms_design_elem(dsn, i)->e;
            for (int t = 0; t < e->nnode; t++) {
                int n = e->node[t];
                if (n <= 0 || n >= nn || last[n] == i) continue;
                last[n] = i;
                if (pass) elem[first[n + 1]++] = i;
                else first[n + 2]++;
            }
        }
        if (pass) break;
        for (int n = 2; n <= nn + 1; n++) first[n] += first[n - 1];
        elem = ms_alloc(dsn->arena, ((size_t)first[nn + 1] + 1) * sizeof *elem);
    }
    ms_free(last);
    dsn->node_first = first;
    dsn->node_elem = elem;
}

const int *ms_design_node_elems(const ms_design *dsn, int node, int *n)
{
    assert(dsn->node_first);   /* made when elaboration ends */
    if (node <= 0 || node >= dsn->nnodes) { *n = 0; return dsn->node_elem; }
    *n = dsn->node_first[node + 1] - dsn->node_first[node];
    return dsn->node_elem + dsn->node_first[node];
}

const int *ms_prep_node_elems(const ms_prep *pp, int node, int *n) { return ms_design_node_elems(pp->v->d, node, n); }

int ms_prep_in_circuit(const ms_prep *pp, const ms_elem *e)
{
    const ms_values *v = pp->v;
    for (int b = 0; b < e->nnode; b++) {
        int n;
        const int *on = ms_prep_node_elems(pp, e->node[b], &n);
        for (int k = 0; k < n; k++) {
            const ms_elem *o = &v->el[on[k]];
            if (o->index != e->index && !(o->type->flags & (MS_EF_VSOURCE | MS_EF_ISOURCE))) return 1;
        }
    }
    return 0;
}

const char *ms_prep_node_name(const ms_prep *pp, int node) { return pp->v->d->nodes.v[node]; }

int ms_type_nparams(const ms_elem_type *t)
{
    int n = 0;
    for (const ms_param *p = t->params; p && p->name; p++) {
        int top = p->id + (p->nvals > 1 ? p->nvals : 1);
        if (top > n) n = top;
    }
    return n;
}

int ms_type_nrefs(const ms_elem_type *t)
{
    for (const ms_param *p = t->params; p && p->name; p++)
        if (p->type == MS_P_ELEM) return ms_type_nparams(t);
    return 0;
}

const ms_param *ms_param_by_id(const ms_elem_type *t, int id)
{
    for (const ms_param *p = t->params; p && p->name; p++)
        if (p->id == id) return p;
    return NULL;
}
