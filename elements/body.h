/* .model NAME enclosure (...): a body that radiators sit on (a sphere, a
 * box, a cylinder or a closed Gmsh mesh), and its sound field with all of
 * them in it, solved over a variant's sweep (field/): the radiation
 * impedance matrix Z (self terms for each YRADIATOR, mutual terms for the
 * coupling between them) and the pressure anywhere per unit flow of each. */
#ifndef EL_BODY_H
#define EL_BODY_H
#include "registry.h"
#include "../core/design.h"

#define EL_BODY_MAX 16           /* radiators on one enclosure */

typedef struct el_body el_body;

/* An enclosure card's keys (msspice elements): name, SI unit, plausible
 * range, meaning. */
extern const ms_param el_enclosure_keys[];

/* Where a YRADIATOR sits (elements/radiator.c), or a YZFEA or YZFEA2
 * (elements/zfeafield.c, a= its radiating area's radius): 0, or -1 if on
 * no enclosure. */
typedef struct el_place {
    const char *enclosure;       /* the model's name */
    double a, x, y;
    int given_x, given_y;
    const char *face;            /* as written (NULL: the default) */
    ms_loc at, at_a, at_x, at_y, at_face;
} el_place;
int el_radiator_place(const ms_elem *e, el_place *out);
/* A radiator's body after derive, and its source index there (-1: on none). */
int el_radiator_source(const ms_elem *e, const el_body **b);
/* The enclosure a radiator of the design names (its model index), or -1. */
int el_radiator_body_model(const ms_delem *de);

/* The variant's enclosure `model` with the radiators that name it (in the
 * design's order) solved at every point of its sweep, from the run's store
 * when an equal one was solved (same card, radiators, medium and sweep);
 * the store owns it. NULL after reporting. */
const el_body *el_body_solve(const ms_prep *pp, const char *model, const ms_loc *loc);
/* The source index of radiator e (its design index) in the body, or -1. */
int el_body_index(const el_body *b, const ms_elem *e);
int el_body_count(const el_body *b);
/* Source j's element (its design index), or -1 (a diaphragm's velocity shape). */
int el_body_elem(const el_body *b, int j);
/* n x n at point k (row-major; 0 at a point of 0 Hz). */
const double complex *el_body_z(const el_body *b, int k);
/* The power matrix at point k: Re(U^H W U) is the power the flows U radiate
 * (RMS). W = Z where the solver's impedance holds the whole field (the
 * series, the BEM); the edge model's impedance is the infinite baffle's,
 * and its W the Gram matrix of its far fields, 1/(rho c) times the integral
 * of conj(F_i) F_j over the sphere. */
const double complex *el_body_w(const el_body *b, int k);
/* Pressure at the point at (m) per unit flow of source j at point k:
 * 0, or -1 inside the body (h NaN). */
int el_body_pressure(const el_body *b, int k, int j, const double at[3], double complex *h);
/* Far field r e^{jkr} p along the unit direction dir per unit flow of source j. */
void el_body_far(const el_body *b, int k, int j, const double dir[3], double complex *h);
/* The same for every source at once (h: el_body_count of them). */
int el_body_pressure_all(const el_body *b, int k, const double at[3], double complex *h);
void el_body_far_all(const el_body *b, int k, const double dir[3], double complex *h);
/* A diaphragm (YZFEA, YZFEA2) on the body is source j, the piston of its
 * radiating area (its air load, as a YRADIATOR of that area there), and
 * the sources from el_body_shape0(b, j) on are its velocity shapes (per
 * unit amplitude of each basis vector, zfeafield.h); -1: j is a radiator. */
int el_body_shape0(const el_body *b, int j);
/* How many velocity shapes diaphragm j has (0: j is a radiator). */
int el_body_nshape(const el_body *b, int j);

#endif
