#include "twin.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "ports.h"
#include "../util/xalloc.h"

static double dotv(const double *a, const double *b, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

/* The damping of a mode of stiffness k and mass m at its own frequency, as
 * the resistance a lumped piston would have there (the same Q). */
static double resistance(const fea_damping *dp, double k, double m, double f)
{
    double w = sqrt(k / m);
    switch (dp->kind) {
    case FEA_DAMP_HYST: return dp->eta * w * m;
    case FEA_DAMP_RAYLEIGH: return (dp->alpha + dp->beta * w * w) * m;
    default: return 2 * fea_damping_zeta(dp, f) * w * m;   /* band and structural alike at resonance */
    }
}

int fea_model_twin(fea_model *fm, fea_twin *tw, ms_diag *dg, const ms_loc *loc)
{
    memset(tw, 0, sizeof *tw);
    const fea_system *s = &fm->sys;
    if (!(s->F > 0) || !(s->area > 0)) {
        ms_error(dg, loc, "model '%s': a lumped twin needs a drive and a radiating set (drive=, radiate=)", fm->card.name);
        return -1;
    }
    int n = s->n;
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1));
    fea_coil_weights(s, wc);
    const double *L[2] = {wc, s->r};
    fea_static_ports(s, L, tw->x0);
    tw->kcoil = 1 / tw->x0[0];
    tw->kmean = 1 / tw->x0[2];
    tw->sd_static = s->area * tw->x0[2] / tw->x0[0];
    tw->mass = s->mass;
    tw->area = s->area;
    /* the first mode the coil drives: g_c^2 at least 1 % of the largest among the modes found */
    double gmax = 0;
    for (int k = 0; k < fm->modes.n; k++) {
        double g = dotv(wc, fm->modes.phi + (size_t)k * n, n);
        if (g * g > gmax) gmax = g * g;
    }
    for (int k = 0; k < fm->modes.n && gmax > 0; k++) {
        const double *ph = fm->modes.phi + (size_t)k * n;
        double gc = dotv(wc, ph, n), gr = dotv(s->r, ph, n);
        if (gc * gc < 0.01 * gmax) continue;
        double lam = fm->modes.lambda[k] > 0 ? fm->modes.lambda[k] : 0;   /* a rigid-body mode: 0 */
        tw->mode = k + 1;
        tw->fs = sqrt(lam) / (2 * M_PI);
        tw->mmd = 1 / (gc * gc);
        tw->kms = lam * tw->mmd;
        tw->cms = 1 / tw->kms;
        tw->rms = lam > 0 ? resistance(&fm->damp, tw->kms, tw->mmd, tw->fs) : 0;
        tw->sd = s->area * gr / gc;
        tw->mr = 1 / (gr * gr);
        tw->participation = lam > 0 ? gc * gc / lam / tw->x0[0] : NAN;
        double *mdz = fea_mass_z(s), g = dotv(ph, mdz, n);
        tw->meff_z = g * g;
        ms_free(mdz);
        break;
    }
    ms_free(wc);
    return tw->mode ? 0 : 1;
}
