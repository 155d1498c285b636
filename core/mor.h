/* The AC sweep of a large linear deck by a reduced basis: per segment of
 * MS_AC_SEGMENT points, the full system is factored at the segment's middle
 * point, and the solution there and its frequency derivatives (the
 * elements' ac_dload) make an orthonormal real basis V; each point of the
 * segment then solves the small system V^T A(s) V y = V^T b(s) of its own
 * assembled A(s), and x = V y stands only if the full system's backward
 * error max_i |(A x - b)_i| / (|A||x| + |b|)_i is at most MS_MOR_TOL. A
 * point above it is refined with the middle point's factorization (the
 * correction joins the basis), and if still above, solved directly (a
 * fresh KLU factorization), its solution and derivatives joining the basis
 * for the segment's later points.
 * A segment's points are taken in order from its first, whatever the
 * blocking, so each point's result depends on neither the block size nor
 * the thread count. */
#ifndef MS_MOR_H
#define MS_MOR_H
#include "solve.h"

#define MS_MOR_TOL 1e-14         /* a projected point's backward error at most */

struct ms_mor;

/* Whether the variant's sweep takes the reduced basis: .options acsolver=mor,
 * or auto on a large system with many points; never where group delays are
 * printed (they need each point's factorization). */
int ms_mor_chosen(const ms_topo *t, const ms_values *v);
/* Points k0 .. k1-1 of the variant, as ms_ac_block. */
void ms_mor_block(const ms_topo *t, const ms_values *v, int k0, int k1, ms_ac_work *w, ms_result *r);
void ms_mor_free(struct ms_mor **mo);

#endif
