/* YTRANSFORMER name p+ p- s+ s- n=VALUE: ideal n:1 transformer.
 * v(p+,p-) = n v(s+,s-); the current out of s+ is n times the current into
 * p+ (mechano-acoustic Sd coupling: force = Sd p, U = Sd u). One branch i_p. */
#include "registry.h"

enum { P_N };
static const ms_param params[] = {
    {"n", P_N, MS_P_REAL, "", "turns ratio (Sd for a piston, m^2)", -1, MS_PF_REQ | MS_PF_NZ, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, ms_unk(e->node[2]), e->br[0]);
    e->slot[5] = ms_stamp_reserve(s, ms_unk(e->node[3]), e->br[0]);
    e->slot[6] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[2]));
    e->slot[7] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[3]));
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double n = e->p[P_N];
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -n);   /* n i_p leaves the element into s+ */
    ms_stamp_add(s, e->slot[5], n);
    ms_stamp_add(s, e->slot[6], -n);   /* v_p - n v_s = 0 */
    ms_stamp_add(s, e->slot[7], n);
}

const ms_elem_type el_transformer = {
    .name = "transformer", .prefix = "YTRANSFORMER", .nterm = 4, .nbr = 1, .params = params, .nslot = 8, .nedge = 2,
    .help = "ideal n:1 transformer (mechano-acoustic coupling)", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_edges_twoport,
};
