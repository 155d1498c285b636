/* .model NAME TYPE [(] key=value ... [)]: a card of a .model type from the
 * registry (elements/registry.c). Values are expressions or words; each
 * variant evaluates them (core/design.c) and the type checks its card. */
#include <stdio.h>
#include <string.h>
#include "../elements/registry.h"
#include "../util/units.h"
#include "dots.h"

ms_modelcard *ms_model_read(ms_design *dsn, const nl_card *c, const ms_scope *scope, const char *prefix, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (c->nit < 2 || !nl_is_word(c->it[0]) || !nl_is_word(c->it[1])) {
        ms_error(dg, &c->loc, ".model needs a name and a type");
        return NULL;
    }
    const ms_model_type *t = el_model_lookup(c->it[1]->text);
    if (!t) {
        char names[256] = "";
        for (int i = 0; el_model_types[i]; i++)
            snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", i ? ", " : "", el_model_types[i]->name);
        ms_error(dg, &c->it[1]->loc, "unknown model type '%s' (%s)", c->it[1]->text, names);
        return NULL;
    }
    ms_modelcard *m = ms_alloc(A, sizeof *m);
    m->name = ms_sprintf(A, "%s%s", prefix, ms_strlower(A, c->it[0]->text));
    m->type = t;
    m->loc = c->it[0]->loc;
    if (ms_design_find_model(dsn, m->name) >= 0) {
        ms_error(dg, &c->it[0]->loc, "model '%s' is defined twice", m->name);
        return NULL;
    }
    int i = 2, close = 0;
    if (i < c->nit && c->it[i]->k == NL_I_LPAREN) { i++; close = 1; }
    size_t cap = (size_t)(c->nit > 0 ? c->nit : 1);
    m->kv = ms_alloc(A, sizeof *m->kv * cap);
    m->pv = ms_alloc(A, sizeof *m->pv * cap);
    while (i < c->nit) {
        const nl_item *it = c->it[i];
        if (close && it->k == NL_I_RPAREN) { close = 0; i++; break; }
        if (it->k == NL_I_COMMA) { i++; continue; }   /* PSpice and LTspice write R=1, TC1=2 */
        if (nl_is_word(it) && !(i + 1 < c->nit && c->it[i + 1]->k == NL_I_EQ)) {
            /* a switch (ngspice's LTRA NOSTEPLIMIT): the key, set */
            ms_kv *kv = &m->kv[m->n];
            m->pv[m->n++] = (ms_pvalue){ms_expr_num(A, 1, it->loc), scope};
            *kv = (ms_kv){.key = ms_strlower(A, it->text), .text = "1", .loc = it->loc, .vloc = it->loc};
            i++;
            continue;
        }
        if (!nl_is_word(it) || i + 2 >= c->nit || c->it[i + 1]->k != NL_I_EQ || !nl_is_value(c->it[i + 2])) {
            ms_error(dg, &it->loc, "model parameters must be written key=value, found '%s'", nl_item_text(it));
            return NULL;
        }
        ms_kv *kv = &m->kv[m->n];
        ms_pvalue *pv = &m->pv[m->n];
        m->n++;
        kv->key = ms_strlower(A, it->text);
        kv->loc = it->loc;
        const nl_item *v = c->it[i + 2];
        kv->vloc = v->loc;
        kv->text = v->k == NL_I_WORD ? ms_strdup(A, v->text) : "{...}";
        /* a number or an expression; any other word ("rim:123456", a file name) stays a word */
        if (v->k == NL_I_EXPR) {
            *pv = (ms_pvalue){v->expr, scope};
            const char *via;   /* {8L}, {name}: the number's own text, for the model type's unit checks */
            int slot;
            const ms_expr *num = ms_design_number_of(dsn, v->expr, scope, &via, &slot);
            if (num && num->text) {
                kv->text = num->text;
                kv->via = via;
            }
        }
        else {
            double x;
            const char *trap;
            if (ms_parse_number_range(v->text, &x, &trap) == 1) {
                if (trap) ms_warning(dg, &v->loc, "'%s': %s", v->text, trap);
                *pv = (ms_pvalue){ms_expr_num(A, x, v->loc), scope};
            }
        }
        i += 3;
    }
    if (close) { ms_error(dg, &c->loc, "missing ')' in .model '%s'", m->name); return NULL; }
    if (i < c->nit) { ms_error(dg, &c->it[i]->loc, "unexpected '%s' after ')'", nl_item_text(c->it[i])); return NULL; }
    ms_design_add_model(dsn, m);
    return m;
}

static void read_model(ms_design *dsn, const nl_card *c, ms_diag *dg) { ms_model_read(dsn, c, dsn->global, "", dg); }

/* in a subcircuit body: read by elaboration for each instance (MS_DOT_PER_INSTANCE) */
const ms_dot ms_dot_model = {".model", MS_DOT_BEFORE_ELEMENTS, 1, MS_DOT_PER_INSTANCE, read_model};
