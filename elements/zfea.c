/* YZFEA name m+ m- model=NAME: the one-port of a shell63 model, the thesis's
 * coupling (eq. 43): Z(f) = F / u_mean, the force on the coil over the mean
 * velocity of the radiating surface (1/Y_rc of the model's two ports), or
 * over the coil's velocity with port=coil on the card (1/Y_cc), stamped as
 * a frequency-dependent impedance between two mechanical nodes. One
 * velocity stands for both the coil's and the surface's, which is exact
 * only where the two move alike (a rigid piston, or a drive spread over the
 * radiating surface itself); YZFEA2 couples each at its own velocity. */
#include "zfea.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "impedance.h"
#include "../util/xalloc.h"

enum { P_MODEL, P_AIRLOAD, P_PLACE };
static const ms_param params[] = {
    {"model", P_MODEL, MS_P_MODEL, "", "name of a shell63 .model", -1, MS_PF_REQ, 0, .model_type = &el_model_shell63},
    {"airload", P_AIRLOAD, MS_P_WORD, "", EL_ZFEA_AIRLOAD_HELP, -1, 0, 0},
    EL_ZFEA_PLACE_PARAMS(P_PLACE),
    {0},
};

int el_zfea_check_airload(const ms_elem *e, int airload_id, ms_diag *dg)
{
    if (!e->given[airload_id] || !strcmp(ms_sval(e, airload_id), "piston") || !strcmp(ms_sval(e, airload_id), "rayleigh"))
        return 0;
    ms_error(dg, ms_ploc(e, airload_id), "%s '%s': airload=%s: the air load is piston (the circuit's, the default) or "
             "rayleigh (the modal radiation matrix)", e->type->prefix, e->name, ms_sval(e, airload_id));
    return 1;
}

int el_zfea_derive(ms_elem *e, const ms_prep *pp, int model_id, int airload_id,
                   void (*forces)(const ms_elem *, const ms_sol *, double complex F[2]))
{
    const el_fea_ports *t = el_shell63_ports(pp, ms_sval(e, model_id), &e->loc);
    if (!t) return -1;
    el_zfea_priv *pv = ms_xcalloc(1, sizeof *pv);
    pv->t = (el_fea_ports *)t;   /* the store owns it */
    pv->forces = forces;
    e->priv = pv;
    return el_zfea_field_derive(e, pp, model_id, e->given[airload_id] && !strcmp(ms_sval(e, airload_id), "rayleigh"));
}

void el_zfea_destroy(ms_elem *e)
{
    el_zfea_priv *pv = e->priv;
    if (pv) {
        ms_free(pv->own);
        ms_free(pv->mj);
        ms_free(pv->mr);
        ms_free(pv->mx);
        ms_free(pv->mu);
        ms_free(pv->od);
        ms_free(pv->go);
        ms_free(pv->gj);
        ms_free(pv->gx);
        ms_free(pv->gu);
        ms_free(pv->cx);
        ms_free(pv->cu);
    }
    ms_free(e->priv);
    e->priv = NULL;
}

void el_zfea_plan(const ms_elem *e, const ms_prep *pp, ms_ahead *a) { el_shell63_plan(pp, ms_sval(e, 0), &e->loc, a); }

/* How far the coil's and the surface's velocities part at low frequency
 * (the static receptances of the two ports: x_c / x_mean for a force on
 * the coil); beyond 2 % the one-port's single velocity is said to be wrong. */
void el_zfea_warn_one(const ms_elem *e, const ms_prep *pp, el_fea_ports *t, int model_id, int n1, int n2)
{
    const double *x0 = t->ports.x0;
    double ratio = x0[0] / x0[2];
    t->warned = 1;
    if (!isfinite(ratio) || fabs(ratio - 1) <= 0.02 || !ms_prep_in_circuit(pp, e)) return;
    char fix[256];
    if (n2 < 0) snprintf(fix, sizeof fix, "YZFEA2 without oneport=1 couples each at its own velocity");
    else snprintf(fix, sizeof fix, "'YZFEA2 %s %s 0 %s 0 model=%s' couples each at its own velocity", e->name,
                  ms_prep_node_name(pp, e->node[n1]), ms_prep_node_name(pp, e->node[n2]), ms_sval(e, model_id));
    ms_warning(pp->d, &e->loc, "%s '%s': a one-port has one velocity for the coil and the radiating surface "
               "(the thesis's approximation, eq. 43), but in model '%s' they move differently (static stiffness "
               "%.4g N/m at the coil, %.4g N/m at the mean velocity: the coil moves %.3g times as far), so the "
               "back-EMF and the acoustic load are off by up to that ratio; %s", e->type->prefix, e->name,
               ms_sval(e, model_id), 1 / x0[0], 1 / x0[2], ratio, fix);
}

/* the one-port's force on the coil: its velocity (u_mean, or u_c with
 * port=coil) over that port's mobility; none on the surface */
static void forces(const ms_elem *e, const ms_sol *s, double complex F[2])
{
    const double complex *y = el_zfea_at(e, s->k);
    int p = el_zfea_table(e)->port_coil ? 0 : 1;
    const el_zfea_priv *pv = e->priv;
    F[1] = 0;
    if (pv->body && pv->nd) {   /* its branch row holds its terminals' voltage at that force */
        F[0] = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
        return;
    }
    double complex u[2] = {0, 0};
    el_zfea_mutual(e, s, u, NULL);   /* what the body's radiators move it by */
    F[0] = (s->x[e->br[0]] - u[p]) / y[2 * p];
}

static const ms_equantity quantities[] = {
    {MS_EQ_I, "m/s", "the velocity of its drive point"},
    {MS_EQ_Q, NULL, "the volume velocity of its own field (spl())"},
    {MS_EQ_A, NULL, "the radius of its radiating surface (with its own field)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (!el_zfea_field_probe(e, s, q, out)) return 0;
    return el_probe_branch(e, s, q, out);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    return el_zfea_check_airload(e, P_AIRLOAD, dg) || el_zfea_check_place(e, P_PLACE, dg) ? MS_ERR_INPUT : MS_OK;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    if (el_zfea_derive(e, pp, P_MODEL, P_AIRLOAD, forces)) return MS_ERR_INPUT;
    el_fea_ports *t = el_zfea_table(e);
    if (!t->warned) el_zfea_warn_one(e, pp, t, P_MODEL, 0, 1);
    return MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    const double complex *y = el_zfea_at(e, pt);
    el_z_load(e, s, 1.0 / (el_zfea_table(e)->port_coil ? y[0] : y[2]));
}

const ms_elem_type el_zfea = {
    .name = "FEA one-port impedance", .prefix = "YZFEA", .flags = MS_EF_FEA, .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "the thesis's one-port of a shell FEA diaphragm: F/u_mean, one velocity for coil and surface",
    .check = check, .derive = derive, .plan = el_zfea_plan, .destroy = el_zfea_destroy, .setup = el_z_setup,
    .ac_load = ac_load,
    .quantities = quantities, .probe = probe, .field_p = el_zfea_field_p, .field_far = el_zfea_field_far,
    .field_w = el_zfea_field_w,
};
