/* R: linear resistor.  Rname n+ n- value  |  r=value  [ac=value] [m=n] [scale=s]
 * ngspice's meanings: ac= the resistance in AC analysis (in place of the
 * value), m= parallel copies, scale= a factor: R = (ac or r) scale / m. */
#include "registry.h"
#include <string.h>

enum { P_R, P_AC, P_M, P_SCALE };
static const ms_param params[] = {
    {"r", P_R, MS_P_REAL, "ohm", "resistance", 0, MS_PF_REQ | MS_PF_NZ, 0},
    {"ac", P_AC, MS_P_REAL, "ohm", "resistance in AC analysis, in place of the value", -1, MS_PF_NZ, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {0},
};

static double resistance(const ms_elem *e)
{
    double r = e->given[P_AC] ? e->p[P_AC] : e->p[P_R];
    if (e->given[P_SCALE]) r *= e->p[P_SCALE];
    if (e->given[P_M]) r /= e->p[P_M];
    return r;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve4(s, ms_unk(e->node[0]), ms_unk(e->node[1]), e->slot);
    return 0;
}

static int ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, 1.0 / resistance(e));
    return 0;
}

static int probe(const ms_elem *e, const ms_sol *s, const char *q, double complex *out)
{
    if (strcmp(q, "i")) return -1;
    *out = (ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1])) / resistance(e);
    return 0;
}

const ms_elem_type el_resistor = {
    .name = "resistor", .prefix = "R", .nterm = 2, .params = params,
    .help = "linear resistor", .setup = setup, .ac_load = ac_load, .probe = probe,
};
