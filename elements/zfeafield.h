/* The sound field of a YZFEA or YZFEA2 diaphragm in an infinite baffle:
 * its radiate= surface, projected on the baffle's plane, radiates with the
 * normal velocity the FEA computes at every node (field/rayleigh.h), the
 * harmonic solution for the forces the circuit puts on its ports. */
#ifndef EL_ZFEAFIELD_H
#define EL_ZFEAFIELD_H
#include "shell63.h"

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
} el_zfea_priv;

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
