/* Air from temperature and pressure: ideal gas density, c = sqrt(gamma R T),
 * eta = 1.86e-5 (T/293.15)^0.7 (Beranek), nu = eta/rho; rho and c may be
 * given instead (then kept as given, and nu follows the given rho). */
#ifndef MS_MEDIUM_H
#define MS_MEDIUM_H
#include "el.h"

void ms_medium_resolve(ms_medium *m, int rho_given, int c_given);
/* The medium's values by name in expressions, after the deck's own
 * parameters: rho (kg/m^3), c (m/s), eta (Pa s); m NULL while the
 * .options that define them are evaluated (an error). An ms_eval fallback. */
int ms_medium_lookup(const void *m, const char *name, double *out, const ms_loc *loc, ms_diag *dg);

#endif
