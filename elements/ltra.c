/* O: lossy transmission line (ngspice's and LTspice's LTRA).
 *   Oname n1 n2 n3 n4 mname [IC=v1, i1, v2, i2]
 *   .model mname LTRA (R= L= G= C= LEN= ...)
 * R, L, G and C per unit length, LEN the length; in AC the exact uniform
 * line: series Z = (R + j w L) LEN, shunt Y = (G + j w C) LEN
 * (elements/line.h), as ngspice's LTRA computes it. ngspice 39 refuses a
 * nonzero G unless L and C are zero (an RG line); msspice takes any, with
 * a note. The model's transient controls (REL, ABS, NOSTEPLIMIT, ...) have
 * no effect in AC. */
#include "line.h"
#include <stdlib.h>
#include <string.h>
#include "passive_model.h"
#include "../util/xalloc.h"

enum { P_MODEL, P_IC };
static const ms_param params[] = {
    {"model", P_MODEL, MS_P_MODEL, "", "a .model NAME LTRA card (written by name after the nodes)", 0, MS_PF_REQ, 0,
     .model_type = &el_model_ltra},
    {"ic", P_IC, MS_P_REAL, "", "initial v1, i1, v2, i2 (transient only; no effect in AC)", -1, MS_PF_IGNORED, 4},
    {0},
};

typedef struct rlgc { double r, l, g, c, len; } rlgc;

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_modelval *m = ms_prep_model(pp, ms_sval(e, P_MODEL));
    rlgc *v = ms_xcalloc(1, sizeof *v);
    el_model_num(m, "r", &v->r);
    el_model_num(m, "l", &v->l);
    el_model_num(m, "g", &v->g);
    el_model_num(m, "c", &v->c);
    el_model_num(m, "len", &v->len);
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
    const rlgc *v = e->priv;
    el_line_load(e, s, (v->r + I * omega * v->l) * v->len, (v->g + I * omega * v->c) * v->len);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    const rlgc *v = e->priv;
    el_line_dload(e, s, (v->r + I * omega * v->l) * v->len, (v->g + I * omega * v->c) * v->len, I * v->l * v->len,
                  I * v->c * v->len);
    return 0;
}

const ms_elem_type el_ltra = {
    .name = "lossy transmission line", .prefix = "O", .nterm = 4, .nbr = 2, .params = params, .nslot = EL_LINE_NSLOT,
    .nedge = 2, .help = "lossy transmission line (LTRA model)", .derive = derive, .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_line_edges, .destroy = destroy,
};

static ms_status model_check(const ms_modelval *m, ms_diag *dg)
{
#define LINE(k, u, h) {.name = k, .type = MS_P_REAL, .unit = u, .help = h, .pos = -1, .flags = MS_PF_GE0}
#define TRAN(k) EL_MKEY(k, "", "ngspice's transient control (no effect in AC)")
    static const ms_param keys[] = {
        LINE("r", "ohm/m", "resistance per length"), LINE("l", "H/m", "inductance per length"),
        LINE("g", "S/m", "conductance per length"), LINE("c", "F/m", "capacitance per length"),
        EL_MKEY("len", "m", "the line's length"), TRAN("rel"), TRAN("abs"), TRAN("nosteplimit"), TRAN("nocontrol"),
        TRAN("lininterp"), TRAN("quadinterp"), TRAN("mixedinterp"), TRAN("compactrel"), TRAN("compactabs"),
        TRAN("truncnr"), TRAN("truncdontcut"), TRAN("steplimit"), TRAN("noprint"), {NULL}};
    int n = el_model_check_keys(m, keys, dg);
    if (n) return MS_ERR_INPUT;
    double len = 0, g = 0, l = 0, c = 0;
    for (const ms_param *k = keys; k->name; k++) {
        double v;
        if (!el_model_num(m, k->name, &v) && ms_ptable_rule(k, v) == MS_PR_GE0) {
            ms_error(dg, &m->loc, "%s of LTRA model '%s' must not be negative (got %g)", k->name, m->name, v);
            n++;
        }
    }
    if (el_model_num(m, "len", &len) || !(len > 0)) {
        ms_error(dg, &m->loc, "LTRA model '%s' needs its line's length, len= (positive)", m->name);
        n++;
    }
    el_model_num(m, "g", &g);
    el_model_num(m, "l", &l);
    el_model_num(m, "c", &c);
    if (!n && g != 0 && (l != 0 || c != 0))
        ms_note(dg, &m->loc, "LTRA model '%s' has a nonzero G with L or C: ngspice 39 refuses such a line (\"Nonzero G "
                "(except RG) line not supported yet\"); msspice computes it exactly", m->name);
    else if (!n && c == 0)
        ms_note(dg, &m->loc, "LTRA model '%s' has no C (an RL or RG line): ngspice 39 refuses such a line (\"lossy line "
                "parallel capacitance not given\"); msspice computes it exactly", m->name);
    return n ? MS_ERR_INPUT : MS_OK;
}

const ms_model_type el_model_ltra = {
    .name = "LTRA", .help = "lossy transmission line (ngspice): r, l, g, c per unit length, len", .check = model_check,
};
