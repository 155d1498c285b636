/* YSCREEN name a+ a- mesh=WIRES_PER_INCH s=AREA | r=RESISTANCE: fine mesh
 * screen, a pure acoustic resistance. From the mesh count, R = K(mesh)/S
 * with K from thesis Table 1 (Beranek), interpolated linearly between
 *   30: 5.67, 50: 5.88, 100: 9.10, 120: 13.5, 200: 24.6  (N s/m^3). */
#include "impedance.h"

enum { P_MESH, P_S, P_R };
static const ms_param params[] = {
    {"mesh", P_MESH, MS_P_REAL, "1/inch", "wires per inch, 30 to 200", -1, MS_PF_GT0, 0},
    {"s", P_S, MS_P_REAL, "m^2", "screen area", -1, MS_PF_GT0, 0, .lo = 1e-08, .hi = 10},
    {"r", P_R, MS_P_REAL, "N s/m^5", "acoustic resistance, instead of mesh and s", -1, MS_PF_GT0, 0, .lo = 0.1, .hi = 1e+12},
    {0},
};

static const double tab_mesh[] = {30, 50, 100, 120, 200}, tab_k[] = {5.67, 5.88, 9.10, 13.5, 24.6};

double el_screen_k(double mesh)
{
    for (int i = 0; i < 4; i++)
        if (mesh <= tab_mesh[i + 1]) {
            double t = (mesh - tab_mesh[i]) / (tab_mesh[i + 1] - tab_mesh[i]);
            return tab_k[i] + t * (tab_k[i + 1] - tab_k[i]);
        }
    return tab_k[4];
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_R]) {
        if (e->given[P_MESH] || e->given[P_S]) {
            ms_error(dg, ms_ploc(e, P_R), "screen '%s': give either r= or mesh= and s=, not both", e->name);
            return MS_ERR_INPUT;
        }
        return MS_OK;
    }
    if (!e->given[P_MESH] || !e->given[P_S]) {
        ms_error(dg, &e->loc, "screen '%s' needs r= or both mesh= and s=", e->name);
        return MS_ERR_INPUT;
    }
    if (e->p[P_MESH] < 30 || e->p[P_MESH] > 200) {
        ms_error(dg, ms_ploc(e, P_MESH), "screen '%s': mesh=%g is outside Table 1 (30 to 200 wires per inch)",
                 e->name, e->p[P_MESH]);
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_load(e, s, e->given[P_R] ? e->p[P_R] : el_screen_k(e->p[P_MESH]) / e->p[P_S]);
}

static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "the volume velocity through it"},
    {MS_EQ_NONE, NULL, NULL},
};

const ms_elem_type el_screen = {
    .name = "screen", .prefix = "YSCREEN", .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "mesh screen: acoustic resistance (Table 1)", .check = check, .setup = el_z_setup,
    .ac_load = ac_load, .ac_dload = el_dload_none, .quantities = quantities, .probe = el_probe_branch,
};
