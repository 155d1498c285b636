/* What the distributed acoustic elements share (YWAVEGUIDE, YHORN): the
 * local wave of a duct section, and the two-port written with both volume
 * velocities as branch unknowns
 *   p_a = A p_b + B U_b,   U_a = C p_b + D U_b
 * (U_a into a+, U_b out of b+), so that no resonance makes it singular. */
#ifndef EL_DUCT_H
#define EL_DUCT_H
#include <complex.h>
#include "porous.h"
#include "registry.h"

/* How a section propagates: in air, with the viscothermal wall losses of a
 * wide circular duct (loss), or in an absorbent fill (fill, which then
 * stands for the air and its wall losses both). */
typedef struct el_duct {
    const ms_medium *med;
    int loss;
    const el_fill *fill;         /* NULL: air */
} el_duct;

/* Wavenumber k (1/m) and acoustic characteristic impedance z0 (Pa s/m^3)
 * of a section of area S at w. Wall losses, for the radius r = sqrt(S/pi)
 * and delta = sqrt(2 nu/w):
 *   k  = (w/c) [1 + (1 - j) delta/(2 r) (1 + (g-1)/sqrt(Pr))]
 *   z0 = (rho c/S) [1 + (1 - j) delta/(2 r) (1 - (g-1)/sqrt(Pr))]
 * (g = 1.4, Pr = 0.71; valid while delta << r). A fill: z0 = Zc/S. */
void el_duct_wave(const el_duct *d, double S, double w, double complex *k, double complex *z0);
/* The transfer matrix of a uniform section of length l: {A, B, C, D}. */
void el_duct_uniform(double complex k, double complex z0, double l, double complex abcd[4]);
/* d/dw of el_duct_wave's k and z0 without a fill (lossless or wall losses). */
void el_duct_dwave(const el_duct *d, double S, double w, double complex *dk, double complex *dz0);
/* d/dw of the uniform duct's matrix, from k, z0 and their derivatives. */
void el_duct_duniform(double complex k, double complex z0, double complex dk, double complex dz0, double l,
                      double complex dabcd[4]);

/* The two-port's 13 slots (terminals a+ a- b+ b-, branches U_a, U_b). */
int el_twoport_setup(ms_elem *e, ms_stamp *s);
void el_twoport_load(const ms_elem *e, ms_stamp *s, const double complex abcd[4]);
/* The derivative of el_twoport_load's stamp, d(ABCD)/dw where it put ABCD. */
void el_twoport_dload(const ms_elem *e, ms_stamp *s, const double complex dabcd[4]);
/* i: U_a; q: U_b, the flow out of b+ (what a mouth radiates). */
extern const ms_equantity el_twoport_quantities[];
int el_twoport_probe(const ms_elem *e, const ms_sol *s, int q, double complex *out);
/* Below the first cross mode of a circular section of radius r, f < 1.84 c/(2 pi r). */
int el_valid_crossmode(const ms_elem *e, const char *what, double r, ms_validity *out, int n);


/* loss=1 needs the viscous boundary layer sqrt(2 nu/w) below a tenth of the radius r. */
int el_valid_wallloss(const ms_elem *e, double r, ms_validity *out, int n);
#endif
