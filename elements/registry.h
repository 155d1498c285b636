/* The element registry: adding an element type (or a .model type) is one
 * file plus one line in registry.c; the parser never changes. */
#ifndef EL_REGISTRY_H
#define EL_REGISTRY_H
#include <complex.h>
#include <math.h>
#include <string.h>
#include "../core/el.h"

/* Type for an element card's first word: SPICE letter ("r12" -> resistor)
 * or Y-device ("ygyrator" -> gyrator). NULL if unknown. */
const ms_elem_type *el_lookup(const char *word);
/* All types, NULL-terminated, in manual order. */
extern const ms_elem_type *const el_types[];
/* .model types, NULL-terminated; the one named, or NULL. */
extern const ms_model_type *const el_model_types[];
const ms_model_type *el_model_lookup(const char *name);

/* the types other files name (every one is in el_types) */
extern const ms_elem_type el_resistor, el_capacitor, el_inductor, el_vsource, el_isource,
    el_vcvs, el_cccs, el_vccs, el_ccvs, el_mutual, el_gyrator, el_transformer, el_cavity, el_port,
    el_tube, el_slit, el_perforate, el_screen, el_radiator, el_waveguide, el_horn, el_driver, el_passive, el_zfea, el_zfea2, el_table, el_frd,
    el_tline, el_ltra, el_rlgc;
extern const ms_model_type el_model_shell63, el_model_r, el_model_c, el_model_l, el_model_ltra, el_model_w,
    el_model_enclosure;
/* written by elaboration for E/G LAPLACE lines, not in el_types (elements/laplace.c) */
extern const ms_elem_type el_laplace_v, el_laplace_i;
/* written by elaboration for the radiators of one enclosure: their mutual terms (elements/radcouple.c) */
extern const ms_elem_type el_radcouple;
/* written by elaboration for a FEA diaphragm and the radiators of its enclosure (elements/feacouple.c) */
extern const ms_elem_type el_feacouple;

/* 1 / z, the same bits as the complex division 1.0 / z, without its call
 * where z is +0 + j x (a reactance's admittance, I * w * C) with x from
 * DBL_MIN to 2^960: libgcc's division (__divdc3, Smith's method with the
 * operands scaled by 2^52 when one part is below DBL_MIN) gives there a
 * real part +0 / d = +0 and an imaginary part (0 (0 / d) - 2^52) / d,
 * d = 2^52 x exact: one rounding of -1/x, as -1.0 / x rounds it; below
 * DBL_MIN, 2^52 / d overflows and the real part is NaN, above 2^960 the
 * scaling differs. Any other z takes the division itself
 * (tests/unit/test_samebits.c holds the two to the bit). */
static inline double complex el_recip(double complex z)
{
    double x = cimag(z);
    if (creal(z) == 0 && !signbit(creal(z)) && x >= 0x1p-1022 && x < 0x1p960) {
        const double part[2] = {0.0, -1.0 / x};   /* a complex is laid out as its two parts (C11 6.2.5) */
        double complex r;
        memcpy(&r, part, sizeof r);
        return r;
    }
    return 1.0 / z;
}

/* Shared stamps of the element files. */
/* Branch current i through terminals (np, nm) with branch unknown br:
 * KCL entries (np,br)=+1, (nm,br)=-1 and branch-row entries (br,np)=+1,
 * (br,nm)=-1; slots[0..3]. */
void el_reserve_branch(ms_stamp *s, int np, int nm, int br, int *slots);
static inline void el_load_branch(ms_stamp *s, const int *slots)   /* inline: every point loads it */
{
    ms_stamp_add(s, slots[0], 1.0);
    ms_stamp_add(s, slots[1], -1.0);
    ms_stamp_add(s, slots[2], 1.0);
    ms_stamp_add(s, slots[3], -1.0);
}
/* ac_dload of a type whose load does not depend on omega: nothing to add. */
int el_dload_none(const ms_elem *e, ms_stamp *s, double omega, int k);
/* ac_dload of a load whose closed form in omega is long to differentiate
 * by hand (a fill's equivalent fluid, a horn's Bessel functions or its
 * integration): the fourth-order central difference of ac_load itself,
 * step h = 1e-4 omega, into the element's matrix slots (its error
 * (h^4/30) f^(5): about 1e-9 of the value for a duct 140 radians long;
 * roundoff eps f/h), its right-hand side not depending on omega. */
int el_dload_closed(const ms_elem *e, ms_stamp *s, double omega, int k);
int el_edges_vdef(const ms_elem *e, ms_edge *out);
int el_edges_idef(const ms_elem *e, ms_edge *out);
int el_edges_twoport(const ms_elem *e, ms_edge *out);
/* LTspice's Cpar across terminals 0-1: four slots from slots[0] when given
 * (else -1, which loads nothing); the admittance j omega cpar at a point. */
void el_reserve_cpar(ms_stamp *s, const ms_elem *e, int given, int *slots);
void el_load_cpar(ms_stamp *s, const int *slots, double omega, double cpar);
/* Its derivative in omega, j cpar, for ac_dload. */
void el_dload_cpar(ms_stamp *s, const int *slots, double cpar);
/* One of two alternative parameters, exactly: 0, or 1 after an error
 * ("<type> '<name>': give n1 or n2, not both" / "needs n1 or n2"). */
int el_either(const ms_elem *e, ms_diag *dg, int p1, int p2, const char *n1, const char *n2);
/* A piston's area and radius from its sd= or a= (whichever is given). */
double el_piston_area(const ms_elem *e, int sd, int a);
double el_piston_radius(const ms_elem *e, int sd, int a);
double el_inductance(const ms_elem *inductor);
/* The inductor has LTspice's Rpar= (K cannot couple it: its branch current is not the inductance's). */
int el_inductor_has_rpar(const ms_elem *inductor);
/* The current through a branch element (V, L, E, H, ...): i. */
int el_probe_branch(const ms_elem *e, const ms_sol *s, int q, double complex *out);
/* The quantities of a type that offers its current alone (i). */
extern const ms_equantity el_q_current[];
/* As el_probe_branch, and u: the mean particle velocity, the branch's
 * volume velocity over the open area; radius and area: of that area. */
int el_probe_duct(const ms_elem *e, const ms_sol *s, int q, double complex *out, double area);
/* The pressure (Pa, RMS) per volt across the terminals of YFRD e at the
 * point `at` (m, from the baffle's origin) at point k of its variant's
 * sweep and angular frequency omega (elements/frd.c). */
double complex el_frd_response(const ms_elem *e, int k, double omega, const double at[3]);

#endif
