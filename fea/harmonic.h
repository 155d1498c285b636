/* Harmonic response of the drive force, reduced to the mean displacement
 * of the radiating surface u_mean(f) = r . x(f):
 *  direct: (K (1 + j a_k) + M (-w^2 + j a_m)) x = f, complex symmetric:
 *          one LDL' factorization (MUMPS) per frequency on an analysis done
 *          once;
 *  modal:  sum over modes of (r.phi)(phi.f) / D_i(w), plus the static
 *          residual r.K^-1 f - sum (r.phi)(phi.f)/lambda_i for the modes
 *          left out.
 * Damping (fea_damping), each the same for the kept modes and the residual:
 *  band:       a modal ratio zeta per frequency band (the thesis: 0.16 below
 *              4 kHz, 0.07 above), viscous: D = lambda - w^2 + 2 j zeta w_i w
 *              (ANSYS mode superposition with DMPRAT). The left-out modes lie
 *              above the cut, where that damping is small against lambda_i
 *              (2 zeta w / w_i): their residual is undamped. A sparse direct
 *              solve cannot hold viscous modal damping (its C is dense); the
 *              direct method applies the bands as structural does (ANSYS full
 *              harmonic with DMPRAT: C = (2 zeta / w) K).
 *  structural: the band ratios as a complex stiffness K (1 + 2 j zeta(f)),
 *              in both methods alike (the residual too).
 *  hysteretic: complex stiffness K (1 + j eta), in both methods alike.
 *  rayleigh:   C = alpha M + beta K, in both methods alike; the left-out
 *              modes (lambda >> w alpha) respond as K (1 + j w beta).
 * A viscoelastic film (visco): where every element is of it, K(f) =
 * kappa(f) K, so the modes of K stay the modes and each responds with
 * kappa(f) lambda_i (the residual with K/kappa): the modal method is exact.
 * Beside elastic parts K(f) = K_e + kappa(f) Kv is no longer one matrix
 * times a number, and only the direct method solves it (modal: an error). */
#ifndef FEA_HARMONIC_H
#define FEA_HARMONIC_H
#include <complex.h>
#include "eigen.h"
#include "material.h"

enum { FEA_DAMP_BAND, FEA_DAMP_STRUCT, FEA_DAMP_HYST, FEA_DAMP_RAYLEIGH };
typedef struct fea_damping {
    int kind;
    int nband;
    double fedge[8];         /* band i covers f < fedge[i] (last: to infinity) */
    double zeta[8];
    double eta;
    double alpha, beta;
    /* a viscoelastic film: its stiffness (all of K with s->visco_all, else
     * s->Kv) times kappa(f) = E*(f) / E_ref, the other damping on top; NULL: none */
    const fea_visco *visco;
} fea_damping;

double fea_damping_zeta(const fea_damping *d, double f);
int fea_harmonic_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, int procs, double complex *umean,
                        char *err, size_t errlen);
/* residual: 1 to add the static correction (needs K positive definite). */
int fea_harmonic_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       int residual, double complex *umean, char *err, size_t errlen);
/* The general form: for loads L[j] and measures W[i] (free-DOF vectors),
 * out[(k nw + i) nl + j] = W[i] . x_j(f_k). The two above are L = {f}, W = {r}. */
int fea_response_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       const double *const *L, int nl, const double *const *W, int nw, int residual,
                       double complex *out, char *err, size_t errlen);
/* The direct method on up to procs solver processes (at least one; fewer
 * where the memory the first needs says so). */
int fea_response_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, const double *const *L,
                        int nl, const double *const *W, int nw, int procs, double complex *out, char *err,
                        size_t errlen);
/* The displacement of every free DOF at f under the load l (an operating
 * deflection shape): the modal sum and the static residual's vector, as
 * fea_response_modal takes them. 0, or -1 (message in err). */
int fea_response_shape(const fea_system *s, const fea_modes *md, const fea_damping *d, double f, const double *l,
                       double complex *x, char *err, size_t errlen);
/* The responses to the loads L[j] in a basis of displacement vectors: the
 * kept modes, then each load's static residual vector (K^-1 l_j less the
 * kept modes' share of it, into res + j n: nl vectors of n). Basis vector
 * b (nb = nm + nl of them) responds to a generalized force with its
 * receptance h[k nb + b] at f[k] (1/D_m for a mode, the residual's damped
 * factor for a residual), and load j is the generalized force
 * g[b nl + j] on it (phi_m . l_j for a mode, 1 on its own residual):
 *   x_j(f_k) = sum_b h[k nb + b] g[b nl + j] psi_b,
 * fea_response_shape's sum, split so that a caller can keep the few
 * vectors of a sweep and add loads of its own (the air on the radiating
 * surface). 0 or -1. */
int fea_response_basis(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       const double *const *L, int nl, double *res, double complex *h, double *g, char *err,
                       size_t errlen);
/* x = K^-1 b (static), for tests and the residual; 0 or -1. */
int fea_static(const fea_system *s, const double *b, double *x);
/* x[j] = K^-1 b[j] for nl loads: by refinement on s->Ls where the modes
 * left it (to about 1e-10 relative), else on one factorization of K; 0 or -1. */
int fea_static_loads(const fea_system *s, int nl, const double *const *b, double *const *x);

#endif
