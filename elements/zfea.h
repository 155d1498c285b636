/* Shared by YZFEA (one port) and YZFEA2 (two ports): the port table of the
 * variant's shell63 model, one entry a sweep point. */
#ifndef EL_ZFEA_H
#define EL_ZFEA_H
#include "shell63.h"

/* derive: the table of the element's model= card into e->priv. */
int el_zfea_derive(ms_elem *e, const ms_prep *pp, int model_id);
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
    return ((const el_fea_ports *)e->priv)->ports.y + (size_t)k * 4;
}

#endif
