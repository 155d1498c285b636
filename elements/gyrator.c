/* YGYRATOR name p+ p- s+ s- r=VALUE: ideal gyrator.
 * v(p+,p-) = -r i_s,  v(s+,s-) = r i_p, port currents into the + terminals;
 * a load Z on port s is seen from port p as r^2/Z (moving-coil Bl coupling:
 * force = Bl i, back-EMF = Bl u). Two branch unknowns i_p, i_s. */
#include "registry.h"

enum { P_R };
static const ms_param params[] = {
    {"r", P_R, MS_P_REAL, "ohm", "gyration resistance (Bl for a moving coil, T m)", -1, MS_PF_REQ | MS_PF_NZ, 0},
    {0},
};

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    el_reserve_branch(s, e->node[2], e->node[3], e->br[1], e->slot + 4);
    e->slot[8] = ms_stamp_reserve(s, e->br[0], e->br[1]);
    e->slot[9] = ms_stamp_reserve(s, e->br[1], e->br[0]);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    el_load_branch(s, e->slot + 4);
    ms_stamp_add(s, e->slot[8], e->p[P_R]);   /* v_p + r i_s = 0 */
    ms_stamp_add(s, e->slot[9], -e->p[P_R]);  /* v_s - r i_p = 0 */
}

const ms_elem_type el_gyrator = {
    .name = "gyrator", .prefix = "YGYRATOR", .nterm = 4, .nbr = 2, .params = params, .nslot = 10, .nedge = 2,
    .help = "ideal gyrator (electro-mechanical coupling)", .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_edges_twoport,
};
