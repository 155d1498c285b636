#include "sweep.h"
#include <math.h>
#include <stdlib.h>
#include "../util/xalloc.h"

#define MAXPTS 10000000

static int int_value(ms_diag *dg, const ms_loc *loc, double v, int lo, int hi, const char *what, int *out)
{
    if (v != floor(v) || v < lo || v > hi) {
        ms_error(dg, loc, "%s must be an integer from %d to %d (got %g)", what, lo, hi, v);
        return -1;
    }
    *out = (int)v;
    return 0;
}

/* The points of ngspice 39's sweep loop (acan.c): from f1, the next point
 * f * delta (log) or f + delta (lin), accumulated, while f <= f2 + tol with
 * tol = delta f2 reltol (log) or delta reltol (lin) and ngspice's default
 * reltol 1e-3; so a dec sweep of more than 2301 points a decade, or an oct
 * sweep whose last ratio step lands just past f2, has a point above f2.
 * Only the count is ngspice's: the frequencies themselves are computed
 * without the accumulated roundoff. */
static int counted(int log_sweep, double f1, double f2, double delta)
{
    const double reltol = 1e-3;
    double tol = log_sweep ? delta * f2 * reltol : delta * reltol, f = f1;
    int n = 0;
    while (f <= f2 + tol && n <= MAXPTS) {
        n++;
        if (log_sweep) f *= delta;
        else f += delta;
    }
    return n;
}

int ms_sweep_points(const ms_sweepspec *sp, const double *v, double **f, ms_diag *dg)
{
    *f = NULL;
    if (sp->kind == MS_SW_LIST) {
        for (int i = 0; i < sp->nv; i++)
            if (!(v[i] >= 0) || !isfinite(v[i])) {
                ms_error(dg, &sp->vloc[i], "frequency must be 0 or positive (got %g)", v[i]);
                return -1;
            }
        *f = ms_xmalloc((size_t)sp->nv * sizeof(double));
        for (int i = 0; i < sp->nv; i++) (*f)[i] = v[i];
        return sp->nv;
    }
    int np;
    if (int_value(dg, &sp->vloc[0], v[0], 1, MAXPTS, "the number of points", &np)) return -1;
    double f1 = v[1], f2 = v[2];
    /* lin may start at 0 Hz (DC as the AC point omega = 0, as ngspice); dec and oct cannot */
    if (sp->kind == MS_SW_LIN ? !(f1 >= 0) : !(f1 > 0)) {
        ms_error(dg, &sp->vloc[1], "start frequency must be %s (got %g)", sp->kind == MS_SW_LIN ? "0 or positive" : "positive", f1);
        return -1;
    }
    if (!(f2 >= f1)) { ms_error(dg, &sp->vloc[2], "stop frequency %g is below the start frequency %g", f2, f1); return -1; }
    int n;
    double step;
    /* Point count and spacing as ngspice 39 computes them: dec takes
     * floor(N log10(f2/f1)) equal steps ending on f2, oct the ratio 2^(1/N);
     * the count is that of ngspice's loop (counted()), which keeps a point up
     * to f2 (1 + ratio reltol) above the stop. */
    if (sp->kind == MS_SW_LIN) {
        n = f2 > f1 ? np : 1;   /* ngspice: lin N f f is one point */
        step = n > 1 ? (f2 - f1) / (n - 1) : 0;
        if (n > 2) n = counted(0, f1, f2, step);
    } else if (sp->kind == MS_SW_DEC) {
        double ds = floor(np * log10(f2 / f1) + 1e-9);
        if (ds > MAXPTS) { ms_error(dg, &sp->loc, "too many frequency points (%.0f)", ds + 1); return -1; }
        int steps = (int)ds;
        if (steps < 1) steps = f2 > f1 ? 1 : 0;
        n = steps + 1;
        step = steps ? pow(f2 / f1, 1.0 / steps) : 1;
        if (ds >= 1) n = counted(1, f1, f2, exp(log(f2 / f1) / floor(fabs(log10(f2 / f1)) * np)));
    } else {
        step = pow(2.0, 1.0 / np);
        double dn = floor(np * log2(f2 / f1) + 1e-9) + 1;
        if (dn > MAXPTS) { ms_error(dg, &sp->loc, "too many frequency points (%.0f)", dn); return -1; }
        n = f2 > f1 ? counted(1, f1, f2, exp(log(2.0) / np)) : 1;
    }
    if (n > MAXPTS) { ms_error(dg, &sp->loc, "too many frequency points (%d)", n); return -1; }
    *f = ms_xmalloc((size_t)n * sizeof(double));
    for (int i = 0; i < n; i++) (*f)[i] = sp->kind == MS_SW_LIN ? f1 + i * step : f1 * pow(step, i);
    return n;
}
