/* The CTA-2034-A ("spinorama") curves from the pressures on the standard's
 * two orbits: horizontal (phi = 0, angle towards +x) and vertical (phi = 90,
 * angle towards +y: up), 10 degree steps, index a = angle / 10 for 0 .. 350
 * (350 is -10). Curves (ANSI/CTA-2034-A, 2015, sections 5.2-5.4, appendix C):
 *   on-axis          0
 *   listening window 0, +-10 vertical, +-10, +-20, +-30 horizontal
 *   early reflections, the mean of five groups' means:
 *     floor -20, -30, -40 vertical     ceiling 40, 50, 60 vertical
 *     front 0, +-10, +-20, +-30 horizontal
 *     side +-40, +-50, +-60, +-70, +-80 horizontal
 *     rear 180, +-90 horizontal (the standard's list; some read it as the
 *          whole rear half of the horizontal orbit)
 *   sound power: the 70 points (36 horizontal, 34 vertical: 0 and 180 once)
 *     weighted by the spherical quadrangle each represents (appendix C:
 *     0.000604486 at 0 and 180, ..., 0.019629373 at 90), a weighted mean
 *   predicted in-room response 0.12 LW + 0.44 ER + 0.44 SP
 *   SPDI = LW - SP, ERDI = LW - ER (dB)
 * Every mean is of squared pressures (energy); levels are SPL in dB re 20 uPa
 * of the rms pressure |p|/sqrt 2. */
#ifndef FLD_SPIN_H
#define FLD_SPIN_H
#include <complex.h>

#define FLD_SPIN_N 36

typedef struct fld_spin {
    double on, lw, er, sp, pir, spdi, erdi;
    double floor_b, ceiling_b, front_b, side_b, rear_b;     /* the early reflections' groups */
} fld_spin;

/* The orbits' unit directions: hor[a], ver[a] at angle 10 a degrees. */
void fld_spin_dirs(double hor[FLD_SPIN_N][3], double ver[FLD_SPIN_N][3]);
/* The sound power weight of the point at angle deg on either orbit (appendix C). */
double fld_spin_weight(int deg);
void fld_spin_eval(const double complex *hor, const double complex *ver, fld_spin *out);

#endif
