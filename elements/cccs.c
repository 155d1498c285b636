/* F: current-controlled current source.  Fname n+ n- vname gain [m=n]
 * Current m gain i(vname) flows from n+ through the source to n-. */
#include "registry.h"
#include <string.h>

enum { P_V, P_GAIN, P_M };
static const ms_param params[] = {
    {"vname", P_V, MS_P_ELEM, "", "controlling voltage source", 0, MS_PF_REQ, 0, &el_vsource, "controlling source"},
    {"gain", P_GAIN, MS_P_REAL, "A/A", "current gain", 1, MS_PF_REQ, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {0},
};

static double gain(const ms_elem *e) { return e->p[P_GAIN] * (e->given[P_M] ? e->p[P_M] : 1); }

static int setup(ms_elem *e, ms_stamp *s)
{
    int br = e->ref[P_V]->br[0];
    e->slot[0] = ms_stamp_reserve(s, ms_unk(e->node[0]), br);
    e->slot[1] = ms_stamp_reserve(s, ms_unk(e->node[1]), br);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_add(s, e->slot[0], gain(e));
    ms_stamp_add(s, e->slot[1], -gain(e));
}

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = gain(e) * s->x[e->ref[P_V]->br[0]];
    return 0;
}

const ms_elem_type el_cccs = {
    .name = "current-controlled current source", .prefix = "F", .flags = MS_EF_M_COPIES | MS_EF_SENSES, .nterm = 2, .params = params, .nslot = 2, .nedge = 1,
    .help = "CCCS", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = probe,
    .edges = el_edges_idef,
};
