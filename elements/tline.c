/* T: lossless transmission line (SPICE).
 *   Tname n1 n2 n3 n4 Z0=z [TD=t] [F=f [NL=nl]] [IC=v1, i1, v2, i2]
 * Port 1 is (n1, n2), port 2 (n3, n4); Z0 (also ZO) the characteristic
 * impedance, TD the delay, else NL/F (NL, the length in wavelengths at F,
 * defaults to 0.25). In AC the exact two-port of electrical length
 * theta = omega TD: A = cos theta, B = j Z0 sin theta, C = j sin theta / Z0
 * (elements/line.h), as ngspice computes it. */
#include "line.h"

enum { P_Z0, P_TD, P_F, P_NL, P_IC, P_REL = P_IC + 4, P_ABS };
static const ms_param params[] = {
    {"z0", P_Z0, MS_P_REAL, "ohm", "characteristic impedance", -1, MS_PF_GT0, 0},
    {"zo", P_Z0, MS_P_REAL, "ohm", "characteristic impedance (z0)", -1, MS_PF_GT0, 0},
    {"td", P_TD, MS_P_REAL, "s", "delay", -1, MS_PF_GE0, 0},
    {"f", P_F, MS_P_REAL, "Hz", "frequency at which the line is nl wavelengths long", -1, MS_PF_GT0, 0},
    {"nl", P_NL, MS_P_REAL, "", "length in wavelengths at f (default 0.25)", -1, MS_PF_GT0, 0},
    {"ic", P_IC, MS_P_REAL, "", "initial v1, i1, v2, i2 (transient only; no effect in AC)", -1, MS_PF_IGNORED, 4},
    {"rel", P_REL, MS_P_REAL, "", "ngspice's transient breakpoint control (no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"abs", P_ABS, MS_P_REAL, "", "ngspice's transient breakpoint control (no effect in AC)", -1, MS_PF_IGNORED, 0},
    {0},
};

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = 0;
    if (!e->given[P_Z0]) {
        ms_error(dg, &e->loc, "transmission line '%s' needs its characteristic impedance Z0=", e->name);
        n++;
    }
    if (!e->given[P_TD] && !e->given[P_F]) {
        ms_error(dg, &e->loc, "transmission line '%s' needs TD= (its delay), or F= and NL= (its length in wavelengths at F)",
                 e->name);
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

static double delay(const ms_elem *e)
{
    if (e->given[P_TD]) return e->p[P_TD];
    return (e->given[P_NL] ? e->p[P_NL] : 0.25) / e->p[P_F];
}

static int setup(ms_elem *e, ms_stamp *s)
{
    el_line_setup(e, s);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    /* per unit delay: series j w Z0, shunt j w / Z0 */
    double td = delay(e), z0 = e->p[P_Z0];
    el_line_load(e, s, I * omega * td * z0, I * omega * td / z0);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double td = delay(e), z0 = e->p[P_Z0];
    el_line_dload(e, s, I * omega * td * z0, I * omega * td / z0, I * td * z0, I * td / z0);
    return 0;
}

const ms_elem_type el_tline = {
    .name = "transmission line", .prefix = "T", .nterm = 4, .nbr = 2, .params = params, .nslot = EL_LINE_NSLOT,
    .nedge = 2, .help = "lossless transmission line", .check = check, .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_line_edges,
};
