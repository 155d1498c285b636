/* K: mutual coupling of two inductors.  Kname Lname1 Lname2 k
 * M = k sqrt(L1 L2), dots at each inductor's first node (SPICE). */
#include "registry.h"
#include <math.h>

enum { P_L1, P_L2, P_K };
static const ms_param params[] = {
    {"l1", P_L1, MS_P_ELEM, "", "first inductor", 0, MS_PF_REQ, 0, &el_inductor, "inductor"},
    {"l2", P_L2, MS_P_ELEM, "", "second inductor", 1, MS_PF_REQ, 0, &el_inductor, "inductor"},
    {"k", P_K, MS_P_REAL, "", "coupling coefficient, -1 <= k <= 1", 2, MS_PF_REQ, 0},
    {0},
};

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = 0;
    if (fabs(e->p[P_K]) > 1.0) {
        ms_error(dg, ms_ploc(e, P_K), "coupling coefficient k=%g of '%s' must lie in [-1, 1]", e->p[P_K], e->name);
        n++;
    }
    for (int k = P_L1; k <= P_L2; k++)
        if (e->ref[k] && el_inductor_has_rpar(e->ref[k])) {
            ms_error(dg, ms_ploc(e, k), "'%s' couples inductor '%s', whose Rpar= makes its branch current not the "
                     "inductance's: write the parallel resistor as an element of its own", e->name, ms_sval(e, k));
            n++;
        }
    if (!n && e->ref[P_L1] && e->ref[P_L1] == e->ref[P_L2]) {
        ms_error(dg, ms_ploc(e, P_L2), "'%s' couples inductor '%s' with itself", e->name, ms_sval(e, P_L1));
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    int b1 = e->ref[P_L1]->br[0], b2 = e->ref[P_L2]->br[0];
    e->slot[0] = ms_stamp_reserve(s, b1, b2);
    e->slot[1] = ms_stamp_reserve(s, b2, b1);
    return 0;
}

static double mutual(const ms_elem *e)
{
    return e->p[P_K] * sqrt(fabs(el_inductance(e->ref[P_L1]) * el_inductance(e->ref[P_L2])));
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_add(s, e->slot[0], -I * omega * mutual(e));
    ms_stamp_add(s, e->slot[1], -I * omega * mutual(e));
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_add(s, e->slot[0], -I * mutual(e));
    ms_stamp_add(s, e->slot[1], -I * mutual(e));
    return 0;
}

static int edges(const ms_elem *e, ms_edge *out) { (void)e; (void)out; return 0; }

const ms_elem_type el_mutual = {
    .name = "mutual inductance", .prefix = "K", .flags = MS_EF_COUPLES, .nterm = 0, .params = params, .nslot = 2,
    .help = "coupling of two inductors", .check = check, .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .edges = edges,
};
