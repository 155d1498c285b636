/* YZFEA2 name c+ c- r+ r- model=NAME: a shell63 diaphragm as the two-port
 * it is. Port c is the voice coil (the force F_c on the drive set, its
 * velocity u_c), port r the radiating surface (the force it exerts on the
 * air, -F_r, and its mean normal velocity u_mean). The velocity goes in at
 * c+ and comes out at r+, as through the one-port YZFEA from m+ to m-, so
 * that the natural circuit is right:
 *   YGYRATOR bl e 0 m1 0 r=BL; YZFEA2 dia m1 0 m2 0 model=D;
 *   YTRANSFORMER sd m2 0 front back n={area(D)}
 * with u_c = i(c+), u_mean = current out of r+, v(c+,c-) = F_c and
 * v(r+,r-) = -F_r. The model's mobility [u_c; u_mean] = Y [F_c; F_r] is then
 * the admittance
 *   i(c+) =  Y_cc v(c+,c-) - Y_cr v(r+,r-)
 *   i(r+) = -Y_rc v(c+,c-) + Y_rr v(r+,r-)
 * stamped directly (no branch, no inverse): a rigid piston (Y all alike)
 * is the series element y between c+ and r+, the one-port exactly.
 * oneport=1 puts the thesis's one-port in its place (for the thesis's
 * figures, and to compare the two in one deck). */
#include "zfea.h"
#include <string.h>

enum { P_MODEL, P_ONEPORT, P_AIRLOAD, P_PLACE };
static const ms_param params[] = {
    {"model", P_MODEL, MS_P_MODEL, "", "name of a shell63 .model", -1, MS_PF_REQ, 0, .model_type = &el_model_shell63},
    {"oneport", P_ONEPORT, MS_P_REAL, "", "1: the thesis's one-port in the two-port's place (one velocity u_mean), 0: the two-port (default)", -1, 0, 0},
    {"airload", P_AIRLOAD, MS_P_WORD, "", EL_ZFEA_AIRLOAD_HELP, -1, 0, 0},
    EL_ZFEA_PLACE_PARAMS(P_PLACE),
    {0},
};

static int oneport(const ms_elem *e) { return e->given[P_ONEPORT] && e->p[P_ONEPORT] != 0; }

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (el_zfea_check_airload(e, P_AIRLOAD, dg) || el_zfea_check_place(e, P_PLACE, dg)) return MS_ERR_INPUT;
    if (e->given[P_ONEPORT] && e->p[P_ONEPORT] != 0 && e->p[P_ONEPORT] != 1) {
        ms_error(dg, ms_ploc(e, P_ONEPORT), "YZFEA2 '%s': oneport= is 0 (the two-port) or 1 (the thesis's one-port), "
                 "not %g", e->name, e->p[P_ONEPORT]);
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

/* the forces on the ports: F_c = v(c+,c-), F_r = -v(r+,r-); with oneport=1
 * the one body's, u_c = u_r = y (F_c + F_r), all of it on the coil */
static void forces(const ms_elem *e, const ms_sol *s, double complex F[2])
{
    double complex vc = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
    double complex vr = ms_sol_v(s, e->node[2]) - ms_sol_v(s, e->node[3]);
    if (oneport(e)) {
        F[0] = vc - vr;
        F[1] = 0;
        return;
    }
    F[0] = vc;
    F[1] = -vr;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    if (el_zfea_derive(e, pp, P_MODEL, P_AIRLOAD, forces)) return MS_ERR_INPUT;
    el_fea_ports *t = el_zfea_table(e);
    ((el_zfea_priv *)e->priv)->oneport = oneport(e);
    if (oneport(e)) {
        if (!t->warned) el_zfea_warn_one(e, pp, t, P_MODEL, 0, -1);
    } else if (t->port_coil && !t->warned_port) {
        t->warned_port = 1;
        ms_warning(pp->d, &e->loc, "YZFEA2 '%s': port=coil on model '%s' chooses the one-port's velocity and has "
                   "no effect on the two-port, which has both", e->name, ms_sval(e, P_MODEL));
    }
    return MS_OK;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            ms_stamp_reserve_cross(s, ms_unk(e->node[2 * i]), ms_unk(e->node[2 * i + 1]), ms_unk(e->node[2 * j]),
                                   ms_unk(e->node[2 * j + 1]), e->slot + 4 * (2 * i + j));
    return 0;
}

/* The circuit's admittance at point k: the mobility with the surface port's
 * signs turned (its current and its force point out of the diaphragm); with
 * oneport=1 the thesis's body of one velocity, u_c = u_r = y (F_c + F_r),
 * y = 1/Z of eq. 43 (Y_rc, or Y_cc with port=coil). */
static void admittance(const ms_elem *e, int k, double complex yc[4])
{
    const double complex *y = el_zfea_at(e, k);
    if (oneport(e)) {
        double complex y1 = el_zfea_table(e)->port_coil ? y[0] : y[2];
        yc[0] = y1; yc[1] = -y1; yc[2] = -y1; yc[3] = y1;
    } else {
        yc[0] = y[0]; yc[1] = -y[1]; yc[2] = -y[2]; yc[3] = y[3];
    }
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double complex yc[4];
    admittance(e, pt, yc);
    for (int q = 0; q < 4; q++) ms_stamp_y4(s, e->slot + 4 * q, yc[q]);
}

/* i: the coil's velocity u_c (the current into c+); u likewise, so that
 * x(NAME) is the coil's excursion. */
static const ms_equantity quantities[] = {
    {MS_EQ_I, "m/s", "the coil's velocity"},
    {MS_EQ_U, NULL, "the coil's velocity"},
    {MS_EQ_Q, NULL, "the volume velocity of its own field (spl())"},
    {MS_EQ_A, NULL, "the radius of its radiating surface (with its own field)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (!el_zfea_field_probe(e, s, q, out)) return 0;
    if (q != MS_EQ_I && q != MS_EQ_U) return -1;
    double complex yc[4];
    admittance(e, s->k, yc);
    double complex vc = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
    double complex vr = ms_sol_v(s, e->node[2]) - ms_sol_v(s, e->node[3]);
    double complex u[2] = {0, 0};
    el_zfea_mutual(e, s, u, NULL);   /* what the body's radiators move it by */
    *out = yc[0] * vc + yc[1] * vr + (oneport(e) ? u[el_zfea_table(e)->port_coil ? 0 : 1] : u[0]);
    return 0;
}

const ms_elem_type el_zfea2 = {
    .name = "FEA two-port diaphragm", .prefix = "YZFEA2", .flags = MS_EF_FEA, .nterm = 4, .params = params, .nslot = 16, .nedge = 2,
    .help = "a shell FEA diaphragm as a two-port: the coil (c+ c-) and the radiating surface (r+ r-)",
    .check = check, .derive = derive, .plan = el_zfea_plan, .destroy = el_zfea_destroy, .setup = setup,
    .ac_load = ac_load, .quantities = quantities, .probe = probe, .edges = el_edges_twoport, .field_p = el_zfea_field_p,
    .field_far = el_zfea_field_far, .field_w = el_zfea_field_w,
};
