/* L: linear inductor, with a branch current so that K can couple it.
 * Lname n+ n- value [ic=i] [m=n] [scale=s]: L = value scale / m (ngspice)
 * Branch row: v(n+) - v(n-) - jwL i - sum jwM i_other = 0 (K adds the M terms). */
#include "registry.h"

enum { P_L, P_IC, P_M, P_SCALE };
static const ms_param params[] = {
    {"l", P_L, MS_P_REAL, "H", "inductance", 0, MS_PF_REQ | MS_PF_NZ, 0},
    {"ic", P_IC, MS_P_REAL, "A", "initial condition (transient only; no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, e->br[0], e->br[0]);
    return 0;
}

static int ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -I * omega * el_inductance(e));
    return 0;
}

const ms_elem_type el_inductor = {
    .name = "inductor", .prefix = "L", .nterm = 2, .nbr = 1, .params = params,
    .help = "linear inductor", .setup = setup, .ac_load = ac_load, .probe = el_probe_branch,
};

double el_inductance(const ms_elem *e)
{
    return e->p[P_L] * (e->given[P_SCALE] ? e->p[P_SCALE] : 1) / (e->given[P_M] ? e->p[P_M] : 1);
}
