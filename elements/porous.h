/* Absorbent fill as an equivalent fluid: a porous material with a rigid
 * frame, described from its static flow resistivity sigma (N s/m^4).
 *   db    Delany and Bazley (1970), X = rho f / sigma:
 *           Zc = rho c [1 + 0.0571 X^-0.754 - j 0.087 X^-0.732]
 *           k  = (w/c) [1 + 0.0978 X^-0.700 - j 0.189 X^-0.595]
 *   miki  Miki's refit of the same data (1990), X = f / sigma:
 *           Zc = rho c [1 + 0.0699 X^-0.632 - j 0.107 X^-0.632]
 *           k  = (w/c) [1 + 0.109 X^-0.618 - j 0.160 X^-0.618]
 *   jca   Johnson-Koplik-Dashen's dynamic density and Champoux-Allard's
 *         bulk modulus (1987, 1991), from sigma, the porosity phi, the
 *         tortuosity a_inf and the viscous and thermal lengths L, L':
 *           rho~ = (a_inf rho/phi) [1 + sigma phi/(j w rho a_inf)
 *                   sqrt(1 + j 4 a_inf^2 eta rho w/(sigma^2 L^2 phi^2))]
 *           K~   = (rho c^2/phi) / (g - (g-1) [1 - j 8 nu/(Pr L'^2 w)
 *                   sqrt(1 + j Pr L'^2 w/(16 nu))]^-1)
 *         Zc = sqrt(rho~ K~), k = w sqrt(rho~/K~); defaults a_inf = 1,
 *         L = sqrt(8 eta a_inf/(sigma phi)) (cylindrical pores), L' = 2 L
 *         (fibres). K~ runs from the isothermal rho c^2/(g phi) at low
 *         frequency to the adiabatic rho c^2/phi: the isothermal shift of a
 *         stuffed box.
 * Time convention exp(+j w t) (losses: Im k < 0), as everywhere in msspice;
 * g = 1.4 and Pr = 0.71 as in the viscothermal duct model. rho c^2 stands
 * for g P0, so that a fill that does nothing leaves the medium's own
 * stiffness. */
#ifndef EL_POROUS_H
#define EL_POROUS_H
#include <complex.h>
#include "../core/el.h"

enum { EL_FILL_MIKI, EL_FILL_DB, EL_FILL_JCA };

typedef struct el_fill {
    int model;                   /* EL_FILL_* */
    double sigma;                /* flow resistivity, N s/m^4 */
    double phi, tort, lam, lamt; /* jca: porosity, tortuosity, viscous and thermal lengths (m) */
} el_fill;

/* The model a word names (NULL: def), or -1. */
int el_fill_model(const char *word, int def);
/* Fills in the jca defaults for the lengths not given (0). */
void el_fill_defaults(el_fill *f, const ms_medium *m);
/* Characteristic impedance (Pa s/m) and wavenumber (1/m) at w. */
void el_fill_wave(const el_fill *f, const ms_medium *m, double w, double complex *zc, double complex *k);
/* The jca bulk modulus K~ (Pa), porosity included. */
double complex el_fill_bulk(const el_fill *f, const ms_medium *m, double w);
/* The frequency range of the empirical fit (db: 0.01 < rho f/sigma < 1;
 * miki: 0.001 < f/sigma < 1, the top of Delany and Bazley's data and a
 * decade below it, where the refit stays passive (Im K > 0 down to
 * f/sigma = 8.5e-4; Delany and Bazley's only above rho f/sigma = 0.014);
 * jca: none): 0, or 1 with what filled in. */
int el_fill_validity(const el_fill *f, const ms_medium *m, ms_validity *out);

/* The parameter rows of a fill, with its ids, for the element tables. */
#define EL_FILL_PARAMS(sig, mdl, phi, tort, lam, lamt)                                                                 \
    {"fill", sig, MS_P_REAL, "N s/m^4", "flow resistivity of an absorbent fill (none if absent)", -1, MS_PF_GT0, 0,      \
     .lo = 100, .hi = 1e6},                                                                                            \
    {"fillmodel", mdl, MS_P_WORD, "", "fill model: miki (default), db or jca", -1, 0, 0},                                \
    {"phi", phi, MS_P_REAL, "", "jca: porosity of the fill, 0 to 1 (default 0.99)", -1, MS_PF_GT0, 0},                  \
    {"tort", tort, MS_P_REAL, "", "jca: tortuosity, at least 1 (default 1)", -1, MS_PF_GT0, 0},                          \
    {"lambda", lam, MS_P_REAL, "m", "jca: viscous characteristic length (default sqrt(8 eta tort/(fill phi)))", -1,      \
     MS_PF_GT0, 0, .lo = 1e-6, .hi = 0.01},                                                                            \
    {"lambdat", lamt, MS_P_REAL, "m", "jca: thermal characteristic length (default 2 lambda)", -1, MS_PF_GT0, 0,         \
     .lo = 1e-6, .hi = 0.01}

/* A fill from an element's parameters (ids as in EL_FILL_PARAMS); 0 if
 * the element has no fill. def: the model without fillmodel=. */
int el_fill_of(const ms_elem *e, int sig, int mdl, int phi, int tort, int lam, int lamt, int def, el_fill *f);
/* Checks those parameters: the model word, phi in (0, 1], tort >= 1,
 * values without fill=; returns the errors. */
int el_fill_check(const ms_elem *e, ms_diag *dg, int sig, int mdl, int phi, int tort, int lam, int lamt);

#endif
