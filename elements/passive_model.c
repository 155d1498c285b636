#include "passive_model.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

int el_model_num(const ms_modelval *m, const char *key, double *out)
{
    for (int i = 0; m && i < m->n; i++)
        if (!strcmp(m->kv[i].key, key) && m->kv[i].isnum) { *out = m->kv[i].num; return 0; }
    return 1;
}

static double pick(const ms_elem *e, int id, const ms_modelval *m, const char *key, double dflt)
{
    double v;
    if (id >= 0 && e->given[id]) return e->p[id];
    if (!el_model_num(m, key, &v)) return v;
    return dflt;
}

double el_temp_factor(const ms_elem *e, const ms_modelval *m, el_tempids ids)
{
    double tnom = e->med->tnom, t;
    el_model_num(m, "tnom", &tnom);
    /* ngspice: an instance temp= replaces the circuit's, and dtemp= is then not added */
    if (ids.temp >= 0 && e->given[ids.temp]) t = e->p[ids.temp];
    else t = e->med->ctemp + (ids.dtemp >= 0 && e->given[ids.dtemp] ? e->p[ids.dtemp] : 0);
    double dt = t - tnom, tce;
    if ((ids.tce >= 0 && e->given[ids.tce]) || !el_model_num(m, "tce", &tce))
        return pow(1.01, pick(e, ids.tce, m, "tce", 0) * dt);
    double tc1 = pick(e, ids.tc1, m, "tc1", 0), tc2 = pick(e, ids.tc2, m, "tc2", 0);
    return 1 + tc1 * dt + tc2 * dt * dt;
}

int el_model_check_keys(const ms_modelval *m, const ms_param *keys, ms_diag *dg)
{
    int nerr = 0;
    for (int i = 0; i < m->n; i++) {
        if (!ms_ptable_find(keys, m->kv[i].key)) {
            char list[512], hint[80];
            ms_ptable_list(keys, list, sizeof list);
            ms_error(dg, &m->kv[i].loc, "unknown parameter '%s' for a .model of type %s (%s)%s", m->kv[i].key,
                     m->type->name, list, ms_ptable_hint(&keys, 1, m->kv[i].key, hint, sizeof hint));
            nerr++;
        } else if (!m->kv[i].isnum) {
            ms_error(dg, &m->kv[i].vloc, "'%s' of model '%s' must be a number, found '%s'", m->kv[i].key, m->name, m->kv[i].text);
            nerr++;
        }
    }
    return nerr;
}

int el_passive_wanted(const ms_elem *e, const ms_prep *pp, int model_id, el_tempids ids, const ms_modelval **m)
{
    *m = e->given[model_id] ? ms_prep_model(pp, ms_sval(e, model_id)) : NULL;
    const int id[] = {ids.tc1, ids.tc2, ids.tce, ids.temp, ids.dtemp};
    int temp = 0;
    for (int i = 0; i < 5; i++) temp |= id[i] >= 0 && e->given[id[i]];
    return *m || temp;
}

int el_passive_store(ms_elem *e, const ms_prep *pp, const ms_modelval *m, el_tempids ids, double v0, double mult,
                     const char *what, int zero_ok)
{
    double v = v0 * el_temp_factor(e, m, ids) * mult;
    if (!isfinite(v) || (!zero_ok && v == 0)) {
        ms_error(pp->d, &e->loc, "%s '%s' has %s %g at its temperature", e->type->name, e->name, what, v);
        return -1;
    }
    double *p = ms_xmalloc(sizeof *p);
    *p = v;
    e->priv = p;
    return 0;
}

void el_passive_destroy(ms_elem *e)
{
    ms_free(e->priv);
    e->priv = NULL;
}
