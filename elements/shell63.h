/* The shell63 .model type and the port tables it gives YZFEA and
 * YZFEA2. */
#ifndef EL_SHELL63_H
#define EL_SHELL63_H
#include "registry.h"
#include "../fea/model.h"

/* A model's ports over a variant's sweep, owned by the run's store (one per
 * distinct card and sweep, whatever element reads it). */
typedef struct el_fea_ports {
    fea_ports ports;             /* y: 4 values a point; x0 */
    int port_coil;               /* the card's port=coil (the one-port's velocity) */
    double area;                 /* the radiating area (u_mean's; area(NAME)) */
    int free_body;               /* no constraint */
    int warned, warned_port;     /* the one-port's warning, and port=coil's on a two-port, given (once a table) */
    /* the radiating surface's motion over the sweep and its sound field,
     * made when an output radiates the diaphragm (elements/zfeafield.c) */
    fea_surface *surface;
    struct el_zfea_field *field;
} el_fea_ports;

/* The table of the variant's card `model` at every point of the variant's
 * sweep. NULL after reporting. */
const el_fea_ports *el_shell63_ports(const ms_prep *pp, const char *model, const ms_loc *loc);

/* The model's solve for the variant's sweep added to the jobs done in
 * worker processes before the variants are prepared, unless the run or
 * the cache has it (el_shell63_ports then takes the outcome). */
void el_shell63_plan(const ms_prep *pp, const char *model, const ms_loc *loc, ms_ahead *a);

/* The radiating surface's motion over the variant's sweep (fea_model_surface),
 * kept with the table t of the same card and sweep. NULL after reporting. */
const fea_surface *el_shell63_surface(const ms_prep *pp, const char *model, el_fea_ports *t, const ms_loc *loc);

#endif
