#include "enclosure.h"
#include <complex.h>
#include <math.h>
#include "../elements/box.h"
#include "../elements/driver.h"
#include "../elements/horn.h"
#include "../elements/passive.h"

typedef struct encl {
    const ms_values *v;
    const ms_elem *all;
    int n;
    el_ts t;
    int node[2];                 /* the driver's front and rear nodes */
    int ch[2];                   /* whether each is a chamber */
    el_chamber c[2];
} encl;

static void row(FILE *f, const ms_elem *d, const char *name, double v, const char *unit, int digits)
{
    fprintf(f, "%s,%s,%.*e,%s\n", d->name, name, digits - 1, v, unit);
}

static int on(const ms_elem *o, int node) { return o->node[0] == node || o->node[1] == node; }
static int other(const ms_elem *o, int node) { return o->node[0] == node ? o->node[1] : o->node[0]; }

/* The admittance of chamber s to the outside (y), its radiating part
 * (yout: the flows that leave the box) and the admittance to the other
 * chamber (yx), at w. */
static void chamber_y(const encl *b, int s, double w, double complex *y, double complex *yout, double complex *yx)
{
    int node = b->node[s], far = b->ch[1 - s] ? b->node[1 - s] : -1;
    *y = *yout = *yx = 0;
    for (int i = 0; i < b->n; i++) {
        const ms_elem *o = &b->all[i];
        if (o->nnode != 2 || !on(o, node)) continue;
        double complex z;
        if (o->type == &el_cavity) {
            double rab, ral;
            if (el_cavity_losses(o, b->v, NULL, &rab, &ral)) rab = ral = 0;
            double cab = el_cavity_volume(o) / (b->v->med.rho * b->v->med.c * b->v->med.c);
            *y += 1 / (rab + 1 / (I * w * cab));
            if (ral > 0) { *y += 1 / ral; *yout += 1 / ral; }
            continue;
        } else if (o->type == &el_port) {
            double rap;
            if (el_port_loss(o, b->v, NULL, &rap) || rap < 0) rap = 0;
            z = rap + I * w * el_port_mass(o);
        } else if (o->type == &el_passive) {
            el_pr pr;
            el_passive_values(o, &pr);
            z = (pr.rms + I * w * pr.mms + 1 / (I * w * pr.cms)) / (pr.sd * pr.sd);
        } else
            continue;
        if (other(o, node) == far) *yx += 1 / z;
        else { *y += 1 / z; *yout += 1 / z; }
    }
}

/* G(jw), p_g = 1 (see enclosure.h) */
static double complex response(const encl *b, double w)
{
    const el_ts *t = &b->t;
    double sd2 = t->sd * t->sd, mas = t->mms / sd2;
    double complex yd = 1 / ((t->rms + t->bl * t->bl / t->re) / sd2 + I * w * mas + 1 / (I * w * t->cms * sd2));
    double complex y[2] = {0, 0}, yo[2] = {0, 0}, yx = 0, dummy, p[2] = {0, 0};
    for (int s = 0; s < 2; s++)
        if (b->ch[s]) chamber_y(b, s, w, &y[s], &yo[s], s ? &dummy : &yx);
    /* front: (yd + yF + yx) pF - (yd + yx) pR = yd;  rear: -(yd + yx) pF + (yd + yR + yx) pR = -yd */
    double complex a11 = yd + y[0] + yx, a12 = -(yd + yx), a22 = yd + y[1] + yx;
    if (b->ch[0] && b->ch[1]) {
        double complex det = a11 * a22 - a12 * a12;
        p[0] = (yd * a22 - a12 * -yd) / det;
        p[1] = (a11 * -yd - a12 * yd) / det;
    } else if (b->ch[0]) p[0] = yd / (yd + y[0]);
    else if (b->ch[1]) p[1] = -yd / (yd + y[1]);
    double complex ud = yd * (1 - p[0] + p[1]);
    double complex u0 = (b->ch[0] ? 0 : ud) - (b->ch[1] ? 0 : ud) + yo[0] * p[0] + yo[1] * p[1];
    return I * w * mas * u0;
}

static double g2(const encl *b, double f) { double complex g = response(b, 2 * M_PI * f); return creal(g * conj(g)); }

/* The frequency between f1 and f2 where |G|^2 crosses level (bisection in log f). */
static double crossing(const encl *b, double f1, double f2, double level)
{
    int up = g2(b, f1) < level;
    for (int i = 0; i < 100; i++) {
        double fm = sqrt(f1 * f2);
        if ((g2(b, fm) < level) == up) f1 = fm;
        else f2 = fm;
    }
    return sqrt(f1 * f2);
}

enum { NGRID = 4000 };

static double grid(const encl *b, int k) { return b->t.fs / 100 * pow(1e4, (double)k / (NGRID - 1)); }

/* The -3 dB frequency of a high-pass box: where |G| first reaches 1/sqrt(2) from below. */
static double f3_of(const encl *b)
{
    for (int k = 1; k < NGRID; k++)
        if (g2(b, grid(b, k)) >= 0.5) return crossing(b, grid(b, k - 1), grid(b, k), 0.5);
    return NAN;
}

/* The tuning of chamber s by its vents (those to the outside, else those to the other chamber). */
static double chamber_f(const encl *b, int s)
{
    int node = b->node[s], far = b->ch[1 - s] ? b->node[1 - s] : -1;
    double iout = 0, iin = 0;
    for (int i = 0; i < b->n; i++) {
        const ms_elem *o = &b->all[i];
        if (o->nnode != 2 || !on(o, node)) continue;
        double m = 0;
        if (o->type == &el_port) m = el_port_mass(o);
        else if (o->type == &el_passive) {
            el_pr pr;
            el_passive_values(o, &pr);
            m = pr.mms / (pr.sd * pr.sd);
        } else
            continue;
        if (other(o, node) == far) iin += 1 / m;
        else iout += 1 / m;
    }
    double inv = iout > 0 ? iout : iin;
    if (inv > 0) return 1 / (2 * M_PI * sqrt(b->c[s].cab / inv));
    return b->t.fs * sqrt(1 + b->t.vas / b->c[s].vb);   /* sealed: the closed-box resonance */
}

static int sealed(const encl *b, int s) { return !b->c[s].nport && !b->c[s].npr; }

static void bandpass(FILE *f, const encl *b, const ms_elem *d, int dg)
{
    int order = sealed(b, 0) || sealed(b, 1) ? 4 : 6;
    row(f, d, "box_order", order, "", dg);
    row(f, d, "box_vf", b->c[0].vb, "m^3", dg);
    row(f, d, "box_vr", b->c[1].vb, "m^3", dg);
    row(f, d, "box_ff", chamber_f(b, 0), "Hz", dg);
    row(f, d, "box_fr", chamber_f(b, 1), "Hz", dg);
    for (int s = 0; s < 2 && order == 4; s++)
        if (sealed(b, s)) row(f, d, "box_qtc", b->t.qts * sqrt(1 + b->t.vas / b->c[s].vb), "", dg);
    int kmax = 0;
    double gmax = 0;
    for (int k = 0; k < NGRID; k++) {
        double g = g2(b, grid(b, k));
        if (g > gmax) { gmax = g; kmax = k; }
    }
    /* the peak between the grid's neighbours (ternary search) */
    double lo = grid(b, kmax > 0 ? kmax - 1 : 0), hi = grid(b, kmax < NGRID - 1 ? kmax + 1 : kmax);
    for (int i = 0; i < 200; i++) {
        double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (g2(b, m1) < g2(b, m2)) lo = m1;
        else hi = m2;
    }
    gmax = fmax(gmax, g2(b, 0.5 * (lo + hi)));
    double fl = NAN, fh = NAN;
    for (int k = kmax; k > 0 && isnan(fl); k--)
        if (g2(b, grid(b, k - 1)) < gmax / 2) fl = crossing(b, grid(b, k - 1), grid(b, k), gmax / 2);
    for (int k = kmax; k < NGRID - 1 && isnan(fh); k++)
        if (g2(b, grid(b, k + 1)) < gmax / 2) fh = crossing(b, grid(b, k), grid(b, k + 1), gmax / 2);
    if (!isnan(fl)) row(f, d, "box_fl", fl, "Hz", dg);
    if (!isnan(fh)) row(f, d, "box_fh", fh, "Hz", dg);
    if (!isnan(fl) && !isnan(fh)) row(f, d, "box_f0", sqrt(fl * fh), "Hz", dg);
    row(f, d, "box_gain", 10 * log10(gmax), "dB", dg);
}

static void direct(FILE *f, const encl *b, int s, const ms_elem *d, int dg)
{
    const el_chamber *c = &b->c[s];
    const el_ts *t = &b->t;
    double alpha = t->vas / c->vb;
    row(f, d, "box_vb", c->vb, "m^3", dg);
    row(f, d, "box_alpha", alpha, "", dg);
    if (!c->nport && !c->npr) {
        /* Small's closed box: fc = fs sqrt(1 + alpha), Qtc = Qts sqrt(1 + alpha) */
        row(f, d, "box_fc", t->fs * sqrt(1 + alpha), "Hz", dg);
        row(f, d, "box_qtc", t->qts * sqrt(1 + alpha), "", dg);
    } else {
        double fb = chamber_f(b, s);
        row(f, d, "box_fb", fb, "Hz", dg);
        row(f, d, "box_h", fb / t->fs, "", dg);
        if (c->npr && !c->nport) {
            /* Small's passive-radiator box: the radiator's own resonance (the response's zero) and Cap/Cab */
            row(f, d, "box_fp", 1 / (2 * M_PI * sqrt(el_chamber_mass(c) * c->cpr)), "Hz", dg);
            row(f, d, "box_delta", c->cpr / c->cab, "", dg);
        }
    }
    double f3 = f3_of(b);
    if (!isnan(f3)) row(f, d, "box_f3", f3, "Hz", dg);
}

/* A chain of YHORN and YWAVEGUIDE segments from node n (t+ on n, then m+ on to the next). */
static int chain(const encl *b, int n, el_horninfo *first, double *len, double *s2)
{
    int found = 0;
    *len = 0;
    for (int step = 0; step < b->n; step++) {
        int next = -1;
        for (int i = 0; i < b->n && next < 0; i++) {
            el_horninfo h;
            if (b->all[i].node[0] == n && el_horn_info(&b->all[i], &h)) {
                if (!found) *first = h;
                found = 1;
                *len += h.l;
                *s2 = h.s2;
                next = b->all[i].node[2];
            }
        }
        if (next <= 0) break;
        n = next;
    }
    return found;
}

static void horn(FILE *f, const encl *b, int s, const el_horninfo *h, double len, double s2, const ms_elem *d, int dg)
{
    const el_ts *t = &b->t;
    double c = b->v->med.c, rc = b->v->med.rho * c;
    row(f, d, "box_horn_s1", h->s1, "m^2", dg);
    row(f, d, "box_horn_s2", s2, "m^2", dg);
    row(f, d, "box_horn_l", len, "m", dg);
    row(f, d, "box_horn_fc", h->fc, "Hz", dg);
    row(f, d, "box_horn_fmouth", c / (2 * M_PI * sqrt(s2 / M_PI)), "Hz", dg);
    row(f, d, "box_horn_fq", c / (4 * len), "Hz", dg);
    if (b->ch[s]) {
        row(f, d, "box_horn_vtc", b->c[s].vb, "m^3", dg);
        row(f, d, "box_horn_fhc", h->s1 * c / (2 * M_PI * b->c[s].vb), "Hz", dg);
    }
    if (b->ch[1 - s]) row(f, d, "box_horn_vrc", b->c[1 - s].vb, "m^3", dg);
    /* Keele: the throat whose resistance rho c/S1 equals the electrical damping Bl^2/(Re Sd^2) */
    row(f, d, "box_horn_st", 2 * M_PI * t->fs * t->qes * t->vas / c, "m^2", dg);
    row(f, d, "box_horn_flo", t->fs * t->qts / 2, "Hz", dg);
    row(f, d, "box_horn_fhi", 2 * t->fs / t->qts, "Hz", dg);
    double sd2 = t->sd * t->sd, re_ = t->bl * t->bl / (t->re * sd2), rt = rc / h->s1;
    double rtot = re_ + t->rms / sd2 + rt;
    row(f, d, "box_horn_eta", re_ * rt / (rtot * rtot), "", dg);
}

void ms_enclosure_report(FILE *f, const ms_values *v, const ms_elem *drv, int dg)
{
    encl b = {v, v->el, v->d->elems.n};
    el_driver_ts(drv, &b.t);
    for (int s = 0; s < 2; s++) {
        b.node[s] = drv->node[2 + s];
        b.ch[s] = el_chamber_of(v, b.node[s], &b.c[s]);
    }
    for (int s = 0; s < 2; s++) {
        el_horninfo h = {0};
        double len = 0, s2 = 0;
        if (b.node[s] && chain(&b, b.node[s], &h, &len, &s2)) {
            horn(f, &b, s, &h, len, s2, drv, dg);
            return;
        }
    }
    if (b.ch[0] && b.ch[1]) bandpass(f, &b, drv, dg);
    else if (b.ch[1]) direct(f, &b, 1, drv, dg);   /* the rear first: the usual box */
    else if (b.ch[0]) direct(f, &b, 0, drv, dg);
}
