/* H: current-controlled voltage source.  Hname n+ n- vname transresistance
 * Branch row: v(n+) - v(n-) - r i(vname) = 0. */
#include "registry.h"

enum { P_V, P_R };
static const ms_param params[] = {
    {"vname", P_V, MS_P_ELEM, "", "controlling voltage source", 0, MS_PF_REQ, 0, &el_vsource, "controlling source"},
    {"r", P_R, MS_P_REAL, "ohm", "transresistance", 1, MS_PF_REQ, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, e->br[0], e->ref[P_V]->br[0]);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -e->p[P_R]);
}

const ms_elem_type el_ccvs = {
    .name = "current-controlled voltage source", .prefix = "H", .flags = MS_EF_M_KEEPS | MS_EF_SENSES, .nterm = 2, .nbr = 1, .params = params,
    .nslot = 5, .nedge = 1,
    .help = "CCVS", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = el_probe_branch,
    .edges = el_edges_vdef,
};
