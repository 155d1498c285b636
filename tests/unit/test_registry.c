/* Every element type against its declared counts: setup reserves exactly
 * nslot matrix slots (the last one included, none past it), edges gives at
 * most nedge and validity at most nvalid entries. The topology sizes its
 * arrays from these counts, so a type that writes more would overwrite the
 * next element's slots. Its quantities: each declared once, and answered
 * by its probe exactly where declared. */
#include <stdlib.h>
#include <string.h>
#include "../../core/el.h"
#include "../../core/stamp.h"
#include "../../elements/registry.h"
#include "unit.h"

enum { ROOM = 64, UNSET = -7 };

/* "registry.<type name, dashed>.<what>" */
static void ident(char *id, size_t n, const ms_elem_type *t, const char *what)
{
    int k = snprintf(id, n, "registry.");
    for (const char *c = t->name; *c && k < (int)n - 1; c++) id[k++] = *c == ' ' ? '-' : *c;
    snprintf(id + k, n - (size_t)k, ".%s", what);
}

static void check_type(const ms_elem_type *t)
{
    char id[96];
    int np = ms_type_nparams(t);
    double *p = calloc((size_t)np + 1, sizeof *p);
    unsigned char *given = calloc((size_t)np + 1, 1);
    for (int i = 0; i < np; i++) p[i] = 1e-3;
    int node[8] = {1, 2, 3, 4, 5, 6, 7, 8}, br[ROOM], refbr[1] = {40}, slot[ROOM];
    for (int i = 0; i < ROOM; i++) br[i] = 20 + i, slot[i] = UNSET;
    ms_medium med = {.temp = 20, .pressure = 101325, .rho = 1.2, .c = 343, .eta = 1.8e-5, .nu = 1.5e-5};
    ms_elem ref = {.type = t, .name = "ref", .br = refbr};
    ms_elem *refs[64];
    for (int i = 0; i < 64; i++) refs[i] = &ref;
    /* nothing given: every word and file parameter absent */
    ms_elem e = {.type = t, .name = "e", .nnode = t->nterm, .node = node, .given = given, .p = p, .ref = refs,
                 .med = &med, .br = br, .slot = slot};

    ms_pattern pat;
    ms_pattern_init(&pat, 64);
    ms_stamp st = {.pat = &pat};
    if (t->setup) {
        ident(id, sizeof id, t, "setup");
        CHECK(id, t->setup(&e, &st) == 0, "setup failed");
        int last = -1, past = 0;
        for (int i = 0; i < ROOM; i++)
            if (slot[i] != UNSET) { if (i >= t->nslot) past++; last = i; }
        ident(id, sizeof id, t, "nslot");
        CHECK(id, !past && last == t->nslot - 1, "writes slots up to %d, declares %d", last + 1, t->nslot);
    } else {
        ident(id, sizeof id, t, "nslot");
        CHECK(id, t->nslot == 0, "no setup but %d slots declared", t->nslot);
    }
    ms_pattern_free(&pat);

    ident(id, sizeof id, t, "nedge");
    if (t->edges) {
        ms_edge ed[ROOM];
        int n = t->edges(&e, ed);
        CHECK(id, n >= 0 && n <= t->nedge, "%d edges, declares %d", n, t->nedge);
    } else
        CHECK(id, t->nedge == 0, "no edges function but %d declared", t->nedge);

    ident(id, sizeof id, t, "nvalid");
    if (t->validity) {
        ms_validity v[ROOM];
        int n = t->validity(&e, v);
        CHECK(id, n >= 1 && n <= t->nvalid, "%d ranges, declares %d", n, t->nvalid);
    } else
        CHECK(id, t->nvalid == 0, "no validity function but %d declared", t->nvalid);
    /* the quantities: declared once each, a probe to answer them, and no
     * answer to one not declared; a value of the variant from its values
     * alone (no solved point), unless derive makes what it needs */
    ident(id, sizeof id, t, "quantities");
    int seen[MS_EQ_COUNT] = {0}, nq = 0, bad = 0;
    for (const ms_equantity *q = t->quantities; q && q->id != MS_EQ_NONE; q++, nq++)
        if (q->id < 0 || q->id >= MS_EQ_COUNT || seen[q->id]++ || !q->help || !*q->help) bad++;
    CHECK(id, !bad && (nq > 0) == (t->probe != NULL), "%d bad entries, %d quantities, probe %s", bad, nq,
          t->probe ? "set" : "NULL");
    if (t->probe && !bad) {
        ms_sol none = {0};
        int answers = 0, values = 0;
        for (int q = 0; q < MS_EQ_COUNT; q++) {
            double complex v = 0;
            if (!seen[q]) answers += t->probe(&e, &none, q, &v) == 0;
            else if (ms_eq_info_of(q)->kind == MS_EQK_VALUE && !t->derive) values += t->probe(&e, &none, q, &v) != 0;
        }
        ident(id, sizeof id, t, "probe");
        CHECK(id, !answers && !values, "answers %d undeclared quantities, fails %d declared values", answers, values);
    }
    free(p);
    free(given);
}

int main(void)
{
    for (int i = 0; el_types[i]; i++) check_type(el_types[i]);
    check_type(&el_laplace_v);
    check_type(&el_laplace_i);
    return unit_failures != 0;
}
