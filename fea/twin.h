/* The lumped twin of a shell63 model: the piston (mass, stiffness, area)
 * that its first coil-driven mode is, as seen from the coil, beside the
 * model's static receptances, so that the piston approximation can be
 * written and checked. With phi_k mass-normalised and the ports' weights
 * l_c (the drive's, unit total force) and r (the radiating surface's mean):
 *   g_c = l_c . phi_k, g_r = r . phi_k      (the mode at the coil and at u_mean)
 *   mmd = 1 / g_c^2                         (the mass the coil port sees near f_k)
 *   kms = lambda_k mmd, cms = 1/kms
 *   sd  = area g_r / g_c                    (U = sd u_c in that mode)
 *   participation = (g_c^2 / lambda_k) / X_cc(0)
 *                                           (its share of the coil's static compliance)
 * and meff_z = (phi_k^T M d_z)^2, the mass that moves with a rigid z motion
 * (what msspice modes prints, and not what the circuit sees). */
#ifndef FEA_TWIN_H
#define FEA_TWIN_H
#include "model.h"

typedef struct fea_twin {
    int mode;                  /* 1-based index of the first coil-driven mode (0: none found) */
    double fs;                 /* its frequency, Hz */
    double mmd, kms, cms, rms; /* at the coil; rms: its damping as a resistance at fs */
    double sd;                 /* its effective area from the coil's velocity, m^2 */
    double mr;                 /* its mass at u_mean, 1 / g_r^2 */
    double participation;      /* of the coil's static compliance (NaN for a free body) */
    double meff_z;
    double x0[4];              /* static receptance of the ports (NaN: not held) */
    double kcoil, kmean;       /* 1 / X_cc(0), 1 / X_rc(0) */
    double sd_static;          /* area X_rc(0) / X_cc(0) */
    double mass, area;
} fea_twin;

/* The model built, its modes computed (fea_model_build, fea_model_modes). 0;
 * 1 when none of the modes found moves the drive set (not reported: more
 * modes may); -1 after reporting (a model without a drive or a radiating set). */
int fea_model_twin(fea_model *fm, fea_twin *tw, ms_diag *dg, const ms_loc *loc);

#endif
