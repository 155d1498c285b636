/* The materials of a shell63 card: the film (an isotropic sheet, an
 * orthotropic sheet or a laminate of up to 8 plies), the coil, a material
 * of its own for any surface group (KEY.GROUP=), and a viscoelastic film
 * (a frequency-dependent complex modulus E*(f): a table, or the fractional
 * Zener model). The keys, as a card writes them:
 *   sheet     t e nu rho; orthotropic: ey gxy theta (e along the
 *             reference axis, ey across it, nu = nu_xy, gxy the in-plane
 *             shear modulus, theta the axis 1 from the reference, degrees)
 *   laminate  tK eK nuK rhoK eyK gxyK thetaK, K = 1..8 from the bottom
 *   axes=     x (the global x axis on each element) or radial
 *   any group the same keys with .GROUP after them (e.dome=70g, t2.roll=)
 *   viscoelastic film: e0 einf tau order (fractional Zener), or etable=FILE
 *             (frequency, storage modulus E', loss factor eta); fref the
 *             frequency whose E' the modes are computed with. */
#ifndef FEA_MATERIAL_H
#define FEA_MATERIAL_H
#include "../util/ptable.h"
#include <complex.h>
#include "../io/curve.h"
#include "../util/diag.h"
#include "../util/kv.h"
#include "shell.h"

enum { FEA_MP_T, FEA_MP_E, FEA_MP_NU, FEA_MP_RHO, FEA_MP_EY, FEA_MP_GXY, FEA_MP_THETA, FEA_NMP };

/* What a card wrote for one material: per property, the sheet's value and
 * each layer's, and which were given. */
typedef struct fea_matspec {
    unsigned given;                          /* sheet: bit per FEA_MP_* */
    double v[FEA_NMP];
    unsigned lgiven[FEA_MAX_LAYERS];
    double lv[FEA_MAX_LAYERS][FEA_NMP];
    int axes, axes_given;
    ms_loc loc;                              /* its first key */
} fea_matspec;

enum { FEA_VISCO_NONE, FEA_VISCO_ZENER, FEA_VISCO_TABLE };
/* A viscoelastic law of the film: E*(f) = (E0 + Einf (j w tau)^a) /
 * (1 + (j w tau)^a), a = order (the fractional Zener model of Bagley &
 * Torvik, AIAA J. 21, 1983; Pritz, J. Sound Vib. 195, 1996; a = 1: the
 * standard linear solid), or E'(f) (1 + j eta(f)) from a table, splined
 * over ln f. */
typedef struct fea_visco {
    int kind;
    double e0, einf, tau, alpha;             /* alpha: the card's order= */
    ms_curve tab;
    char *file;                              /* the table's path (owned) */
    double fref;                             /* the modes' frequency (1 kHz) */
    double eref;                             /* Re E*(fref): the modulus the matrices are built with */
    unsigned given;                          /* e0 einf tau order etable fref: bits 0-5 */
    ms_loc loc;
} fea_visco;

/* E*(f). */
double complex fea_visco_modulus(const fea_visco *v, double f);
/* kappa(f) = E*(f) / eref: the factor on the stiffness built with eref. */
double complex fea_visco_kappa(const fea_visco *v, double f);
/* The range of f the law holds over (a table's); 0 and INFINITY otherwise. */
void fea_visco_range(const fea_visco *v, double *flo, double *fhi);

struct fea_model;
/* A key of the card, if it is a material's: 0 read, -1 after reporting an
 * error, 1 not a material key. */
int fea_material_key(struct fea_model *fm, const ms_kv *kv, ms_diag *dg);
/* After the card's keys: the film's and each group's material (a group
 * leaves out what the film has), and the viscoelastic law. Returns errors. */
int fea_material_finish(struct fea_model *fm, ms_diag *dg);
void fea_material_free(struct fea_model *fm);

/* The material keys of a card as parameter-table entries, into out (room
 * for max, the last one ended by a NULL name): the listing of msspice
 * elements (laminate layers as patterns, tK) and the did-you-mean. Their
 * count. */
int fea_material_keys(ms_ptable *out, int max);

#endif
