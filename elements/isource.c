/* I: independent current source.  Iname n+ n- [[dc] v] [ac mag [phase]] [m=n]
 * The current (m times the value) flows from n+ through the source to n- (SPICE). */
#include "registry.h"
#include "source_ac.h"
#include <string.h>

enum { P_M = SRC_END, P_LOAD };
static const ms_param params[] = {
    EL_SOURCE_PARAMS("A"),
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"load", P_LOAD, MS_P_REAL, "", "LTspice's load flag, a flag (no effect in AC)", -1, MS_PF_ARGS | MS_PF_IGNORED, 0},
    {0},
};

static double complex current(const ms_elem *e) { return el_source_ac(e) * (e->given[P_M] ? e->p[P_M] : 1); }

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double complex i = current(e);
    ms_stamp_rhs(s, ms_unk(e->node[0]), -i);
    ms_stamp_rhs(s, ms_unk(e->node[1]), i);
}

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = current(e);
    return 0;
}

const ms_elem_type el_isource = {
    .name = "current source", .prefix = "I", .flags = MS_EF_ISOURCE | MS_EF_M_COPIES | MS_EF_LT_KEYS, .nterm = 2, .params = params, .nedge = 1,
    .help = "independent current source", .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = probe,
    .edges = el_edges_idef,
};
