/* V: independent voltage source.  Vname n+ n- [[dc] v] [ac mag [phase]]
 *        [Rser=r] [Cpar=c]
 * Its branch current flows into n+, through the source, out of n-.
 * LTspice's Rser= is in series with the source, Cpar= across its
 * terminals: the branch row is v(n+) - v(n-) - Rser i = V. */
#include "registry.h"
#include "source_ac.h"

enum { P_RSER = SRC_END, P_CPAR };
static const ms_param params[] = {
    EL_SOURCE_PARAMS("V"),
    {"rser", P_RSER, MS_P_REAL, "ohm", "series resistance (LTspice)", -1, MS_PF_GE0, 0},
    {"cpar", P_CPAR, MS_P_REAL, "F", "capacitance across the terminals (LTspice)", -1, MS_PF_GE0, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = e->given[P_RSER] ? ms_stamp_reserve(s, e->br[0], e->br[0]) : -1;
    el_reserve_cpar(s, e, e->given[P_CPAR], e->slot + 5);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    if (e->given[P_RSER]) ms_stamp_add(s, e->slot[4], -e->p[P_RSER]);
    if (e->given[P_CPAR]) el_load_cpar(s, e->slot + 5, omega, e->p[P_CPAR]);
    ms_stamp_rhs(s, e->br[0], el_source_ac(e));
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    if (e->given[P_CPAR]) el_dload_cpar(s, e->slot + 5, e->p[P_CPAR]);
    return 0;
}

/* With Rser the source conducts like a resistor: loops of it are no short. */
static int edges(const ms_elem *e, ms_edge *out)
{
    out[0] = (ms_edge){e->node[0], e->node[1], e->given[P_RSER] ? MS_E_CONDUCT : MS_E_VDEF};
    return 1;
}

const ms_elem_type el_vsource = {
    .name = "voltage source", .prefix = "V", .flags = MS_EF_VSOURCE | MS_EF_M_KEEPS | MS_EF_LT_PARASITICS | MS_EF_LT_KEYS, .nterm = 2, .nbr = 1, .params = params, .nslot = 9, .nedge = 1,
    .help = "independent voltage source", .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = edges,
};
