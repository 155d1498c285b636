#include "topo.h"
#include <assert.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/strdist.h"
#include "../util/xalloc.h"
#include "common.h"
#include "dense.h"

static int find(int *up, int a)
{
    while (up[a] != a) { up[a] = up[up[a]]; a = up[a]; }
    return a;
}

/* Room past a type's declared counts: a setup or edges that writes more
 * than it declares lands there and is reported, instead of overwriting. */
enum { GUARD = 8, UNSET = -2 };

static int elem_nedge(const ms_elem_type *t) { return t->edges ? t->nedge : 1; }

/* The largest nedge of the design's elements, and their sum. */
static int edge_room(const ms_design *c, size_t *total)
{
    int m = 1;
    *total = 0;
    for (int i = 0; i < c->elems.n; i++) {
        int k = elem_nedge(ms_design_elem(c, i)->e.type);
        if (k > m) m = k;
        *total += (size_t)k;
    }
    return m + GUARD;
}

/* An element's edges into out (room for edge_room); -1 past its nedge
 * (checked once by check(), before any other use). */
static int elem_edges(const ms_elem *e, ms_edge *out)
{
    if (!e->type->edges) {
        out[0] = (ms_edge){e->node[0], e->node[1], MS_E_CONDUCT};
        return 1;
    }
    int n = e->type->edges(e, out);
    assert(n >= 0);
    return n <= e->type->nedge ? n : -1;
}

/* Names of the voltage-defined elements on the forest path a..b. */
static void loop_names(const ms_design *c, const int *vlist, int nv, const ms_edge *vedge, int a, int b, char *buf,
                       size_t cap)
{
    int n = c->nnodes;
    assert(a >= 0 && a < n && b >= 0 && b < n);
    int *prev = ms_xmalloc((size_t)n * sizeof(int)), *via = ms_xmalloc((size_t)n * sizeof(int)),
        *queue = ms_xmalloc((size_t)n * sizeof(int));
    for (int i = 0; i < n; i++) prev[i] = -1;
    int qh = 0, qt = 0;
    queue[qt++] = a;
    prev[a] = a;
    while (qh < qt && prev[b] < 0) {
        int u = queue[qh++];
        for (int k = 0; k < nv; k++) {
            int x = vedge[k].a, y = vedge[k].b, w = x == u ? y : y == u ? x : -1;
            if (w >= 0 && prev[w] < 0) { prev[w] = u; via[w] = vlist[k]; queue[qt++] = w; }
        }
    }
    for (int u = b; prev[b] >= 0 && u != a; u = prev[u]) {
        const ms_elem *e = &ms_design_elem(c, via[u])->e;
        size_t l = strlen(buf);
        snprintf(buf + l, cap - l, "%s'%s'", l ? ", " : "", e->name);
    }
    ms_free(prev); ms_free(via); ms_free(queue);
}

/* A node that one element alone touches is almost always a misspelt name
 * ("raer" for "rear", the letter O for ground): a warning naming it, its
 * element and the nearest node name. Not for the output of a source that
 * defines its voltage (an E, H or V probed alone): that voltage is defined,
 * and a misspelling there leaves the intended node with one connection. */
static int defines_voltage(const ms_elem *e, int node, ms_edge *ed)
{
    int ne = elem_edges(e, ed);
    for (int i = 0; i < ne; i++)
        if (ed[i].kind == MS_E_VDEF && (ed[i].a == node || ed[i].b == node)) return 1;
    return 0;
}

static void check_dangling(const ms_design *c, ms_diag *dg)
{
    int n = c->nnodes;
    int *count = ms_xcalloc((size_t)n, sizeof(int)), *last = ms_xmalloc((size_t)n * sizeof(int));
    size_t total;
    ms_edge *ed = ms_xmalloc((size_t)edge_room(c, &total) * sizeof *ed);
    for (int k = 0; k < n; k++) last[k] = -1;
    for (int i = 0; i < c->elems.n; i++) {
        const ms_elem *e = &ms_design_elem(c, i)->e;
        for (int t = 0; t < e->nnode; t++) {
            int k = e->node[t];
            assert(k >= 0 && k < n);
            if (last[k] != i) { count[k]++; last[k] = i; }
        }
    }
    for (int k = 1; k < n; k++) {
        if (count[k] != 1) continue;
        const char *name = c->nodes.v[k];
        const ms_elem *e = &ms_design_elem(c, last[k])->e;
        if (defines_voltage(e, k, ed)) continue;
        char hint[160] = "";
        if (!strcasecmp(name, "o")) snprintf(hint, sizeof hint, ": did you mean '0' (ground)?");
        else if (strlen(name) >= 3 && strpbrk(name, "abcdefghijklmnopqrstuvwxyz_")) {
            int best = -1, bd = 1 << 30;
            for (int j = 1; j < n; j++) {
                if (j == k || count[j] < 2 || !ms_strclose(name, c->nodes.v[j])) continue;
                int dd = ms_strdist(name, c->nodes.v[j]);
                if (dd < bd) bd = dd, best = j;
            }
            if (best > 0) snprintf(hint, sizeof hint, ": did you mean '%s'?", (const char *)c->nodes.v[best]);
        }
        ms_warning(dg, c->nodelocs.v[k], "node '%s' has one connection (%s '%s'): nothing else is connected to it%s",
                   name, e->type->name, e->name, hint);
    }
    ms_free(count);
    ms_free(last);
    ms_free(ed);
}

/* Names the floating node, the loop of voltage-defined branches or the
 * cut-set of current sources that would leave the MNA matrix singular.
 * Returns the number of errors reported. */
static int check(const ms_design *c, ms_diag *dg)
{
    int n = c->nnodes, nerr = 0;
    int *up = ms_xmalloc((size_t)n * sizeof(int)), *vup = ms_xmalloc((size_t)n * sizeof(int));
    size_t total;
    ms_edge *ed = ms_xmalloc((size_t)edge_room(c, &total) * sizeof *ed);
    int *vlist = ms_xmalloc((total + 1) * sizeof(int));
    ms_edge *vedge = ms_xmalloc((total + 1) * sizeof(ms_edge));
    for (int i = 0; i < n; i++) up[i] = vup[i] = i;
    int nv = 0;
    for (int i = 0; i < c->elems.n; i++) {
        const ms_elem *e = &ms_design_elem(c, i)->e;
        if (elem_edges(e, ed) < 0) {
            ms_error(dg, &e->loc, "internal error: %s '%s' gives more topology edges than the %d its type declares",
                     e->type->name, e->name, e->type->nedge);
            ms_free(up); ms_free(vup); ms_free(vlist); ms_free(vedge); ms_free(ed);
            return 1;
        }
    }
    for (int i = 0; i < c->elems.n; i++) {
        const ms_elem *e = &ms_design_elem(c, i)->e;
        int ne = elem_edges(e, ed);
        for (int j = 0; j < ne; j++) {
            assert(ed[j].a >= 0 && ed[j].a < n && ed[j].b >= 0 && ed[j].b < n);   /* nodes of the design, 0 ground */
            if (ed[j].kind == MS_E_IDEF) continue;
            int ra = find(up, ed[j].a), rb = find(up, ed[j].b);
            if (ra != rb) up[ra] = rb;
            if (ed[j].kind != MS_E_VDEF) continue;
            int va = find(vup, ed[j].a), vb = find(vup, ed[j].b);
            if (va == vb) {
                char names[512] = "";
                loop_names(c, vlist, nv, vedge, ed[j].a, ed[j].b, names, sizeof names);
                if (ed[j].a == ed[j].b)
                    ms_error(dg, &e->loc, "%s '%s' has both terminals on node '%s'", e->type->name, e->name,
                             (const char *)c->nodes.v[ed[j].a]);
                else
                    ms_error(dg, &e->loc, "'%s' closes a loop of voltage sources with %s: the circuit has no solution",
                             e->name, names);
                nerr++;
                continue;
            }
            vup[va] = vb;
            vlist[nv] = i;
            vedge[nv++] = ed[j];
        }
    }
    /* Components without ground: floating, or held only by current sources. */
    int g = find(up, 0);
    char *seen = ms_xcalloc((size_t)n, 1);
    for (int k = 1; k < n; k++) {
        int r = find(up, k);
        if (r == g || seen[r]) continue;
        seen[r] = 1;
        int count = 0;
        const char *names = "";
        for (int m = k; m < n; m++)
            if (find(up, m) == r) {
                if (count < 4) names = ms_sprintf(c->arena, "%s%s'%s'", names, count ? ", " : "", (const char *)c->nodes.v[m]);
                count++;
            }
        char isrc[256] = "";
        for (int i = 0; i < c->elems.n; i++) {
            const ms_elem *e = &ms_design_elem(c, i)->e;
            int ne = elem_edges(e, ed);
            for (int j = 0; j < ne; j++)
                if (ed[j].kind == MS_E_IDEF && (find(up, ed[j].a) == r) != (find(up, ed[j].b) == r)) {
                    size_t l = strlen(isrc);
                    if (l < sizeof isrc - 64) snprintf(isrc + l, sizeof isrc - l, "%s'%s'", l ? ", " : "", e->name);
                    break;
                }
        }
        const ms_loc *loc = c->nodelocs.v[k];
        char more[64] = "";
        if (count > 4) snprintf(more, sizeof more, " and %d more", count - 4);
        const char *what = count > 1 ? "nodes" : "node";
        if (isrc[0])
            ms_error(dg, loc, "%s %s%s reach%s the rest of the circuit only through current source%s %s: "
                     "a cut-set of current sources leaves %s voltage undetermined", what, names, more,
                     count > 1 ? "" : "es", strchr(isrc, ',') ? "s" : "", isrc, count > 1 ? "their" : "its");
        else
            ms_error(dg, loc, "%s %s%s %s floating: no element connects %s to ground", what, names, more,
                     count > 1 ? "are" : "is", count > 1 ? "them" : "it");
        nerr++;
    }
    ms_free(seen); ms_free(up); ms_free(vup); ms_free(vlist); ms_free(vedge); ms_free(ed);
    return nerr;
}

ms_topo *ms_topo_build(const ms_design *dsn, ms_common *cm)
{
    if (check(dsn, cm->d)) return NULL;
    check_dangling(dsn, cm->d);
    int ne = dsn->elems.n;
    ms_topo *t = ms_xcalloc(1, sizeof *t);
    t->broff = ms_xmalloc(((size_t)ne + 1) * sizeof(int));
    t->slotoff = ms_xmalloc(((size_t)ne + 1) * sizeof(int));
    /* branches first, so that an element may refer to the branch of one
     * written after it (K before its inductors, F before its source) */
    int nb = 0, ns = 0;
    for (int i = 0; i < ne; i++) {
        t->broff[i] = nb;
        t->slotoff[i] = ns;
        nb += ms_design_elem(dsn, i)->e.type->nbr;
        ns += ms_design_elem(dsn, i)->e.type->nslot;
    }
    t->broff[ne] = nb;
    t->slotoff[ne] = ns;
    t->nbranch = nb;
    t->n = dsn->nnodes - 1 + nb;
    t->br = ms_xmalloc(((size_t)nb + 1) * sizeof(int));
    t->slot = ms_xmalloc(((size_t)ns + GUARD) * sizeof(int));
    assert(dsn->nnodes >= 1);   /* ground is node 0 */
    for (int b = 0; b < nb; b++) t->br[b] = dsn->nnodes - 1 + b;
    for (int i = 0; i < ns + GUARD; i++) t->slot[i] = UNSET;
    /* setup on copies of the templates whose references point to each other */
    ms_elem *el = ms_xcalloc((size_t)(ne ? ne : 1), sizeof *el);
    size_t nref = 0;
    for (int i = 0; i < ne; i++) nref += (size_t)ms_type_nparams(ms_design_elem(dsn, i)->e.type);
    ms_elem **refs = ms_xcalloc(nref + 1, sizeof *refs), **r = refs;
    for (int i = 0; i < ne; i++) {
        const ms_delem *de = ms_design_elem(dsn, i);
        el[i] = de->e;
        el[i].br = t->br + t->broff[i];
        el[i].slot = t->slot + t->slotoff[i];
        el[i].ref = r;
        int np = ms_type_nparams(de->e.type);
        for (int id = 0; id < np; id++) {
            const ms_param *q = ms_param_by_id(de->e.type, id);
            if (q && q->type == MS_P_ELEM && de->ref[id] >= 0) r[id] = &el[de->ref[id]];
        }
        r += np;
    }
    ms_pattern_init(&t->pat, t->n);
    ms_stamp st = {.pat = &t->pat};
    int bad = 0;
    for (int i = 0; i < ne && !bad; i++) {
        if (el[i].type->setup && el[i].type->setup(&el[i], &st)) bad = 1;
        /* the next element's slots (or the guard) are untouched until its setup */
        for (int g = 0; g < GUARD && !bad; g++)
            if (t->slot[t->slotoff[i + 1] + g] != UNSET) {
                ms_error(cm->d, &el[i].loc, "internal error: %s '%s' reserves more matrix slots than the %d its type "
                         "declares", el[i].type->name, el[i].name, el[i].type->nslot);
                bad = 1;
            }
    }
    ms_free(el);
    ms_free(refs);
    if (bad) { ms_topo_free(&t); return NULL; }
    ms_pattern_finish(&t->pat);
    assert(t->pat.nnz >= t->n && t->pat.Ap[t->n] == t->pat.nnz);
    klu_defaults(&t->kc);
    t->sym = klu_analyze(t->n, t->pat.Ap, t->pat.Ai, &t->kc);
    ms_klu_check(&t->kc);
    if (!t->sym) {
        ms_error(cm->d, NULL, "sparse analysis failed (KLU status %d)", t->kc.status);
        ms_topo_free(&t);
        return NULL;
    }
    t->mumps = dsn->acsolver == MS_ACSOLVER_MUMPS;
    t->dense = t->n <= MS_DENSE_MAX && dsn->acsolver != MS_ACSOLVER_KLU;
    return t;
}

void ms_topo_attach(const ms_topo *t, ms_values *v)
{
    for (int i = 0; i < v->d->elems.n; i++) {
        v->el[i].br = t->br + t->broff[i];
        v->el[i].slot = t->slot + t->slotoff[i];
    }
}

void ms_topo_free(ms_topo **t)
{
    if (!t || !*t) return;
    if ((*t)->sym) klu_free_symbolic(&(*t)->sym, &(*t)->kc);
    ms_pattern_free(&(*t)->pat);
    ms_free((*t)->br); ms_free((*t)->slot); ms_free((*t)->broff); ms_free((*t)->slotoff);
    ms_free(*t);
    *t = NULL;
}
