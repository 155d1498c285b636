#include "medium.h"
#include <math.h>
#include <string.h>

#define R_AIR 287.05        /* specific gas constant of dry air, J/(kg K) */
#define GAMMA_AIR 1.4

void ms_medium_resolve(ms_medium *m, int rho_given, int c_given)
{
    double T = m->temp + 273.15;
    if (!rho_given) m->rho = m->pressure / (R_AIR * T);
    if (!c_given) m->c = sqrt(GAMMA_AIR * R_AIR * T);
    m->eta = 1.86e-5 * pow(T / 293.15, 0.7);
    m->nu = 1.56e-5 * pow(T / 293.15, 1.7) * (101325.0 / m->pressure);
}

int ms_medium_lookup(const void *ctx, const char *name, double *out, const ms_loc *loc, ms_diag *d)
{
    static const char *const names[] = {"rho", "c", "eta"};
    static const char *const what[] = {"density", "speed of sound", "viscosity"};
    const ms_medium *m = ctx;
    for (int i = 0; i < 3; i++) {
        if (strcmp(name, names[i])) continue;
        if (!m) {
            ms_error(d, loc, "'%s' is the medium's %s, which .options define: .options cannot read it", name, what[i]);
            return -1;
        }
        *out = i == 0 ? m->rho : i == 1 ? m->c : m->eta;
        return 0;
    }
    return 1;
}
