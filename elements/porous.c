#include "porous.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static const double GAMMA = 1.4, PRANDTL = 0.71;

int el_fill_model(const char *word, int def)
{
    if (!word) return def;
    if (!strcmp(word, "miki")) return EL_FILL_MIKI;
    if (!strcmp(word, "db")) return EL_FILL_DB;
    if (!strcmp(word, "jca")) return EL_FILL_JCA;
    return -1;
}

void el_fill_defaults(el_fill *f, const ms_medium *m)
{
    if (!(f->phi > 0)) f->phi = 0.99;
    if (!(f->tort > 0)) f->tort = 1;
    if (!(f->lam > 0)) f->lam = sqrt(8 * m->eta * f->tort / (f->sigma * f->phi));
    if (!(f->lamt > 0)) f->lamt = 2 * f->lam;
}

double complex el_fill_bulk(const el_fill *f, const ms_medium *m, double w)
{
    double a = PRANDTL * f->lamt * f->lamt * w / m->nu;   /* Pr L'^2 w / nu */
    double complex g = 1 - I * 8 / a * csqrt(1 + I * a / 16);
    return m->rho * m->c * m->c / f->phi / (GAMMA - (GAMMA - 1) / g);
}

static double complex jca_density(const el_fill *f, const ms_medium *m, double w)
{
    double r = m->rho, s = f->sigma, p = f->phi, t = f->tort, L = f->lam;
    double complex root = csqrt(1 + I * 4 * t * t * m->eta * r * w / (s * s * L * L * p * p));
    return t * r / p * (1 + s * p / (I * w * r * t) * root);
}

void el_fill_wave(const el_fill *f, const ms_medium *m, double w, double complex *zc, double complex *k)
{
    double rc = m->rho * m->c, k0 = w / m->c, fr = w / (2 * M_PI);
    if (f->model == EL_FILL_JCA) {
        double complex rho = jca_density(f, m, w), K = el_fill_bulk(f, m, w);
        *zc = csqrt(rho * K);
        *k = w * csqrt(rho / K);
        return;
    }
    if (f->model == EL_FILL_DB) {
        double X = m->rho * fr / f->sigma;
        *zc = rc * (1 + 0.0571 * pow(X, -0.754) - I * 0.087 * pow(X, -0.732));
        *k = k0 * (1 + 0.0978 * pow(X, -0.700) - I * 0.189 * pow(X, -0.595));
        return;
    }
    double X = fr / f->sigma;
    *zc = rc * (1 + 0.0699 * pow(X, -0.632) - I * 0.107 * pow(X, -0.632));
    *k = k0 * (1 + 0.109 * pow(X, -0.618) - I * 0.160 * pow(X, -0.618));
}

int el_fill_validity(const el_fill *f, const ms_medium *m, ms_validity *out)
{
    if (f->model == EL_FILL_DB) {
        *out = (ms_validity){0.01 * f->sigma / m->rho, f->sigma / m->rho, ""};
        snprintf(out->what, sizeof out->what, "the Delany-Bazley fill (fill=%g) is a fit to 0.01 < rho f/sigma < 1",
                 f->sigma);
        return 1;
    }
    if (f->model == EL_FILL_MIKI) {
        *out = (ms_validity){1e-3 * f->sigma, f->sigma, ""};
        snprintf(out->what, sizeof out->what, "Miki's fill model (fill=%g) is a fit to f/sigma < 1, passive down to "
                 "f/sigma = 0.001", f->sigma);
        return 1;
    }
    return 0;
}

int el_fill_of(const ms_elem *e, int sig, int mdl, int phi, int tort, int lam, int lamt, int def, el_fill *f)
{
    if (!e->given[sig]) return 0;
    *f = (el_fill){el_fill_model(mdl >= 0 ? ms_sval(e, mdl) : NULL, def), e->p[sig], 0, 0, 0, 0};
    if (phi >= 0 && e->given[phi]) f->phi = e->p[phi];
    if (tort >= 0 && e->given[tort]) f->tort = e->p[tort];
    if (lam >= 0 && e->given[lam]) f->lam = e->p[lam];
    if (lamt >= 0 && e->given[lamt]) f->lamt = e->p[lamt];
    el_fill_defaults(f, e->med);
    return 1;
}

int el_fill_check(const ms_elem *e, ms_diag *dg, int sig, int mdl, int phi, int tort, int lam, int lamt)
{
    int n = 0;
    const int ids[] = {mdl, phi, tort, lam, lamt};
    const char *names[] = {"fillmodel", "phi", "tort", "lambda", "lambdat"};
    for (int i = 0; i < 5; i++)
        if (ids[i] >= 0 && e->given[ids[i]] && !e->given[sig]) {
            ms_error(dg, ms_ploc(e, ids[i]), "%s '%s': %s= describes a fill, but the card has no fill=", e->type->name,
                     e->name, names[i]);
            n++;
        }
    if (mdl >= 0 && e->given[mdl] && el_fill_model(ms_sval(e, mdl), 0) < 0) {
        ms_error(dg, ms_ploc(e, mdl), "%s '%s': unknown fill model '%s' (miki, db or jca)", e->type->name, e->name,
                 ms_sval(e, mdl));
        n++;
    }
    if (phi >= 0 && e->given[phi] && e->p[phi] > 1) {
        ms_error(dg, ms_ploc(e, phi), "%s '%s': the porosity phi=%g is a fraction, at most 1", e->type->name, e->name,
                 e->p[phi]);
        n++;
    }
    if (tort >= 0 && e->given[tort] && e->p[tort] < 1) {
        ms_error(dg, ms_ploc(e, tort), "%s '%s': the tortuosity tort=%g is at least 1", e->type->name, e->name,
                 e->p[tort]);
        n++;
    }
    int jca = e->given[sig] && mdl >= 0 && el_fill_model(ms_sval(e, mdl), -1) == EL_FILL_JCA;
    const int only[] = {phi, tort, lam, lamt};
    for (int i = 0; i < 4 && e->given[sig] && !jca && mdl >= 0; i++)
        if (only[i] >= 0 && e->given[only[i]]) {
            ms_error(dg, ms_ploc(e, only[i]), "%s '%s': %s= belongs to fillmodel=jca", e->type->name, e->name,
                     names[i + 1]);
            n++;
        }
    return n;
}
