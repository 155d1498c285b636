/* Shared by YZFEA (one port) and YZFEA2 (two ports): the port table of the
 * variant's shell63 model, one entry a sweep point. */
#ifndef EL_ZFEA_H
#define EL_ZFEA_H
#include "zfeafield.h"

/* derive: the table of the element's model= card (and its field, when an
 * output radiates the element) into e->priv (el_zfea_priv), forces the
 * element's reading of its forces from a solution. */
int el_zfea_derive(ms_elem *e, const ms_prep *pp, int model_id, int airload_id,
                   void (*forces)(const ms_elem *, const ms_sol *, double complex F[2]));
/* check's share: airload= is piston or rayleigh. Errors. */
int el_zfea_check_airload(const ms_elem *e, int airload_id, ms_diag *dg);
/* the parameter's help, for both types' tables */
#define EL_ZFEA_AIRLOAD_HELP "the air in front of the surface: piston (default: the circuit's loads on the surface " \
    "port, acting on its mean velocity; on an enclosure, the enclosure's self term of the piston of its area, in the " \
    "element) or rayleigh (the modal radiation matrix of the FEA's basis, in the element: the half space's in a baffle, " \
    "the enclosure's BEM on one)"
void el_zfea_destroy(ms_elem *e);
static inline el_fea_ports *el_zfea_table(const ms_elem *e) { return ((const el_zfea_priv *)e->priv)->t; }
/* plan: the solve of the element's model= card (parameter 0 of both types) ahead. */
void el_zfea_plan(const ms_elem *e, const ms_prep *pp, ms_ahead *a);
/* The one-port's warning (once a table): the coil's and the surface's
 * velocities part by more than 2 % at low frequency, and e is in a
 * circuit; n1, n2: the terminals the suggested YZFEA2 line takes (n2 < 0:
 * e is a YZFEA2 with oneport=1). */
void el_zfea_warn_one(const ms_elem *e, const ms_prep *pp, el_fea_ports *t, int model_id, int n1, int n2);
/* The port table (4 mobilities) at point k. */
static inline const double complex *el_zfea_at(const ms_elem *e, int k)
{
    return ((const el_zfea_priv *)e->priv)->y + (size_t)k * 4;
}

#endif
