/* The sound field of a YZFEA or YZFEA2 diaphragm in an infinite baffle:
 * its radiate= surface, projected on the baffle's plane, radiates with the
 * normal velocity the FEA computes at every node (field/rayleigh.h), the
 * harmonic solution for the forces the circuit puts on its ports. On an
 * enclosure (enclosure=) the same basis radiates through the body's BEM
 * (elements/body.c, field/vshape.h), and the element holds the body's
 * piston term as its air load. */
#ifndef EL_ZFEAFIELD_H
#define EL_ZFEAFIELD_H
#include "shell63.h"
#include "body.h"
#include "../field/vshape.h"

/* What one variant's YZFEA or YZFEA2 keeps (e->priv): the port table and,
 * when some output radiates it, the field (both the store's), and how the
 * element's forces are read from a solution. */
typedef struct el_zfea_priv {
    el_fea_ports *t;
    /* the ports' mobility (4 a point) the circuit stamps: the table's, or
     * with airload=rayleigh the table's loaded by the air in front */
    const double complex *y;
    const struct el_zfea_field *fld;
    /* the basis vectors' displacement per unit force of each port (nf nl nb):
     * the field's, or the loaded one's */
    const double complex *coef;
    /* the forces on the coil and on the surface (as fea_ports: [u_c; u_r]
     * = Y [F_c; F_r]) that give the element's solved state */
    void (*forces)(const ms_elem *e, const ms_sol *s, double complex F[2]);
    /* on an enclosure (enclosure=): its body, its piston's source there and
     * its first velocity shape's (el_body_shape0), and the mobility and
     * coefficients loaded by the piston's self term (y and coef point in) */
    const el_body *body;
    int j, s0;
    double complex *own;
    /* the body's nm radiators (their sources mj, their elements mr) press on
     * it: per unit flow of each, the basis vectors' displacements mx (nf nm
     * nb) and the ports' velocities mu (nf nm 2) they add */
    int nm, *mj;
    const ms_elem **mr;
    double complex *mx, *mu;
    /* the body's nd other diaphragms (od) press on it with their shapes (ng
     * of them, from go[c] on for od[c], the body's sources gj): per unit
     * displacement amplitude of each, the basis vectors' displacements gx
     * (nf ng nb) and the ports' velocities gu (nf ng 2) under its own air
     * load; once all of them are solved together (el_zfea_couple), per unit
     * force l of od[c]'s port, its displacements cx (nf nd 2 nb) and its
     * ports' velocities cu (nf nd 4: 2 i + l), and y, coef, mx, mu of the
     * coupled system */
    int nd, ng, *go, *gj, coupled;
    ms_elem **od;
    double complex *gx, *gu, *cx, *cu;
    int oneport;                 /* a YZFEA2 with oneport=1 */
} el_zfea_priv;

/* The placement keys of both types (their ids from `id` on), and their help. */
#define EL_ZFEA_PLACE_PARAMS(id)                                                                                      \
    {"enclosure", (id), MS_P_MODEL, "", "name of an enclosure .model the diaphragm sits on (instead of a baffle): "  \
     "its own velocity field radiates through the enclosure's BEM", -1, 0, 0, .model_type = &el_model_enclosure},      \
    {"face", (id) + 1, MS_P_WORD, "", "its face of the enclosure: front (default), back, left, right, top, bottom; "   \
     "on a mesh, its physical surface", -1, 0, 0},                                                                    \
    {"x", (id) + 2, MS_P_REAL, "m", "on an enclosure: its centre from the face's centre, along the face's u axis "    \
     "(default 0)", -1, 0, 0, .lo = 1e-4, .hi = 10},                                                                 \
    {"y", (id) + 3, MS_P_REAL, "m", "on an enclosure: its centre from the face's centre, along the face's v axis "    \
     "(default 0)", -1, 0, 0, .lo = 1e-4, .hi = 10}
/* check's share: face=, x= and y= need enclosure=. Errors. */
int el_zfea_check_place(const ms_elem *e, int id, ms_diag *dg);
/* The enclosure a YZFEA or YZFEA2 of the design sits on (its model index), or -1. */
int el_zfea_body_model(const ms_delem *de);
/* The velocities u (coil, surface; NULL: not wanted) and the basis vectors'
 * displacements x (NULL: not wanted) the pressure of the body's radiators
 * adds to the diaphragm's at the solved point (added in). */
void el_zfea_mutual(const ms_elem *e, const ms_sol *s, double complex u[2], double complex *x);
/* The forces of diaphragm e (F_c, F_r) as a map of its nodes' voltages:
 * F_l = sum_t a[l][t] v(node t) (a YZFEA's force is its terminals' voltage:
 * its branch row holds it). */
void el_zfea_force_map(const ms_elem *e, double a[2][4]);
/* The diaphragms on one body solved together: d and the others its
 * body holds (el_zfea_priv's od), their pressures on one another
 * eliminated at every point (a dense solve of all their shapes), so that
 * each one's y, coef, mx and mu are the coupled system's and cx, cu its
 * response to the others' forces. Once for all of them (coupled); 0, or -1
 * (reported). */
int el_zfea_couple(ms_elem *d, const ms_prep *pp);
/* Where the diaphragm sits (body.h's el_place; a = 0 until the body sets
 * it from the area): 0, or -1 on no enclosure. */
int el_zfea_place(const ms_elem *e, el_place *out);
/* Its velocity field for a body (the frame and group the body's): the
 * radiating surface projected on its plane, nb shapes of axial velocity per
 * unit amplitude of each basis vector; the radiating area. 0 or -1 (reported). */
int el_zfea_vshape(const ms_elem *e, const ms_prep *pp, fld_vshape *out, double *area);
/* W_ij of the radiator that is source jr of body b towards the diaphragm
 * fea on it, per unit flow of each (core/el.h's field_w): 0, or -1 where
 * fea is no diaphragm on b. */
int el_zfea_field_w_to(const ms_elem *fea, const el_body *b, int jr, const ms_sol *s, double complex *w);

/* derive's share: the field over the variant's sweep when an output of
 * the design names e (spl(), swl(), di(), lw(), eta()) or airload (1:
 * rayleigh) asks for its air load. 0 or -1 (reported). */
int el_zfea_field_derive(ms_elem *e, const ms_prep *pp, int model_id, int airload);
void el_zfea_field_free(void *fld);
/* q: the surface's volume velocity (its area times u_mean); a (with
 * the field built): the radius of the surface about the origin. 0 or -1. */
int el_zfea_field_probe(const ms_elem *e, const ms_sol *s, int q, double complex *out);
/* the element-type hooks (core/el.h: per unit volume velocity "q") */
int el_zfea_field_p(const ms_elem *e, const ms_sol *s, const double at[3], double complex *h);
int el_zfea_field_far(const ms_elem *e, const ms_sol *s, const double dir[3], double complex *h);
int el_zfea_field_w(const ms_elem *e, const ms_elem *other, const ms_sol *s, double complex *w);

#endif
