/* G: voltage-controlled current source.  Gname n+ n- nc+ nc- gm [m=n]
 * Current m gm (v(nc+) - v(nc-)) flows from n+ through the source to n-. */
#include "registry.h"
#include <string.h>

enum { P_GM, P_M };
static const ms_param params[] = {
    {"gm", P_GM, MS_P_REAL, "S", "transconductance", 0, MS_PF_REQ, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {0},
};

static double gm(const ms_elem *e) { return e->p[P_GM] * (e->given[P_M] ? e->p[P_M] : 1); }

static int setup(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve_cross(s, ms_unk(e->node[0]), ms_unk(e->node[1]), ms_unk(e->node[2]),
                           ms_unk(e->node[3]), e->slot);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, gm(e));
}

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = gm(e) * (ms_sol_v(s, e->node[2]) - ms_sol_v(s, e->node[3]));
    return 0;
}

const ms_elem_type el_vccs = {
    .name = "voltage-controlled current source", .prefix = "G", .flags = MS_EF_M_COPIES, .nterm = 4, .params = params, .nslot = 4, .nedge = 1,
    .help = "VCCS", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = probe, .edges = el_edges_idef,
};
