#include "medium.h"
#include <math.h>
#include <string.h>

/* Air: the specific gas constant of dry air and its ratio of specific heats
 * (ISO 2533 standard atmosphere: R = 287.05287 J/(kg K), gamma = 1.4);
 * the shear viscosity 1.86e-5 Pa s at 20 C, varying as T^0.7 (Beranek,
 * Acoustics, 1954, ch. 5, as the thesis quotes it for eq. 40-41). The
 * kinematic viscosity is eta/rho of the medium itself, so a deck's own rho
 * moves it too. */
#define R_AIR 287.05
#define GAMMA_AIR 1.4
#define ETA_20C 1.86e-5

void ms_medium_resolve(ms_medium *m, int rho_given, int c_given)
{
    double T = m->temp + 273.15;
    if (!rho_given) m->rho = m->pressure / (R_AIR * T);
    if (!c_given) m->c = sqrt(GAMMA_AIR * R_AIR * T);
    m->eta = ETA_20C * pow(T / 293.15, 0.7);
    m->nu = m->eta / m->rho;
}

int ms_medium_lookup(const void *ctx, const char *name, double *out, const ms_loc *loc, ms_diag *dg)
{
    static const char *const names[] = {"rho", "c", "eta"};
    static const char *const what[] = {"density", "speed of sound", "viscosity"};
    const ms_medium *m = ctx;
    for (int i = 0; i < 3; i++) {
        if (strcmp(name, names[i])) continue;
        if (!m) {
            ms_error(dg, loc, "'%s' is the medium's %s, which .options define: .options cannot read it", name, what[i]);
            return -1;
        }
        *out = i == 0 ? m->rho : i == 1 ? m->c : m->eta;
        return 0;
    }
    return 1;
}
