/* W: HSPICE's W element, a uniform RLGC line, for one conductor (N=1).
 *   Wname n1 n2 n3 n4 N=1 L=length RLGCmodel=mname
 *   .model mname W MODELTYPE=RLGC N=1 Lo= Co= Ro= Go= [Rs= Gd=]
 * Lo, Co, Ro, Go per unit length (Ro, Go may be left out), L the length;
 * in AC the exact line of elements/line.h, as the O (LTRA) line with the
 * same R, L, G, C. The frequency-dependent losses Rs (skin effect) and Gd
 * (dielectric loss) are not read: a model giving them nonzero is an error.
 * ngspice 39 has no such line (its W is a current-controlled switch). */
#include "line.h"
#include <stdlib.h>
#include <string.h>
#include "passive_model.h"
#include "../util/xalloc.h"

enum { P_N, P_LEN, P_MODEL };
static const ms_param params[] = {
    {"n", P_N, MS_P_REAL, "", "number of conductors (1)", -1, 0, 0},
    {"l", P_LEN, MS_P_REAL, "m", "length of the line", -1, MS_PF_GT0, 0},
    {"rlgcmodel", P_MODEL, MS_P_MODEL, "", "a .model NAME W card, MODELTYPE=RLGC", -1, 0, 0, .model_type = &el_model_w},
    {0},
};

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_N] && e->p[P_N] != 1) {
        ms_error(dg, ms_ploc(e, P_N), "W line '%s' has N=%g conductors: msspice reads a single line (N=1) only", e->name,
                 e->p[P_N]);
        return MS_ERR_INPUT;
    }
    if (!e->given[P_MODEL]) {
        ms_error(dg, &e->loc, "W line '%s' needs RLGCmodel= (HSPICE's W element; ngspice's W, a current-controlled "
                 "switch, switches at its operating point, which msspice does not compute)", e->name);
        return MS_ERR_INPUT;
    }
    if (!e->given[P_LEN]) {
        ms_error(dg, &e->loc, "W line '%s' needs L= (its length)", e->name);
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

typedef struct perlen { double r, l, g, c; } perlen;

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_modelval *m = ms_prep_model(pp, ms_sval(e, P_MODEL));
    perlen *v = ms_xcalloc(1, sizeof *v);
    el_model_num(m, "ro", &v->r);
    el_model_num(m, "lo", &v->l);
    el_model_num(m, "go", &v->g);
    el_model_num(m, "co", &v->c);
    e->priv = v;
    return MS_OK;
}

static void destroy(ms_elem *e)
{
    ms_free(e->priv);
    e->priv = NULL;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    el_line_setup(e, s);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    const perlen *v = e->priv;
    double len = e->p[P_LEN];
    el_line_load(e, s, (v->r + I * omega * v->l) * len, (v->g + I * omega * v->c) * len);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    const perlen *v = e->priv;
    double len = e->p[P_LEN];
    el_line_dload(e, s, (v->r + I * omega * v->l) * len, (v->g + I * omega * v->c) * len, I * v->l * len, I * v->c * len);
    return 0;
}

const ms_elem_type el_rlgc = {
    .name = "RLGC line", .prefix = "W", .nterm = 4, .nbr = 2, .params = params, .nslot = EL_LINE_NSLOT, .nedge = 2,
    .help = "uniform RLGC transmission line (HSPICE's W element, N=1)", .check = check, .derive = derive,
    .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_line_edges, .destroy = destroy,
};

static ms_status model_check(const ms_modelval *m, ms_diag *dg)
{
    static const char *const keys[] = {"modeltype", "n", "lo", "co", "ro", "go", "rs", "gd", NULL};
    int n = 0;
    for (int i = 0; i < m->n; i++)   /* MODELTYPE=RLGC is a word */
        if (!strcmp(m->kv[i].key, "modeltype") && strcasecmp(m->kv[i].text, "rlgc")) {
            ms_error(dg, &m->kv[i].vloc, "W model '%s': MODELTYPE=%s is not read (only RLGC)", m->name, m->kv[i].text);
            n++;
        }
    for (int i = 0; i < m->n; i++) {
        int ok = 0;
        for (int j = 0; keys[j] && !ok; j++) ok = !strcmp(keys[j], m->kv[i].key);
        if (!ok) {
            ms_error(dg, &m->kv[i].loc, "unknown parameter '%s' for a .model of type W (MODELTYPE N LO CO RO GO RS GD)",
                     m->kv[i].key);
            n++;
        } else if (strcmp(m->kv[i].key, "modeltype") && !m->kv[i].isnum) {
            ms_error(dg, &m->kv[i].vloc, "'%s' of model '%s' must be a number, found '%s'", m->kv[i].key, m->name,
                     m->kv[i].text);
            n++;
        }
    }
    if (n) return MS_ERR_INPUT;
    double v;
    if (!el_model_num(m, "n", &v) && v != 1) {
        ms_error(dg, &m->loc, "W model '%s' has N=%g conductors: msspice reads a single line (N=1) only", m->name, v);
        n++;
    }
    static const char *const fd[] = {"rs", "gd"};
    for (int k = 0; k < 2; k++)
        if (!el_model_num(m, fd[k], &v) && v != 0) {
            ms_error(dg, &m->loc, "W model '%s': %s=%g is a loss that changes with frequency (%s), not read: msspice "
                     "reads lines whose Ro, Lo, Go, Co are constant", m->name, fd[k], v,
                     k ? "dielectric loss, G = Go + f Gd" : "skin effect, R = Ro + (1 + j) sqrt(f) Rs");
            n++;
        }
    static const char *const pos[] = {"lo", "co", "ro", "go"};
    for (int k = 0; k < 4; k++)
        if (!el_model_num(m, pos[k], &v) && v < 0) {
            ms_error(dg, &m->loc, "%s of W model '%s' must not be negative (got %g)", pos[k], m->name, v);
            n++;
        }
    if (el_model_num(m, "lo", &v) || el_model_num(m, "co", &v)) {
        ms_error(dg, &m->loc, "W model '%s' needs Lo= and Co= (per unit length)", m->name);
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

const ms_model_type el_model_w = {
    .name = "W", .help = "RLGC line (HSPICE's W element, MODELTYPE=RLGC, N=1): lo, co, ro, go per unit length",
    .check = model_check,
};
