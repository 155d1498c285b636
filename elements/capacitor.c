/* C: linear capacitor.  Cname n+ n- value [ic=v] [m=n] [scale=s]: C = value scale m (ngspice) */
#include "registry.h"
#include <string.h>

enum { P_C, P_IC, P_M, P_SCALE };
static const ms_param params[] = {
    {"c", P_C, MS_P_REAL, "F", "capacitance", 0, MS_PF_REQ, 0},
    {"ic", P_IC, MS_P_REAL, "V", "initial condition (transient only; no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {0},
};

static double capacitance(const ms_elem *e)
{
    return e->p[P_C] * (e->given[P_SCALE] ? e->p[P_SCALE] : 1) * (e->given[P_M] ? e->p[P_M] : 1);
}

static int setup(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve4(s, ms_unk(e->node[0]), ms_unk(e->node[1]), e->slot);
    return 0;
}

static int ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, I * omega * capacitance(e));
    return 0;
}

static int probe(const ms_elem *e, const ms_sol *s, const char *q, double complex *out)
{
    if (strcmp(q, "i")) return -1;
    *out = I * s->omega * capacitance(e) * (ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]));
    return 0;
}

const ms_elem_type el_capacitor = {
    .name = "capacitor", .prefix = "C", .nterm = 2, .params = params,
    .help = "linear capacitor", .setup = setup, .ac_load = ac_load, .probe = probe,
};
