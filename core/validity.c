#include "validity.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

static int lumped(const ms_elem *e, ms_lumped *l)
{
    memset(l, 0, sizeof *l);
    return e->type->lumped && !e->type->lumped(e, l);
}

/* The compliance on node n to ground of the cavities there (m^5/N), and the
 * largest of them. */
static double node_compliance(const ms_values *v, int n, int *largest)
{
    double c = 0, big = 0;
    int non;
    const int *on = ms_design_node_elems(v->d, n, &non);   /* its terminals a and b are among its nodes */
    for (int k = 0; k < non; k++) {
        int i = on[k];
        ms_lumped l;
        if (!lumped(&v->el[i], &l) || l.mass > 0 || !(l.compl > 0)) continue;
        if ((l.a == n && l.b == 0) || (l.b == n && l.a == 0)) {
            c += l.compl;
            if (l.compl > big) big = l.compl, *largest = i;
        }
    }
    return c;
}

/* An element with a mass: its resonance with its own compliance and the
 * compliances of its nodes, in series. */
static double mass_frequency(const ms_values *v, const ms_lumped *l, int *partner)
{
    double inv = l->compl > 0 ? 1 / l->compl : 0;
    int ends[2] = {l->a, l->b};
    for (int k = 0; k < 2; k++) {
        int who = -1;
        double c = node_compliance(v, ends[k], &who);
        if (c > 0) { inv += 1 / c; if (*partner < 0) *partner = who; }
    }
    return inv > 0 ? 1 / (2 * M_PI * sqrt(l->mass / inv)) : 0;
}

double ms_working_frequency(const ms_values *v, int i, int *partner)
{
    ms_lumped l;
    *partner = -1;
    if (!lumped(&v->el[i], &l)) return 0;
    if (l.mass > 0) return mass_frequency(v, &l, partner);
    /* a compliance: the highest resonance of the masses on its nodes */
    double best = 0;
    for (int j = 0; j < v->d->elems.n; j++) {
        ms_lumped m;
        if (j == i || !lumped(&v->el[j], &m) || !(m.mass > 0)) continue;
        int on = (m.a && (m.a == l.a || m.a == l.b)) || (m.b && (m.b == l.a || m.b == l.b));
        int who = -1;
        double f = on ? mass_frequency(v, &m, &who) : 0;
        if (f > best) best = f, *partner = j;
    }
    return best;
}

static void range(const ms_validity *c, char *buf, size_t cap)
{
    if (c->flo > 0 && isfinite(c->fhi)) snprintf(buf, cap, "from %.4g to %.4g Hz", c->flo, c->fhi);
    else if (c->flo > 0) snprintf(buf, cap, "above %.4g Hz", c->flo);
    else snprintf(buf, cap, "below %.4g Hz", c->fhi);
}

void ms_check_validity(const ms_values *v, ms_diag *dg, unsigned char *told)
{
    const ms_design *dsn = v->d;
    if (dsn->validity == 2) return;
    double fmin = INFINITY, fmax = -INFINITY;
    for (int k = 0; k < v->sweep.n; k++) {
        if (v->sweep.f[k] < fmin) fmin = v->sweep.f[k];
        if (v->sweep.f[k] > fmax) fmax = v->sweep.f[k];
    }
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        if (!e->type->validity || (told && (told[i] & 1))) continue;
        ms_validity c[e->type->nvalid + 8];   /* room for a type that writes more than it declares */
        int n = e->type->validity(e, c);
        if (n > e->type->nvalid) {
            ms_error(dg, &e->loc, "internal error: %s '%s' gives more validity ranges than the %d its type declares",
                     e->type->name, e->name, e->type->nvalid);
            continue;
        }
        int partner = -1;
        double fw = ms_working_frequency(v, i, &partner);
        char note[1024] = "";
        int said = 0;
        for (int j = 0; j < n; j++) {
            if (fmin >= c[j].flo && fmax <= c[j].fhi) continue;
            char r[64] = "";
            const ms_elem *o = partner >= 0 ? &v->el[partner] : NULL;
            char with[160] = "";
            if (!ms_diag_silent(dg)) {   /* a quiet evaluation counts the warnings and formats nothing */
                range(&c[j], r, sizeof r);
                if (o) snprintf(with, sizeof with, ", its resonance with %s '%s'", o->type->name, o->name);
            }
            if (fw > 0 && c[j].fres > 0 && c[j].fres < MS_RES_FACTOR * fw && c[j].fres >= fmin && c[j].fres <= fmax) {
                /* a resonance the model leaves out, where the element still radiates */
                (dsn->validity ? ms_note : ms_warning)(dg, &e->loc, "%s '%s': %s, and it lies under %d times its working "
                                                     "frequency, %.4g Hz%s, where it is heard; %s, which holds %s",
                                                     e->type->name, e->name, c[j].why, MS_RES_FACTOR, fw, with,
                                                     c[j].what, r);
                said = 1;
                continue;
            }
            /* the sweep reaches between the working frequency and the range it lies outside */
            if (fw > 0 && ((fw < c[j].flo && fmax >= fw && fmin <= c[j].flo) ||
                           (fw > c[j].fhi && fmin <= fw && fmax >= c[j].fhi))) {
                /* where the element works, its model does not hold: likely wrong numbers */
                (dsn->validity ? ms_note : ms_warning)(dg, &e->loc, "%s '%s': %s, which holds %s, but it works at %.4g "
                                                     "Hz%s: %s", e->type->name, e->name, c[j].what, r, fw, with,
                                                     c[j].why[0] ? c[j].why : "the model is wrong where it matters");
                said = 1;
                continue;
            }
            size_t k = strlen(note);
            if (!ms_diag_silent(dg)) snprintf(note + k, sizeof note - k, "%s%s, which holds %s", k ? "; " : "", c[j].what, r);
        }
        if (note[0]) {
            ms_note(dg, &e->loc, "%s '%s': the sweep (%.4g to %.4g Hz) goes where its model stops holding: %s", e->type->name,
                    e->name, fmin, fmax, note);
            said = 1;
        }
        if (said && told && !dg->quiet) told[i] |= 1;
    }
}
