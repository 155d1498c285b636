/* CTA-2034-A curves (see spin.h). */
#include "spin.h"
#include <math.h>

/* ANSI/CTA-2034-A appendix C, table 7: 0, 10, ..., 90 degrees (and 180 - angle) */
static const double W[10] = {0.000604486, 0.004730189, 0.008955027, 0.012387354, 0.014989611,
                             0.016868154, 0.018165962, 0.019006744, 0.019477787, 0.019629373};

double fld_spin_weight(int deg)
{
    deg = ((deg % 360) + 360) % 360;
    if (deg > 180) deg = 360 - deg;
    if (deg > 90) deg = 180 - deg;
    return W[deg / 10];
}

void fld_spin_dirs(double hor[FLD_SPIN_N][3], double ver[FLD_SPIN_N][3])
{
    for (int a = 0; a < FLD_SPIN_N; a++) {
        double t = a * 10 * M_PI / 180;
        hor[a][0] = sin(t);
        hor[a][1] = 0;
        hor[a][2] = cos(t);
        ver[a][0] = 0;
        ver[a][1] = sin(t);
        ver[a][2] = cos(t);
    }
}

static double p2(double complex p) { return creal(p) * creal(p) + cimag(p) * cimag(p); }
/* index of the angle deg (negative allowed) */
static int ix(int deg) { return (((deg % 360) + 360) % 360) / 10; }

/* mean of |p|^2 over a list of angles on one orbit */
static double mean(const double complex *o, const int *deg, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += p2(o[ix(deg[i])]);
    return s / n;
}

static double spl(double msq) { return 10 * log10(msq / 2 / (20e-6 * 20e-6)); }

void fld_spin_eval(const double complex *hor, const double complex *ver, fld_spin *out)
{
    /* listening window: 9 curves */
    static const int lwh[7] = {0, 10, -10, 20, -20, 30, -30}, lwv[2] = {10, -10};
    double lw = (7 * mean(hor, lwh, 7) + 2 * mean(ver, lwv, 2)) / 9;
    static const int fl[3] = {-20, -30, -40}, ce[3] = {40, 50, 60}, fr[7] = {0, 10, -10, 20, -20, 30, -30},
                     si[10] = {40, -40, 50, -50, 60, -60, 70, -70, 80, -80}, re[3] = {90, -90, 180};
    double g[5] = {mean(ver, fl, 3), mean(ver, ce, 3), mean(hor, fr, 7), mean(hor, si, 10), mean(hor, re, 3)};
    double er = (g[0] + g[1] + g[2] + g[3] + g[4]) / 5;
    /* sound power: 36 horizontal, 34 vertical (0 and 180 belong to the horizontal orbit) */
    double ws = 0, sp = 0;
    for (int a = 0; a < FLD_SPIN_N; a++) {
        double w = fld_spin_weight(10 * a);
        sp += w * p2(hor[a]);
        ws += w;
        if (a == 0 || a == 18) continue;
        sp += w * p2(ver[a]);
        ws += w;
    }
    sp /= ws;
    double pir = 0.12 * lw + 0.44 * er + 0.44 * sp;
    out->on = spl(p2(hor[0]));
    out->lw = spl(lw);
    out->er = spl(er);
    out->sp = spl(sp);
    out->pir = spl(pir);
    out->spdi = out->lw - out->sp;
    out->erdi = out->lw - out->er;
    out->floor_b = spl(g[0]);
    out->ceiling_b = spl(g[1]);
    out->front_b = spl(g[2]);
    out->side_b = spl(g[3]);
    out->rear_b = spl(g[4]);
}
