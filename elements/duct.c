#include "duct.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

void el_duct_wave(const el_duct *d, double S, double w, double complex *k, double complex *z0)
{
    const ms_medium *m = d->med;
    if (d->fill) {
        double complex zc;
        el_fill_wave(d->fill, m, w, &zc, k);
        *z0 = zc / S;
        return;
    }
    *k = w / m->c;
    *z0 = m->rho * m->c / S;
    if (d->loss) {
        const double g = 1.4, pr = 0.71;
        double r = sqrt(S / M_PI), delta = sqrt(2 * m->nu / w), eps = delta / (2 * r);
        *k *= 1 + (1 - I) * eps * (1 + (g - 1) / sqrt(pr));
        *z0 *= 1 + (1 - I) * eps * (1 - (g - 1) / sqrt(pr));
    }
}

void el_duct_dwave(const el_duct *d, double S, double w, double complex *dk, double complex *dz0)
{
    const ms_medium *m = d->med;
    *dk = 1 / m->c;
    *dz0 = 0;
    if (d->loss) {   /* k = (w/c)(1 + fk), z0 = z00 (1 + fz), fk and fz going as w^-1/2 */
        const double g = 1.4, pr = 0.71;
        double r = sqrt(S / M_PI), delta = sqrt(2 * m->nu / w), eps = delta / (2 * r);
        double complex fk = (1 - I) * eps * (1 + (g - 1) / sqrt(pr)), fz = (1 - I) * eps * (1 - (g - 1) / sqrt(pr));
        *dk = (1 + fk / 2) / m->c;
        *dz0 = m->rho * m->c / S * (-fz / (2 * w));
    }
}

void el_duct_duniform(double complex k, double complex z0, double complex dk, double complex dz0, double l,
                      double complex dabcd[4])
{
    double complex c = ccos(k * l), s = csin(k * l);
    dabcd[0] = -s * l * dk;
    dabcd[1] = I * (dz0 * s + z0 * c * l * dk);
    dabcd[2] = I * (c * l * dk / z0 - s * dz0 / (z0 * z0));
    dabcd[3] = dabcd[0];
}

void el_duct_uniform(double complex k, double complex z0, double l, double complex abcd[4])
{
    double complex c = ccos(k * l), s = csin(k * l);
    abcd[0] = c;
    abcd[1] = I * z0 * s;
    abcd[2] = I * s / z0;
    abcd[3] = c;
}

int el_twoport_setup(ms_elem *e, ms_stamp *s)
{
    int ua = e->br[0], ub = e->br[1];
    int ap = ms_unk(e->node[0]), am = ms_unk(e->node[1]), bp = ms_unk(e->node[2]), bm = ms_unk(e->node[3]);
    e->slot[0] = ms_stamp_reserve(s, ap, ua);   /* U_a leaves node a+ into the duct */
    e->slot[1] = ms_stamp_reserve(s, am, ua);
    e->slot[2] = ms_stamp_reserve(s, bp, ub);   /* U_b enters node b+ from the duct */
    e->slot[3] = ms_stamp_reserve(s, bm, ub);
    /* row ua: p_a - A p_b - B U_b = 0 */
    e->slot[4] = ms_stamp_reserve(s, ua, ap);
    e->slot[5] = ms_stamp_reserve(s, ua, am);
    e->slot[6] = ms_stamp_reserve(s, ua, bp);
    e->slot[7] = ms_stamp_reserve(s, ua, bm);
    e->slot[8] = ms_stamp_reserve(s, ua, ub);
    /* row ub: U_a - C p_b - D U_b = 0 */
    e->slot[9] = ms_stamp_reserve(s, ub, ua);
    e->slot[10] = ms_stamp_reserve(s, ub, bp);
    e->slot[11] = ms_stamp_reserve(s, ub, bm);
    e->slot[12] = ms_stamp_reserve(s, ub, ub);
    return 0;
}

void el_twoport_load(const ms_elem *e, ms_stamp *s, const double complex abcd[4])
{
    ms_stamp_add(s, e->slot[0], 1);
    ms_stamp_add(s, e->slot[1], -1);
    ms_stamp_add(s, e->slot[2], -1);
    ms_stamp_add(s, e->slot[3], 1);
    ms_stamp_add(s, e->slot[4], 1);
    ms_stamp_add(s, e->slot[5], -1);
    ms_stamp_add(s, e->slot[6], -abcd[0]);
    ms_stamp_add(s, e->slot[7], abcd[0]);
    ms_stamp_add(s, e->slot[8], -abcd[1]);
    ms_stamp_add(s, e->slot[9], 1);
    ms_stamp_add(s, e->slot[10], -abcd[2]);
    ms_stamp_add(s, e->slot[11], abcd[2]);
    ms_stamp_add(s, e->slot[12], -abcd[3]);
}

void el_twoport_dload(const ms_elem *e, ms_stamp *s, const double complex dabcd[4])
{
    ms_stamp_add(s, e->slot[6], -dabcd[0]);
    ms_stamp_add(s, e->slot[7], dabcd[0]);
    ms_stamp_add(s, e->slot[8], -dabcd[1]);
    ms_stamp_add(s, e->slot[10], -dabcd[2]);
    ms_stamp_add(s, e->slot[11], dabcd[2]);
    ms_stamp_add(s, e->slot[12], -dabcd[3]);
}

const ms_equantity el_twoport_quantities[] = {
    {MS_EQ_I, "m^3/s", "the volume velocity into its throat (terminal 1)"},
    {MS_EQ_Q, NULL, "the volume velocity out of its mouth"},
    {MS_EQ_NONE, NULL, NULL},
};

int el_twoport_probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q == MS_EQ_I) *out = s->x[e->br[0]];
    else if (q == MS_EQ_Q) *out = s->x[e->br[1]];
    else return -1;
    return 0;
}

int el_valid_crossmode(const ms_elem *e, const char *what, double r, ms_validity *out, int n)
{
    out[n] = (ms_validity){0, 1.8412 * e->med->c / (2 * M_PI * r), ""};
    snprintf(out[n].what, sizeof out[n].what, "%s needs plane waves, below the first cross mode of a section of "
             "radius %g m", what, r);
    return n + 1;
}

int el_valid_wallloss(const ms_elem *e, double r, ms_validity *out, int n)
{
    out[n] = (ms_validity){100 * e->med->nu / (M_PI * r * r), INFINITY, ""};
    snprintf(out[n].what, sizeof out[n].what, "the wide-duct wall losses need the viscous boundary layer sqrt(2 nu/w) "
             "below a tenth of the radius (%g m)", r);
    return n + 1;
}
