/* The two ports of an assembled model as load and measure vectors over the
 * free DOFs: the drive set (its force vector over the total force: a unit
 * force, and the weights of its mean velocity) and the radiating surface
 * (r: a unit force spread as a uniform pressure, and the weights of its
 * mean normal velocity). Each port's load is its velocity's weights, so
 * that their responses are symmetric. */
#ifndef FEA_PORTS_H
#define FEA_PORTS_H
#include "assemble.h"

/* wc (n): the drive's unit-force weights, f / F. */
void fea_coil_weights(const fea_system *s, double *wc);
/* X0[i][j] = L_i . K^-1 L_j (row-major), NaN when K is singular (a
 * structure its constraints do not hold). */
void fea_static_ports(const fea_system *s, const double *const *L, double X0[4]);

/* M d_z, d_z a rigid translation along z of the free DOFs (malloc'ed, n):
 * a mode's effective mass along z is (phi . M d_z)^2. */
double *fea_mass_z(const fea_system *s);

#endif
