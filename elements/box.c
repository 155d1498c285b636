#include "box.h"
#include <math.h>
#include <string.h>
#include "driver.h"
#include "passive.h"
#include "../core/design.h"

int el_chamber_of(const ms_values *v, int node, el_chamber *c)
{
    *c = (el_chamber){.node = node};
    if (!node) return 0;
    double iport = 0, ipr = 0;
    int n;
    const int *at = ms_design_node_elems(v->d, node, &n);
    for (int i = 0; i < n; i++) {
        const ms_elem *o = &v->el[at[i]];
        if (o->type == &el_cavity) {
            c->vb += el_cavity_volume(o);
            c->ncav++;
        } else if (o->type == &el_port) {
            iport += 1 / el_port_mass(o);
            c->nport++;
        } else if (o->type == &el_passive) {
            el_pr pr;
            el_passive_values(o, &pr);
            ipr += pr.sd * pr.sd / pr.mms;   /* Small's Mmp: the free-air load included, as Mms */
            c->cpr += pr.cms * pr.sd * pr.sd;
            c->npr++;
        }
    }
    if (!c->ncav) return 0;
    const ms_medium *m = v->el[0].med;
    c->cab = c->vb / (m->rho * m->c * m->c);
    c->map = c->nport ? 1 / iport : 0;
    c->mpr = c->npr ? 1 / ipr : 0;
    return 1;
}

double el_chamber_mass(const el_chamber *c)
{
    double inv = (c->nport ? 1 / c->map : 0) + (c->npr ? 1 / c->mpr : 0);
    return inv > 0 ? 1 / inv : 0;
}

double el_chamber_tuning(const ms_values *v, const el_chamber *c)
{
    double m = el_chamber_mass(c);
    if (m > 0) return 1 / sqrt(m * c->cab);
    int n;
    const int *at = ms_design_node_elems(v->d, c->node, &n);
    for (int i = 0; i < n; i++) {
        const ms_elem *o = &v->el[at[i]];
        if (o->type != &el_driver || (o->node[2] != c->node && o->node[3] != c->node)) continue;
        el_ts t;
        el_driver_ts(o, &t);
        return 2 * M_PI * t.fs * sqrt(1 + t.vas / c->vb);
    }
    return 0;
}

double el_airload_back(const ms_elem *e, const ms_prep *pp, const int nodes[2], const char *const names[2],
                       double m1, const el_airload_text *txt, const ms_loc *at)
{
    double add = 0;
    for (int s = 0; s < 2; s++) {
        int node = nodes[s], cav = 0, rad = 0;
        if (!node) {
            ms_warning(pp->d, at, "%s '%s': %s a free-air load of 8 rho a^3/3 = %.4g kg on each side, but its %s side "
                       "is node 0, which has none, so it moves %.4g kg less than %s: load that side with a YRADIATOR, "
                       "or %s", e->type->name, e->name, txt->form, m1, names[s], m1, txt->mass, txt->remedy);
            continue;
        }
        int n;
        const int *at = ms_prep_node_elems(pp, node, &n);
        for (int i = 0; i < n; i++) {
            const ms_elem *o = &pp->v->el[at[i]];
            if (o == e || (o->type != &el_cavity && o->type != &el_radiator)) continue;
            cav |= o->type == &el_cavity;
            rad |= o->type == &el_radiator;
        }
        if (cav && !rad) add += m1;
    }
    return add;
}

double el_box_wq(const ms_elem *e, const ms_values *v, int fb_id, ms_diag *dg, const char *what)
{
    if (e->given[fb_id]) return 2 * M_PI * e->p[fb_id];
    el_chamber c;
    int box = 0;
    for (int s = 0; s < 2; s++)
        if (el_chamber_of(v, e->node[s], &c)) {
            double w = el_chamber_tuning(v, &c);
            if (w > 0) return w;
            box = 1;
        }
    const char *verb = strchr(what, ' ') ? "hold" : "holds";
    if (dg && box)
        ms_error(dg, &e->loc, "%s '%s': %s %s at the box's tuning, and nothing tunes the box (no YPORT, YPASSIVE or "
                 "YDRIVER on its node): give fb=", e->type->name, e->name, what, verb);
    else if (dg)
        ms_error(dg, &e->loc, "%s '%s': %s %s at the tuning of the box it belongs to, and no YCAVITY is on its nodes: "
                 "give fb=", e->type->name, e->name, what, verb);
    return 0;
}
