/* The mutual radiation terms of a FEA diaphragm (YZFEA, YZFEA2) and the
 * radiators and other diaphragms on its enclosure: written by elaboration
 * (elab/elab.c) as "coupling(NAME,DIA)" for a diaphragm DIA on enclosure
 * NAME with one radiator or more, or another diaphragm, never on a card.
 * With the body's Z (elements/body.h; source j the diaphragm's piston, s0
 * on its velocity shapes, i a radiator) and its air load in the element
 * (zfeafield.h), the radiators' flows U_m move the diaphragm (their
 * pressure on its surface, projected: the velocities mu and the basis
 * displacements mx per unit flow), and the diaphragm presses on each
 * radiator i with
 *     p_i = j w sum_b Z_(i, s0+b) x_b,   x_b = sum_l coef_bl F_l + sum_m mx_mb U_m + sum_e cx_eb . F_e,
 * F the forces the element reads from the circuit (zfea.c, zfea2.c), F_e
 * those of the body's other diaphragms e: their pressures on one another
 * are eliminated in derive (el_zfea_couple), so that coef, mx, mu and the
 * mobility are the coupled system's and cx, cu (velocities) its response
 * to the others' forces, which are their nodes' voltages. This element
 * stamps all of it: the diaphragm's rows (its ports' velocities, or the
 * one-port's branch row, F_c = (u - mu_p U - cu_p F_e)/y_p) in the
 * radiators' branch columns and the other diaphragms' node columns, and
 * -p_i in radiator i's branch row. */
#include "registry.h"
#include "body.h"
#include "zfea.h"

#define NR EL_BODY_MAX
#define ND EL_BODY_MAX
#define SL (8 + NR)              /* slots a radiator: the diaphragm's rows, its row's diaphragm columns, its row's radiator columns */
#define SD (16 + 4 * NR)         /* slots another diaphragm: the diaphragm's rows, each radiator's row, in its 4 node columns */
#define R(k) {"r" #k, k, MS_P_ELEM, "", "a radiator on the enclosure", -1, 0, 0, &el_radiator, "radiator"}
#define D(k) {"o" #k, NR + k, MS_P_ELEM, "", "another diaphragm on the enclosure", -1, 0, 0, NULL, "diaphragm"}
static const ms_param params[] = {
    {"d", 0, MS_P_ELEM, "", "the diaphragm on the enclosure", -1, 0, 0, NULL, "diaphragm"},
    R(1), R(2), R(3), R(4), R(5), R(6), R(7), R(8), R(9), R(10), R(11), R(12), R(13), R(14), R(15), R(16),
    D(1), D(2), D(3), D(4), D(5), D(6), D(7), D(8), D(9), D(10), D(11), D(12), D(13), D(14), D(15), D(16), {0},
};

static int count(const ms_elem *e)
{
    int n = 0;
    while (n < NR && e->given[n + 1] && e->ref[n + 1]) n++;
    return n;
}

static int count_other(const ms_elem *e)
{
    int n = 0;
    while (n < ND && e->given[NR + 1 + n] && e->ref[NR + 1 + n]) n++;
    return n;
}

static int branch(const ms_elem *d) { return d->type == &el_zfea; }

static int setup(ms_elem *e, ms_stamp *s)
{
    const ms_elem *d = e->ref[0];
    int n = count(e);
    for (int k = 0; k < n; k++) {
        int br = e->ref[k + 1]->br[0], *sl = e->slot + k * SL;
        for (int t = 0; t < 4; t++) {
            int u = branch(d) ? (t ? -1 : d->br[0]) : ms_unk(d->node[t]);
            sl[t] = ms_stamp_reserve(s, u, br);
            sl[4 + t] = ms_stamp_reserve(s, br, u);
        }
        for (int m = 0; m < n; m++) sl[8 + m] = ms_stamp_reserve(s, br, e->ref[m + 1]->br[0]);
    }
    for (int c = 0, no = count_other(e); c < no; c++) {
        const ms_elem *o = e->ref[NR + 1 + c];
        int *sl = e->slot + NR * SL + c * SD;
        for (int t = 0; t < 4; t++) {
            int col = t < o->nnode ? ms_unk(o->node[t]) : -1;
            for (int r = 0; r < 4; r++) {
                int row = branch(d) ? (r ? -1 : d->br[0]) : ms_unk(d->node[r]);
                sl[4 * r + t] = ms_stamp_reserve(s, row, col);
            }
            for (int k = 0; k < n; k++) sl[16 + 4 * k + t] = ms_stamp_reserve(s, e->ref[k + 1]->br[0], col);
        }
    }
    return 0;
}

/* the body's diaphragms solved together (the first of their couplings does it for all) */
static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    el_zfea_priv *pv = e->ref[0]->priv;
    if (!pv || !pv->body || !pv->nd || pv->coupled) return MS_OK;
    return el_zfea_couple(e->ref[0], pp) ? MS_ERR_INPUT : MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    const ms_elem *d = e->ref[0];
    const el_zfea_priv *pv = d->priv;
    if (!pv || !pv->body || (!pv->nm && !pv->nd)) return;
    const el_body *b = pv->body;
    int n = count(e), N = el_body_count(b), nb = pv->t->surface->nb, nl = pv->t->surface->nl, nm = pv->nm;
    int p = pv->t->port_coil ? 0 : 1, one = branch(d) || pv->oneport;
    const double complex *Z = el_body_z(b, pt), *y = el_zfea_at(d, pt);
    const double complex *coef = pv->coef + (size_t)pt * nl * nb, *mx = pv->mx + (size_t)pt * nm * nb;
    const double complex *mu = pv->mu + (size_t)pt * nm * 2;
    int at[NR];   /* each radiator's place in the diaphragm's list (-1: not on its body) */
    for (int k = 0; k < n; k++) {
        const el_body *bk;
        int i = el_radiator_source(e->ref[k + 1], &bk);
        at[k] = -1;
        for (int m = 0; i >= 0 && bk == b && m < nm; m++)
            if (pv->mj[m] == i) at[k] = m;
    }
    for (int k = 0; k < n; k++) {
        int m = at[k];
        if (m < 0) continue;
        const int *sl = e->slot + k * SL;
        /* the diaphragm's rows: the velocity U_k adds to its ports */
        if (branch(d)) ms_stamp_add(s, sl[0], mu[2 * m + p] / y[2 * p]);
        else {
            double complex uc = one ? mu[2 * m + p] : mu[2 * m], ur = one ? uc : mu[2 * m + 1];
            ms_stamp_add(s, sl[0], uc);
            ms_stamp_add(s, sl[1], -uc);
            ms_stamp_add(s, sl[2], -ur);
            ms_stamp_add(s, sl[3], ur);
        }
        /* radiator k's row: -p_k, the diaphragm's pressure on it */
        const double complex *zk = Z + (size_t)pv->mj[m] * N + pv->s0;
        double complex zr[2] = {0, 0};
        for (int l = 0; l < nl && l < 2; l++) {
            for (int q = 0; q < nb; q++) zr[l] += zk[q] * coef[(size_t)l * nb + q];
            zr[l] *= I * omega;
        }
        if (branch(d)) ms_stamp_add(s, sl[4], -zr[0] / y[2 * p]);
        else if (pv->oneport) {
            ms_stamp_add(s, sl[4], -zr[0]);
            ms_stamp_add(s, sl[5], zr[0]);
            ms_stamp_add(s, sl[6], zr[0]);
            ms_stamp_add(s, sl[7], -zr[0]);
        } else {
            ms_stamp_add(s, sl[4], -zr[0]);
            ms_stamp_add(s, sl[5], zr[0]);
            ms_stamp_add(s, sl[6], zr[1]);
            ms_stamp_add(s, sl[7], -zr[1]);
        }
        for (int c = 0; c < n; c++) {
            int mc = at[c];
            if (mc < 0) continue;
            double complex zm = 0;
            for (int q = 0; q < nb; q++) zm += zk[q] * mx[(size_t)mc * nb + q];
            zm *= I * omega;
            if (branch(d)) zm -= zr[0] * mu[2 * mc + p] / y[2 * p];   /* F_c = (u - mu_p U)/y_p */
            ms_stamp_add(s, sl[8 + c], -zm);
        }
    }
    /* the other diaphragms' forces, F_l = sum_t a_lt v(node t) */
    for (int c = 0, no = count_other(e); c < no; c++) {
        const ms_elem *o = e->ref[NR + 1 + c];
        int oc = -1;
        for (int q = 0; q < pv->nd; q++)
            if (pv->od[q] == o) oc = q;
        if (oc < 0 || !o->priv) continue;
        double a[2][4];
        el_zfea_force_map(o, a);
        const double complex *cu = pv->cu + ((size_t)pt * pv->nd + oc) * 4;
        const double complex *cx = pv->cx + ((size_t)pt * pv->nd + oc) * 2 * nb;
        const int *sl = e->slot + NR * SL + c * SD;
        for (int t = 0; t < 4 && t < o->nnode; t++) {
            double complex vt[2];   /* the ports' velocities per unit v(node t) */
            for (int i = 0; i < 2; i++) vt[i] = cu[2 * i] * a[0][t] + cu[2 * i + 1] * a[1][t];
            if (branch(d)) ms_stamp_add(s, sl[t], vt[p] / y[2 * p]);
            else {
                double complex uc = one ? vt[p] : vt[0], ur = one ? uc : vt[1];
                ms_stamp_add(s, sl[t], uc);
                ms_stamp_add(s, sl[4 + t], -uc);
                ms_stamp_add(s, sl[8 + t], -ur);
                ms_stamp_add(s, sl[12 + t], ur);
            }
            for (int k = 0; k < n; k++) {
                if (at[k] < 0) continue;
                const double complex *zk = Z + (size_t)pv->mj[at[k]] * N + pv->s0;
                double complex zp = 0, z0 = 0;   /* its shapes' pressure on radiator k per unit v(node t) */
                for (int q = 0; q < nb; q++) {
                    zp += zk[q] * (cx[q] * a[0][t] + cx[nb + q] * a[1][t]);
                    z0 += zk[q] * coef[q];
                }
                zp *= I * omega;
                /* the one-port's row reads F_c as (u - mu_p U)/y_p: less the others' share */
                if (branch(d)) zp -= I * omega * z0 * vt[p] / y[2 * p];
                ms_stamp_add(s, sl[16 + 4 * k + t], -zp);
            }
        }
    }
}

/* no frequency derivative: the body's table holds the sweep's points only */
static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt) { return -1; }

static int edges(const ms_elem *e, ms_edge *out) { (void)e; (void)out; return 0; }

/* its prefix the diaphragms': it is part of one (no card writes it, and no
 * lookup finds it: it is in no list of types) */
const ms_elem_type el_feacouple = {
    .name = "diaphragm coupling", .prefix = "YZFEA", .nterm = 0, .params = params, .nslot = NR * SL + ND * SD,
    .help = "mutual radiation terms of a FEA diaphragm and the radiators and diaphragms on its enclosure", .setup = setup,
    .derive = derive,
    .ac_load = ac_load, .ac_dload = ac_dload, .edges = edges,
};
