/* E: voltage-controlled voltage source.  Ename n+ n- nc+ nc- gain
 * Branch row: v(n+) - v(n-) - gain (v(nc+) - v(nc-)) = 0. */
#include "registry.h"

enum { P_GAIN };
static const ms_param params[] = {
    {"gain", P_GAIN, MS_P_REAL, "V/V", "voltage gain", 0, MS_PF_REQ, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[2]));
    e->slot[5] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[3]));
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -e->p[P_GAIN]);
    ms_stamp_add(s, e->slot[5], e->p[P_GAIN]);
}

const ms_elem_type el_vcvs = {
    .name = "voltage-controlled voltage source", .prefix = "E", .flags = MS_EF_M_KEEPS, .nterm = 4, .nbr = 1, .params = params,
    .nslot = 6, .nedge = 1,
    .help = "VCVS", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = el_probe_branch,
    .edges = el_edges_vdef,
};
