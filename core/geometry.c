#include "geometry.h"
#include <math.h>
#include <string.h>

#define TOLD 2

static double size(const ms_elem *e, int what)
{
    ms_sol none = {NULL, NULL, 0, 0};   /* a probe of values only */
    double complex v = 0;
    return e->type->probe && !e->type->probe(e, &none, what, &v) ? creal(v) : -1;
}

/* its lumped reading: 1 box (compliance), 2 duct (mass), 3 driver (both), 0 none */
static int role(const ms_elem *e, ms_lumped *l)
{
    memset(l, 0, sizeof *l);
    if (!e->type->lumped || e->type->lumped(e, l)) return 0;
    return (l->compl > 0) | (l->mass > 0) << 1;
}

/* The boxes on node n: their volume, and the first of them. */
static double boxes(const ms_values *v, int n, int *first)
{
    double vol = 0;
    int non;
    const int *on = ms_design_node_elems(v->d, n, &non);
    *first = -1;
    for (int k = 0; k < non; k++) {
        int i = on[k];
        ms_lumped l;
        if (role(&v->el[i], &l) != 1) continue;
        double x = size(&v->el[i], MS_EQ_VOLUME);
        if (x > 0) { vol += x; if (*first < 0) *first = i; }
    }
    return vol;
}

static int once(unsigned char *told, int i, const ms_diag *dg)
{
    if (told && (told[i] & TOLD)) return 0;
    if (told && !dg->quiet) told[i] |= TOLD;
    return 1;
}

/* A radiator on node n of element e (a cone's or a duct's end), of another size. */
static void loads(const ms_values *v, int ei, int n, double area, const char *what, ms_diag *dg, unsigned char *told)
{
    const ms_elem *e = &v->el[ei];
    int non;
    const int *on = ms_design_node_elems(v->d, n, &non);
    for (int k = 0; k < non; k++) {
        int j = on[k];
        const ms_elem *r = &v->el[j];
        ms_lumped l;
        double ra = size(r, MS_EQ_A), rs = size(r, MS_EQ_AREA);
        if (j == ei || role(r, &l) || !(ra > 0) || !(rs > 0)) continue;
        if (rs <= MS_AREA_RATIO * area && area <= MS_AREA_RATIO * rs) continue;
        if (!once(told, j, dg)) continue;
        ms_warning(dg, &r->loc, "%s '%s' (a = %.4g m, %.4g cm^2) loads %s of %s '%s' (%.4g cm^2): a radiation load is "
                   "a piston of the area it loads (a = %.4g m)", r->type->name, r->name, ra, rs * 1e4, what,
                   e->type->name, e->name, area * 1e4, sqrt(area / M_PI));
    }
}

void ms_check_geometry(const ms_values *v, ms_diag *dg, unsigned char *told)
{
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        ms_lumped l;
        int kind = role(e, &l);
        if (kind == 2) {   /* a duct: its air against the box it vents, its length against the box's size */
            double len = size(e, MS_EQ_LENGTH), vol = size(e, MS_EQ_VOLUME), area = size(e, MS_EQ_AREA);
            int ends[2] = {l.a, l.b};
            for (int k = 0; k < 2 && vol > 0; k++) {
                int box;
                double vb = boxes(v, ends[k], &box);
                if (!(vb > 0)) continue;
                double dmax = MS_BOX_EDGES * cbrt(vb);
                if ((vol > MS_PORT_SHARE * vb || len > dmax) && once(told, i, dg)) {
                    const ms_elem *b = &v->el[box];
                    char why[160];
                    int share = vol > MS_PORT_SHARE * vb, longer = len > dmax;
                    snprintf(why, sizeof why, "%s%.3g %% of the box's volume%s", share ? "its air is " : "it holds ",
                             100 * vol / vb, !longer ? "" : share ? ", and it is longer than the box's edges"
                                                                  : ", but it is longer than the box's edges");
                    ms_warning(dg, &e->loc, "%s '%s' (%.4g m long, %.4g L of air) does not fit the %.4g L of %s '%s' "
                               "it vents: %s", e->type->name, e->name, len, vol * 1e3, vb * 1e3, b->type->name, b->name,
                               why);
                    if (len > dmax)
                        ms_note(dg, &e->loc, "a box of %.4g L of the usual 1 : 1.6 : 2.6 proportions has %.3g m of edges "
                                "along three walls, the longest duct that folds inside it", vb * 1e3, dmax);
                }
            }
            /* a radiator at a duct's mouth (a perforated sheet or a slit radiates from the face around them) */
            for (int k = 0; k < 2 && area > 0 && len > 0; k++) loads(v, i, ends[k], area, "the mouth", dg, told);
        } else if (kind == 3) {   /* a driver: the box behind it against the air its cone displaces */
            double xv = size(e, MS_EQ_XVOL), area = size(e, MS_EQ_AREA);
            int ends[2] = {l.a, l.b};
            for (int k = 0; k < 2; k++) {
                int box;
                double vb = boxes(v, ends[k], &box);
                if (xv > 0 && vb > 0 && vb < xv && once(told, box, dg)) {
                    const ms_elem *b = &v->el[box];
                    ms_warning(dg, &b->loc, "%s '%s' (%.4g cm^3) is smaller than the %.4g cm^3 the cone of %s '%s' "
                               "displaces at xmax (Sd xmax): the box cannot hold that excursion", b->type->name,
                               b->name, vb * 1e6, xv * 1e6, e->type->name, e->name);
                }
                if (area > 0) loads(v, i, ends[k], area, k ? "the rear" : "the front", dg, told);
            }
        }
    }
}
