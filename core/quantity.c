#include "quantity.h"
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_integration.h>
#include "../util/memo.h"
#include "../util/minphase.h"
#include "../util/sivalue.h"
#include "../util/strdist.h"
#include "../util/units.h"
#include "../util/xalloc.h"

/* A quantity kind: its name, which part of the complex value it prints,
 * its columns, how its arguments bind and its complex value at a point. */
typedef struct ms_quantity {
    const char *name;                     /* "vdb" */
    int part;                             /* MS_PART_* */
    int ncols;                            /* 2 for complex v()/i() */
    int (*bind)(ms_design *, ms_print *, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *);
    double complex (*value)(const ms_print *, const ms_sol *);
    int real;                             /* a real value with no phase: not for gd() */
    const char *unit;                     /* of the printed column (SI) */
} ms_quantity;

static const ms_elem *inst(const ms_sol *s, int i) { return &s->v->el[i]; }

/* "no element 'x' in the circuit", with the nearest element name; silent
 * for an element whose own card was rejected. */
static void no_elem(const ms_design *c, const char *name, const ms_loc *loc, ms_diag *dg)
{
    if (ms_design_failed_elem(c, name)) return;
    const char **names = ms_xmalloc(((size_t)c->elems.n + 1) * sizeof *names);
    for (int i = 0; i < c->elems.n; i++) names[i] = ms_design_elem(c, i)->e.name;
    const char *near = strlen(name) >= 2 ? ms_nearest(name, names, c->elems.n) : NULL;
    if (near) ms_error(dg, loc, "no element '%s' in the circuit: did you mean '%s'?", name, near);
    else ms_error(dg, loc, "no element '%s' in the circuit", name);
    ms_free(names);
}

static int bind_v(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    if (nargs < 1 || nargs > 2) {
        ms_error(dg, &p->loc, "'%s' takes one or two nodes", p->col);
        return -1;
    }
    int n[2] = {0, 0};
    for (int i = 0; i < nargs; i++) {
        n[i] = ms_design_find_node(c, args[i]);
        if (n[i] < 0) {
            const char *near = strlen(args[i]) >= 2 ? ms_nearest(args[i], (const char *const *)c->nodes.v, c->nnodes) : NULL;
            if (near) ms_error(dg, &argloc[i], "no node '%s' in the circuit: did you mean '%s'?", args[i], near);
            else ms_error(dg, &argloc[i], "no node '%s' in the circuit", args[i]);
            return -1;
        }
    }
    p->n1 = n[0];
    p->n2 = n[1];
    return 0;
}

static double complex value_v(const ms_print *p, const ms_sol *s)
{
    return ms_sol_v(s, p->n1) - ms_sol_v(s, p->n2);
}

static int bind_i(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    if (nargs != 1) {
        ms_error(dg, &p->loc, "'%s' takes one element name", p->col);
        return -1;
    }
    int ei = ms_design_find_elem(c, args[0]);
    if (ei < 0) {
        no_elem(c, args[0], &argloc[0], dg);
        return -1;
    }
    const ms_elem *e = &ms_design_elem(c, ei)->e;
    if (!e->type->probe || !ms_type_offers(e->type, MS_EQ_I)) {
        ms_error(dg, &argloc[0], "the current of %s '%s' cannot be printed", e->type->name, args[0]);
        return -1;
    }
    p->elem = ei;
    return 0;
}

static double complex value_i(const ms_print *p, const ms_sol *s)
{
    double complex v = 0;
    const ms_elem *e = inst(s, p->elem);
    e->type->probe(e, s, MS_EQ_I, &v);
    return v;
}

/* zm(V) ...: the impedance a voltage source sees, v(n+,n-) / (current it delivers). */
static int bind_z(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    if (bind_i(c, p, args, argloc, nargs, dg)) return -1;
    const ms_elem *e = &ms_design_elem(c, p->elem)->e;
    if (!(e->type->flags & MS_EF_VSOURCE)) {
        ms_error(dg, &argloc[0], "'%s' needs a voltage source, '%s' is a %s", p->col, args[0], e->type->name);
        return -1;
    }
    return 0;
}

static double complex value_z(const ms_print *p, const ms_sol *s)
{
    const ms_elem *e = inst(s, p->elem);
    double complex v = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
    return v / -value_i(p, s);
}

/* An argument's number (r=, angle=): SI with SPICE suffixes, a unit word an
 * error with the SI spelling. 0, or -1 after reporting. */
static int arg_number(ms_diag *dg, const ms_loc *loc, const char *name, const char *text, const char *unit, double *v)
{
    if (ms_si_text(dg, loc, name, text, unit) < 0) return -1;
    const char *trap;
    if (ms_parse_number(text, v, &trap) != 1) {
        ms_error(dg, loc, "'%s=%s': %s is a number (SI, %s, with SPICE scale suffixes)", name, text, name, unit);
        *v = NAN;
        return -1;
    }
    if (trap) ms_warning(dg, loc, "'%s': %s", text, trap);
    return 0;
}

const ms_ptable ms_listen_args[] = {
    {.name = "r", .type = MS_P_REAL, .unit = "m", .pos = -1, .flags = MS_PF_GT0, .lo = 0.01, .hi = 100,
     .help = "listening distance (default 1); under 2 radii of a radiator named: a warning"},
    {.name = "angle", .type = MS_P_REAL, .unit = "deg", .pos = -1,
     .help = "listening angle from the axis, -90 to 90 (-180 to 180: YFRD, full space, enclosures)"},
    {.name = "phi", .type = MS_P_REAL, .unit = "deg", .pos = -1,
     .help = "plane of the angle, -360 to 360: 0 horizontal (toward +x), 90 vertical (toward +y)"},
    {NULL},
};

/* An argument KEY=VALUE whose KEY is near a listening argument's name and
 * no element's: an error with the did-you-mean (0: not such). */
static int misspelt_arg(const ms_print *p, const char *arg, const ms_loc *loc, ms_diag *dg)
{
    const char *eq = strchr(arg, '=');
    char key[32];
    if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof key) return 0;
    memcpy(key, arg, (size_t)(eq - arg));
    key[eq - arg] = 0;
    const ms_ptable *tab = ms_listen_args;
    const char *near = strlen(key) >= 2 ? ms_ptable_nearest(&tab, 1, key) : NULL;   /* as element names */
    if (!near) return 0;
    char list[64];
    ms_ptable_list(tab, list, sizeof list);
    ms_error(dg, loc, "unknown argument '%s' of '%s' (%s): did you mean '%s'?", key, p->col, list, near);
    return 1;
}

/* A radiator or an FEA diaphragm placed on an enclosure (enclosure=): its
 * field is its body's, all around it and exact near it. */
static int on_body(const ms_delem *de)
{
    const ms_elem_type *t = de->e.type;
    if (!t->field_p || !(t->flags & (MS_EF_RADIATOR | MS_EF_FEA))) return 0;
    for (const ms_param *q = t->params; q->name; q++)
        if (!strcmp(q->name, "enclosure")) return de->e.given[q->id];
    return 0;
}

/* Elements whose flow radiates: their volume velocity q or their
 * current; and sources of pressure (YFRD). */
static int bind_flows(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int from, int nargs,
                      ms_diag *dg)
{
    p->elems = ms_alloc(c->arena, (size_t)(nargs > 0 ? nargs : 1) * sizeof *p->elems);
    int flows = 0, behind = -1, fea = -1, onbody = -1, seen = 0;
    for (int i = from; i < nargs; i++) {
        int which = !strncmp(args[i], "r=", 2) ? 0 : !strncmp(args[i], "angle=", 6) ? 1 : !strncmp(args[i], "phi=", 4) ? 2 : -1;
        if (which >= 0 && (seen & 1 << which)) {   /* one listening point a quantity */
            ms_error(dg, &argloc[i], "argument '%s' of '%s' is given twice", ms_listen_args[which].name, p->col);
            return -1;
        }
        if (which >= 0) seen |= 1 << which;
        if (which >= 0 && strchr(args[i], '=')[1] == '{') {   /* an expression: its value per variant */
            p->listen_text[which] = strchr(args[i], '=') + 1;
            p->listen_loc[which] = argloc[i];
            if (which) p->geom = 1;
            else p->dist_text = p->listen_text[0];
            continue;
        }
        if (!strncmp(args[i], "r=", 2)) {
            /* SI with SPICE suffixes, as a Y-device value: r=2m is 2 mm, r=50cm an error */
            if (arg_number(dg, &argloc[i], "r", args[i] + 2, "m", &p->dist) || !(p->dist > 0)) {
                if (!(p->dist > 0)) ms_error(dg, &argloc[i], "'%s': the distance must be a positive number", args[i]);
                return -1;
            }
            p->dist_text = args[i] + 2;
            const ms_ptable *r = &ms_listen_args[0];
            ms_si_plausible_arg(dg, &argloc[i], "r", p->col, "listening distance", args[i] + 2, p->dist, r->unit, r->lo, r->hi);
            continue;
        }
        if (!strncmp(args[i], "angle=", 6) || !strncmp(args[i], "phi=", 4)) {
            int ang = args[i][0] == 'a';
            double deg = NAN;
            if (arg_number(dg, &argloc[i], ang ? "angle" : "phi", args[i] + (ang ? 6 : 4), "deg", &deg)) return -1;
            if (!(fabs(deg) <= (ang ? 180 : 360))) {
                ms_error(dg, &argloc[i], ang ? "'%s': the listening angle is a number of degrees from -180 to 180"
                                             : "'%s': the plane of the angle is a number of degrees from -360 to 360",
                         args[i]);
                return -1;
            }
            if (ang) p->angle = deg * M_PI / 180;
            else p->phi = deg * M_PI / 180;
            if (ang && fabs(deg) > 90) behind = i;
            p->geom = 1;
            continue;
        }
        int ei = ms_design_find_elem(c, args[i]);
        if (ei < 0 && i > from && strchr(args[i - 1], '=') && ms_si_unit_of(args[i])) {   /* "r=2 m" */
            ms_error(dg, &argloc[i], "'%s' after '%s' is a unit, not an element: values are SI numbers with SPICE scale "
                     "suffixes, written without a unit (%s)", args[i], args[i - 1], args[i - 1]);
            return -1;
        }
        if (ei < 0) {
            if (!misspelt_arg(p, args[i], &argloc[i], dg)) no_elem(c, args[i], &argloc[i], dg);
            return -1;
        }
        const ms_elem *e = &ms_design_elem(c, ei)->e;
        if (e->type->pressure) {
            p->elems[p->nelem++] = ei;
            p->geom = 1;
            continue;
        }
        int flows_of = e->type->probe && (ms_type_offers(e->type, MS_EQ_Q) || ms_type_offers(e->type, MS_EQ_I));
        if (!flows_of || e->nnode < 2) {
            ms_error(dg, &argloc[i], "%s '%s' carries no volume velocity", e->type->name, args[i]);
            return -1;
        }
        p->elems[p->nelem++] = ei;
        const ms_delem *de = ms_design_elem(c, ei);
        if (e->type->flags & MS_EF_RADIATOR)
            for (const ms_param *q = e->type->params; q->name; q++)
                if ((!strcmp(q->name, "x") || !strcmp(q->name, "y")) && de->e.given[q->id]) p->geom = 1;
        if (on_body(de)) {
            p->geom = 1;   /* its field is all around it */
            onbody = i;
        } else flows++;
        if (e->type->field_p && !(e->type->flags & MS_EF_RADIATOR) && !on_body(de)) {
            p->geom = 1;   /* a diaphragm with its own field (YZFEA), in the baffle */
            fea = i;
        }
    }
    if (fea >= 0 && onbody >= 0) {
        ms_error(dg, &argloc[fea], "'%s': %s radiates its own field from an infinite baffle, and '%s' sits on an "
                 "enclosure: a diaphragm's own field on an enclosure is not supported (radiate it as a piston, a "
                 "YRADIATOR on the enclosure at its surface port)", p->col, args[fea], args[onbody]);
        return -1;
    }
    if (p->nelem == 0) {
        ms_error(dg, &p->loc, "'%s' needs at least one radiating element", p->col);
        return -1;
    }
    p->flows = c->fullspace ? 0 : flows;
    if (behind >= 0 && flows && !c->fullspace) {
        ms_error(dg, &argloc[behind], "'%s': the listening point is behind the baffle, where a flow in half space "
                 "radiates nothing (angles beyond 90 degrees are for YFRD responses, or .options space=full)", args[behind]);
        return -1;
    }
    return 0;
}

ms_listen ms_print_listen(const ms_print *p, const ms_values *v)
{
    if (p->listen_slot < 0 || !v->listen) return (ms_listen){p->dist, p->angle, p->phi};
    const double *l = v->listen + 3 * p->listen_slot;
    return (ms_listen){l[0], l[1], l[2]};
}

void ms_print_listen_expr(ms_design *dsn, ms_print *p, const struct ms_expr *const e[3])
{
    for (int i = 0; i < 3; i++) p->listen_e[i] = e[i];
    if (p->listen_slot < 0) p->listen_slot = dsn->nlisten++;
}

int ms_print_eval_listen(ms_values *v, ms_eval *ev, ms_diag *dg)
{
    int nerr = 0;
    const ms_design *dsn = v->d;
    for (int i = 0; i < dsn->prints.n; i++) {
        const ms_print *p = dsn->prints.v[i];
        if (p->listen_slot < 0) continue;
        double *l = v->listen + 3 * p->listen_slot, val[3] = {p->dist, p->angle * 180 / M_PI, p->phi * 180 / M_PI};
        for (int k = 0; k < 3; k++) {
            if (!p->listen_e[k]) continue;
            if (ms_expr_eval(p->listen_e[k], dsn->global, ev, &val[k])) { nerr++; continue; }
            static const char *const what[3] = {"the distance must be a positive number (m)",
                                                "the listening angle is a number of degrees from -180 to 180",
                                                "the plane of the angle is a number of degrees from -360 to 360"};
            static const double lim[3] = {INFINITY, 180, 360};
            if (!(k ? fabs(val[k]) <= lim[k] : val[k] > 0 && isfinite(val[k]))) {
                ms_error(dg, &p->listen_loc[k], "'%s=%s' is %g: %s", k == 0 ? "r" : k == 1 ? "angle" : "phi",
                         p->listen_text[k], val[k], what[k]);
                nerr++;
            }
        }
        if (p->listen_e[1] && p->flows && fabs(val[1]) > 90 && fabs(val[1]) <= 180) {
            ms_error(dg, &p->listen_loc[1], "'angle=%s' is %g: the listening point is behind the baffle, where a flow in "
                     "half space radiates nothing", p->listen_text[1], val[1]);
            nerr++;
        }
        l[0] = val[0];
        l[1] = val[1] * M_PI / 180;
        l[2] = val[2] * M_PI / 180;
    }
    return nerr;
}

static int bind_spl(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    p->dist = 1.0;
    return bind_flows(c, p, args, argloc, 0, nargs, dg);
}

/* swl(), di(): without r=, the far field (power() takes the radius) */
static int bind_power(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    p->dist = 0;
    return bind_flows(c, p, args, argloc, 0, nargs, dg);
}

/* swl(), lw(): the directions are their own; -1 after reporting one given */
static int no_direction(const ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, const char *why,
                        ms_diag *dg)
{
    for (int i = 0; i < nargs; i++)
        if (!strncmp(args[i], "angle=", 6) || !strncmp(args[i], "phi=", 4)) {
            ms_error(dg, &argloc[i], "'%s' takes no direction: it %s", p->col, why);
            return -1;
        }
    return 0;
}

static int bind_swl(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (no_direction(p, args, argloc, nargs, "sums over every one", dg)) return -1;
    return bind_power(c, p, args, argloc, nargs, dg);
}

static int bind_avg(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (no_direction(p, args, argloc, nargs, "averages over its own", dg)) return -1;
    return bind_spl(c, p, args, argloc, nargs, dg);
}

static double complex flow(int ei, const ms_sol *s)
{
    const ms_elem *e = inst(s, ei);
    double complex u = 0;
    if (e->type->probe(e, s, MS_EQ_Q, &u)) e->type->probe(e, s, MS_EQ_I, &u);
    return u;
}

/* cexp of a propagation phase: a stepped run asks every variant for those
 * of the same frequencies and distances, so they are kept per thread by
 * their arguments' bits (util/memo.h; 2^8 sets of two slots: a 200-point
 * sweep at two distances). */
#define PHASE_LG 8
static _Thread_local MS_MEMO_TABLE(PHASE_LG) phases;

static double complex phase(double complex z)
{
    const uint64_t key[MS_MEMO_KEYS] = {ms_memo_bits(creal(z)), ms_memo_bits(cimag(z))};
    int hit;
    ms_memo_slot *m = ms_memo_find(phases.slot, phases.older, PHASE_LG, key, &hit);
    if (!hit) m->z = cexp(z);
    return m->z;
}

void ms_listening_point(double r, double th, double phi, double at[3])
{
    at[0] = r * sin(th) * cos(phi);
    at[1] = r * sin(th) * sin(phi);
    at[2] = r * cos(th);
}

/* One flow's path: a piston (a radiator, a driver's cone; a of 0 a point)
 * centred at (x, y, 0): D e^{-jkd}/d at the point v; far, along the unit
 * direction v, the limit r -> inf of r e^{jkr} of that, D e^{jk v.x}. */
static double complex piston_path(const ms_elem *e, const ms_sol *s, double k, const double v[3], int far)
{
    double complex a = 0, x = 0, y = 0;
    if (e->type->probe(e, s, MS_EQ_A, &a)) a = 0;
    if (e->type->probe(e, s, MS_EQ_X, &x)) x = 0;
    if (e->type->probe(e, s, MS_EQ_Y, &y)) y = 0;
    double dx = v[0] - (far ? 0 : creal(x)), dy = v[1] - (far ? 0 : creal(y)), d = sqrt(dx * dx + dy * dy + v[2] * v[2]);
    double st = sqrt(dx * dx + dy * dy) / d, u = k * creal(a) * st;
    double dir = u < 1e-8 ? 1 : 2 * j1(u) / u;
    return far ? dir * phase(I * k * (v[0] * creal(x) + v[1] * creal(y))) : dir * phase(-I * k * d) / d;
}

/* The far-field pressure of the sources at the point `at`: a flow U gives
 * j w rho U D exp(-jkd) / (2 pi d) (4 pi d in full space; nothing behind
 * the baffle in half space), d the path from the source's centre, D the
 * baffled-piston directivity 2 J1(ka s)/(ka s), s the sine of the angle off
 * the source's own axis (the piston of a YRADIATOR or of a YDRIVER's Sd;
 * 1 for any other source, a point at the origin); a YFRD gives its own pressure there (elements/frd.c),
 * a radiator on an enclosure its flow times its body's field per unit flow (elements/body.c). */
double complex ms_print_pressure(const ms_print *p, const ms_sol *s, const double at[3])
{
    const ms_medium *o = &s->v->med;
    double k = s->omega / o->c, den = (o->fullspace ? 4 : 2) * M_PI;
    double complex sum = 0, ps = 0;
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *e = inst(s, p->elems[i]);
        if (e->type->pressure) {
            double complex q = 0;
            e->type->pressure(e, s, at, &q);
            ps += q;
            continue;
        }
        double complex h;
        if (e->type->field_p && !e->type->field_p(e, s, at, &h)) {   /* its body's field */
            ps += flow(p->elems[i], s) * h;
            continue;
        }
        if (!o->fullspace && at[2] < 0) continue;
        sum += flow(p->elems[i], s) * piston_path(e, s, k, at, 0);
    }
    return I * s->omega * o->rho * sum / den + ps;
}

/* The same sources' far field along the unit direction dir, r p as r grows
 * (e^{-jkr} taken out): each piston's directivity at dir's own angle and
 * the phase of its centre, e^{jk dir.x}. -1 where a source has a field of
 * its own (a YFRD, a body's radiator, an FEA diaphragm's). */
static int print_far(const ms_print *p, const ms_sol *s, const double dir[3], double complex *far)
{
    const ms_medium *o = &s->v->med;
    double k = s->omega / o->c, den = (o->fullspace ? 4 : 2) * M_PI, at[3] = {1e4 * dir[0], 1e4 * dir[1], 1e4 * dir[2]};
    double complex sum = 0;
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *e = inst(s, p->elems[i]);
        double complex h;
        if (e->type->pressure || (e->type->field_p && !e->type->field_p(e, s, at, &h))) return -1;
        if (!o->fullspace && dir[2] < 0) continue;
        sum += flow(p->elems[i], s) * piston_path(e, s, k, dir, 1);
    }
    *far = I * s->omega * o->rho * sum / den;
    return 0;
}

/* spl(): at p->dist from the origin, at p->angle in the plane p->phi.
 * Without a direction, positions or YFRD sources, the flows share one path
 * and are summed first. */
static double complex value_spl(const ms_print *p, const ms_sol *s)
{
    const ms_medium *o = &s->v->med;
    ms_listen g = ms_print_listen(p, s->v);
    double k = s->omega / o->c, r = g.dist, den = (o->fullspace ? 4 : 2) * M_PI;
    if (!p->geom) {
        double complex u = 0;
        for (int i = 0; i < p->nelem; i++) u += flow(p->elems[i], s);
        return I * s->omega * o->rho * u * phase(-I * k * r) / (den * r);
    }
    double at[3];
    ms_listening_point(r, g.angle, g.phi, at);
    return ms_print_pressure(p, s, at);
}

/* lw(): CTA-2034-A's listening window, the mean of the squared pressures
 * on the axis, at +-10 degrees vertically and at +-10, +-20, +-30
 * horizontally, as a pressure (sqrt of that mean). */
static double complex value_lw(const ms_print *p, const ms_sol *s)
{
    static const double dir[9][2] = {{0, 0}, {10, 90}, {10, -90}, {10, 0}, {-10, 0}, {20, 0}, {-20, 0}, {30, 0}, {-30, 0}};
    double e2 = 0, r = ms_print_listen(p, s->v).dist;
    for (int i = 0; i < 9; i++) {
        double at[3];
        ms_listening_point(r, dir[i][0] * M_PI / 180, dir[i][1] * M_PI / 180, at);
        double m = cabs(ms_print_pressure(p, s, at));
        e2 += m * m;
    }
    return sqrt(e2 / 9);
}

/* The sound power (W) of the sources: |p|^2/(rho c) over the sphere of
 * radius p->dist (none given: the far field, 100 m or 100 times the
 * sources' extent, where sources off the centre err by (extent/radius)^2/3
 * at most), Gauss-Legendre in cos(angle) on each hemisphere (the field of a
 * baffle stops at its plane) and the trapezoid in phi, with enough points
 * for the sources' spread at this frequency; the radius into *rad. */
static double power(const ms_print *p, const ms_sol *s, double *rad)
{
    const ms_medium *o = &s->v->med;
    double k = s->omega / o->c, ext = 0.1;
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *e = inst(s, p->elems[i]);
        double complex a = 0, x = 0, y = 0, z = 0;   /* a piston's radius, a centre */
        if (e->type->probe(e, s, MS_EQ_A, &a)) a = 0;
        if (e->type->probe(e, s, MS_EQ_X, &x)) x = 0;
        if (e->type->probe(e, s, MS_EQ_Y, &y)) y = 0;
        if (e->type->probe(e, s, MS_EQ_Z, &z)) z = 0;
        double r = sqrt(creal(x) * creal(x) + creal(y) * creal(y) + creal(z) * creal(z)) + creal(a);
        if (r > ext) ext = r;
    }
    double dist = ms_print_listen(p, s->v).dist, R = dist > 0 ? dist : fmax(100, 100 * ext);
    *rad = R;
    int nmu = 24 + (int)ceil(k * ext * (1 + ext / R));
    if (nmu > 400) nmu = 400;
    int nphi = 2 * nmu + 4;
    gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc((size_t)nmu);
    if (!gl) ms_oom();
    double w = 0;
    for (int hemi = 0; hemi < 2; hemi++)
        for (int i = 0; i < nmu; i++) {
            double xi, wi;
            gsl_integration_glfixed_point(0, 1, (size_t)i, &xi, &wi, gl);
            double mu = hemi ? -xi : xi, th = acos(mu), ring = 0;
            for (int j = 0; j < nphi; j++) {
                double at[3];
                ms_listening_point(R, th, 2 * M_PI * j / nphi, at);
                double m = cabs(ms_print_pressure(p, s, at));
                ring += m * m;
            }
            w += wi * ring * 2 * M_PI / nphi;
        }
    gsl_integration_glfixed_table_free(gl);
    return w * R * R / (o->rho * o->c);
}

/* The power (W) of sources that are all flows on one body, exactly from its
 * power matrix: Re(U^H W U) (W the impedance matrix, Z_ij the mean pressure
 * over source i per unit flow of source j: their mutual loading, the
 * body's diffraction and the interference of their fields all in it). 0,
 * or -1 if some source is not (a YFRD, a baffled piston, a radiator of
 * another body). */
static int body_power(const ms_print *p, const ms_sol *s, double *w)
{
    double complex sum = 0;
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *e = inst(s, p->elems[i]);
        double complex ui = flow(p->elems[i], s);
        for (int j = 0; j < p->nelem; j++) {
            double complex z;
            if (!e->type->field_w || e->type->field_w(e, inst(s, p->elems[j]), s, &z)) return -1;
            sum += conj(ui) * z * flow(p->elems[j], s);
        }
    }
    *w = creal(sum);
    return 0;
}

/* swl(): the sound power level, dB re 1 pW */
static double complex value_swl(const ms_print *p, const ms_sol *s)
{
    double R, w;
    if (ms_print_listen(p, s->v).dist > 0 || body_power(p, s, &w)) w = power(p, s, &R);
    return 10 * log10(w / 1e-12);
}

/* di(): the directivity index in spl()'s direction, dB: 4 pi r^2 |p|^2 / (rho c W);
 * sources on one body: their far field along it, 4 pi |r p|^2 / (rho c W) */
static double complex value_di(const ms_print *p, const ms_sol *s)
{
    const ms_medium *o = &s->v->med;
    double w, dir[3];
    ms_listen g = ms_print_listen(p, s->v);
    if (!(g.dist > 0) && !body_power(p, s, &w)) {
        ms_listening_point(1, g.angle, g.phi, dir);
        double complex far = 0;
        for (int i = 0; i < p->nelem; i++) {
            const ms_elem *e = inst(s, p->elems[i]);
            double complex h = 0;
            e->type->field_far(e, s, dir, &h);
            far += flow(p->elems[i], s) * h;
        }
        return 10 * log10(4 * M_PI * cabs(far) * cabs(far) / (o->rho * o->c * w));
    }
    double at[3], r;
    double complex far = 0;
    w = power(p, s, &r);
    ms_listening_point(1, g.angle, g.phi, dir);
    if (!(g.dist > 0) && !print_far(p, s, dir, &far))   /* without r=, the direction's own far field */
        return 10 * log10(4 * M_PI * cabs(far) * cabs(far) / (o->rho * o->c * w));
    ms_listening_point(r, g.angle, g.phi, at);
    double m = cabs(ms_print_pressure(p, s, at));
    return 10 * log10(4 * M_PI * r * r * m * m / (o->rho * o->c * w));
}

static int bind_mech(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    return bind_i(c, p, args, argloc, nargs, dg);
}

static double complex velocity(const ms_print *p, const ms_sol *s)
{
    double complex u = 0;
    const ms_elem *e = inst(s, p->elem);
    if (e->type->probe(e, s, MS_EQ_U, &u)) e->type->probe(e, s, MS_EQ_I, &u);
    return u;
}

static double complex value_x(const ms_print *p, const ms_sol *s) { return velocity(p, s) / (I * s->omega); }

/* eta(V, rad...): acoustic power of the radiators over the electrical power from V. */
static int bind_eta(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                  ms_diag *dg)
{
    if (nargs < 2) { ms_error(dg, &p->loc, "'%s' needs a voltage source and at least one radiator", p->col); return -1; }
    if (bind_z(c, p, args, argloc, 1, dg)) return -1;
    if (bind_flows(c, p, args, argloc, 1, nargs, dg)) return -1;
    for (int i = 0; i < p->nelem; i++)
        if (ms_design_elem(c, p->elems[i])->e.nnode != 2) {
            ms_error(dg, &argloc[i + 1], "'%s' needs two-terminal radiators", p->col);
            return -1;
        }
    return 0;
}

static double complex value_eta(const ms_print *p, const ms_sol *s)
{
    double pa = 0;
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *e = inst(s, p->elems[i]);
        double complex v = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
        pa += creal(v * conj(flow(p->elems[i], s)));
    }
    const ms_elem *src = inst(s, p->elem);
    double complex vs = ms_sol_v(s, src->node[0]) - ms_sol_v(s, src->node[1]);
    double pe = creal(vs * conj(-value_i(p, s)));
    return pa / pe;
}

/* ---- loudspeaker quantities of a YDRIVER (and the excursion of a YPASSIVE).
 * Phasors are RMS values (the source magnitudes are), so x() is the RMS
 * excursion and xpk() the peak. */

static int given_param(const ms_delem *de, const char *name)
{
    for (const ms_param *t = de->e.type->params; t->name; t++)
        if (!strcmp(t->name, name)) return de->e.given[t->id];
    return 0;
}

static int bind_driver(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                       ms_diag *dg, const char *need)
{
    if (nargs < 1) { ms_error(dg, &p->loc, "'%s' takes a YDRIVER", p->col); return -1; }
    if (bind_i(c, p, args, argloc, 1, dg)) return -1;
    const ms_delem *de = ms_design_elem(c, p->elem);
    if (!(de->e.type->flags & MS_EF_DRIVER)) {
        ms_error(dg, &argloc[0], "'%s' needs a YDRIVER, '%s' is a %s", p->col, args[0], de->e.type->name);
        return -1;
    }
    p->elem2 = p->elem;
    if (!need) return 0;
    int gx = given_param(de, "xmax"), gp = given_param(de, "pe");
    if (!strcmp(need, "xmax") && !gx) {
        ms_error(dg, &argloc[0], "'%s' needs xmax= on driver '%s'", p->col, args[0]);
        return -1;
    }
    if (!gx && !gp) {
        ms_error(dg, &argloc[0], "'%s' needs xmax= or pe= on driver '%s'", p->col, args[0]);
        return -1;
    }
    return 0;
}

/* xpk(e): a YDRIVER or a YPASSIVE */
static int bind_xpk(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (nargs != 1) { ms_error(dg, &p->loc, "'%s' takes one YDRIVER or YPASSIVE", p->col); return -1; }
    if (bind_i(c, p, args, argloc, 1, dg)) return -1;
    const ms_elem_type *t = ms_design_elem(c, p->elem)->e.type;
    if (!ms_type_offers(t, MS_EQ_U) || !ms_type_offers(t, MS_EQ_XMAX)) {   /* a moving part with an excursion limit */
        ms_error(dg, &argloc[0], "'%s' needs a YDRIVER or a YPASSIVE, '%s' is a %s", p->col, args[0],
                 ms_design_elem(c, p->elem)->e.type->name);
        return -1;
    }
    return 0;
}

static int bind_drv(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (nargs != 1) { ms_error(dg, &p->loc, "'%s' takes one YDRIVER", p->col); return -1; }
    return bind_driver(c, p, args, argloc, nargs, dg, NULL);
}

/* vxmax(d [, e]), pxmax(d [, e]): the drive of d at which the peak excursion of e
 * (a YDRIVER or YPASSIVE with xmax=; d itself if absent) reaches its xmax */
static int bind_drv_x(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (nargs < 1 || nargs > 2) {
        ms_error(dg, &p->loc, "'%s' takes a YDRIVER and, optionally, the YDRIVER or YPASSIVE whose xmax limits it",
                 p->col);
        return -1;
    }
    if (nargs == 1) return bind_driver(c, p, args, argloc, nargs, dg, "xmax");
    if (bind_driver(c, p, args, argloc, 1, dg, NULL)) return -1;
    int drv = p->elem;
    if (bind_xpk(c, p, args + 1, argloc + 1, 1, dg)) return -1;
    p->elem2 = p->elem;
    p->elem = drv;
    if (!given_param(ms_design_elem(c, p->elem2), "xmax")) {
        ms_error(dg, &argloc[1], "'%s' needs xmax= on %s '%s'", p->col, ms_design_elem(c, p->elem2)->e.type->name,
                 args[1]);
        return -1;
    }
    return 0;
}

/* splmax(drv, rad... [, r=]): the driver's own limits, those of the
 * passive radiators among the radiators, and the radiators of spl() */
static int bind_splmax(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs,
                       ms_diag *dg)
{
    if (nargs < 2) { ms_error(dg, &p->loc, "'%s' needs a YDRIVER and at least one radiator", p->col); return -1; }
    if (bind_driver(c, p, args, argloc, nargs, dg, "xmax|pe")) return -1;
    p->dist = 1.0;
    return bind_flows(c, p, args, argloc, 1, nargs, dg);
}

static double dprobe(const ms_elem *e, const ms_sol *s, int q)
{
    double complex v = 0;
    e->type->probe(e, s, q, &v);
    return creal(v);
}

static double complex probe_c(const ms_elem *e, const ms_sol *s, int q)
{
    double complex v = 0;
    e->type->probe(e, s, q, &v);
    return v;
}

static double complex value_xpk(const ms_print *p, const ms_sol *s) { return M_SQRT2 * value_x(p, s); }

/* the peak excursion of element ei */
static double xpk_of(int ei, const ms_sol *s)
{
    const ms_elem *e = inst(s, ei);
    double complex u = 0;
    e->type->probe(e, s, MS_EQ_U, &u);
    return M_SQRT2 * cabs(u / (I * s->omega));
}

/* the electrical power into the driver, Re(v i*) */
static double pin_of(const ms_elem *e, const ms_sol *s)
{
    return creal(probe_c(e, s, MS_EQ_VT) * conj(probe_c(e, s, MS_EQ_I)));
}
static double complex value_pin(const ms_print *p, const ms_sol *s) { return pin_of(inst(s, p->elem), s); }

/* the drive scale at which the peak excursion of elem2 is its xmax */
static double xscale(const ms_print *p, const ms_sol *s)
{
    return dprobe(inst(s, p->elem2), s, MS_EQ_XMAX) / xpk_of(p->elem2, s);
}

static double complex value_vxmax(const ms_print *p, const ms_sol *s)
{
    return cabs(probe_c(inst(s, p->elem), s, MS_EQ_VT)) * xscale(p, s);
}

static double complex value_pxmax(const ms_print *p, const ms_sol *s)
{
    double k = xscale(p, s);
    return pin_of(inst(s, p->elem), s) * k * k;
}

/* The pressure at the largest drive the limits allow: peak excursion at
 * most xmax (the driver's, and that of each passive radiator among the
 * radiators that gives one), power dissipated in the coil's re at most pe. */
static double complex value_splmax(const ms_print *p, const ms_sol *s)
{
    const ms_elem *e = inst(s, p->elem);
    double k = INFINITY, xmax = dprobe(e, s, MS_EQ_XMAX), pe = dprobe(e, s, MS_EQ_PE);
    if (xmax > 0) k = xscale(p, s);
    for (int i = 0; i < p->nelem; i++) {
        const ms_elem *r = inst(s, p->elems[i]);
        double rx;
        if (!(r->type->flags & MS_EF_XMAX) || !((rx = dprobe(r, s, MS_EQ_XMAX)) > 0)) continue;
        double kr = rx / xpk_of(p->elems[i], s);
        if (kr < k) k = kr;
    }
    if (pe > 0) {
        double ia = cabs(probe_c(e, s, MS_EQ_I)), pd = ia * ia * dprobe(e, s, MS_EQ_RE);
        if (sqrt(pe / pd) < k) k = sqrt(pe / pd);
    }
    return value_spl(p, s) * k;
}

static double complex value_q(const ms_print *p, const ms_sol *s) { return flow(p->elem, s); }

/* @name[q] (ngspice's askable quantities): one that the element's type
 * declares, complex per point or a real value of the variant */
static int bind_at(ms_design *c, ms_print *p, const char *const *args, const ms_loc *argloc, int nargs, ms_diag *dg)
{
    if (nargs != 2) {
        ms_error(dg, &p->loc, "an element's quantity is written @name[quantity], as @d1[xmax]");
        return -1;
    }
    int ei = ms_design_find_elem(c, args[0]);
    if (ei < 0) {
        no_elem(c, args[0], &argloc[0], dg);
        return -1;
    }
    const ms_elem_type *t = ms_design_elem(c, ei)->e.type;
    int id = ms_eq_by_name(args[1]);
    if (id == MS_EQ_NONE || !ms_type_offers(t, id)) {
        const char *names[MS_EQ_COUNT];
        int n = 0;
        for (const ms_equantity *q = t->quantities; q && q->id != MS_EQ_NONE && n < MS_EQ_COUNT; q++)
            names[n++] = ms_eq_info_of(q->id)->name;
        char offers[256];
        ms_type_quantity_names(t, offers, sizeof offers);
        const char *near = n && strlen(args[1]) >= 2 ? ms_nearest(args[1], names, n) : NULL;
        if (!n) ms_error(dg, &argloc[1], "%s '%s' offers no quantities", t->name, args[0]);
        else if (near)
            ms_error(dg, &argloc[1], "%s '%s' offers no quantity '%s': did you mean '%s'? (it offers %s)", t->name,
                     args[0], args[1], near, offers);
        else
            ms_error(dg, &argloc[1], "%s '%s' offers no quantity '%s' (it offers %s)", t->name, args[0], args[1], offers);
        return -1;
    }
    p->elem = ei;
    p->eq = id;
    p->part = ms_eq_info_of(id)->kind == MS_EQK_POINT ? MS_PART_CPLX : MS_PART_RE;
    return 0;
}

/* NaN where the element has none after all (an FEA diaphragm's a without its field) */
static double complex value_at(const ms_print *p, const ms_sol *s)
{
    const ms_elem *e = inst(s, p->elem);
    double complex v = 0;
    return e->type->probe(e, s, p->eq, &v) ? NAN : v;
}

static double complex value_gd(const ms_print *p, const ms_sol *s);
static double complex value_expr(const ms_print *p, const ms_sol *s);

static const ms_quantity quantities[] = {
    {"v", MS_PART_CPLX, 2, bind_v, value_v, 0, "V"},   {"vr", MS_PART_RE, 1, bind_v, value_v, 0, "V"},
    {"vi", MS_PART_IM, 1, bind_v, value_v, 0, "V"},    {"vm", MS_PART_MAG, 1, bind_v, value_v, 0, "V"},
    {"vp", MS_PART_PH, 1, bind_v, value_v, 0, "rad"},  {"vdb", MS_PART_DB, 1, bind_v, value_v, 0, "dB"},
    {"i", MS_PART_CPLX, 2, bind_i, value_i, 0, "A"},   {"ir", MS_PART_RE, 1, bind_i, value_i, 0, "A"},
    {"ii", MS_PART_IM, 1, bind_i, value_i, 0, "A"},    {"im", MS_PART_MAG, 1, bind_i, value_i, 0, "A"},
    {"ip", MS_PART_PH, 1, bind_i, value_i, 0, "rad"},  {"idb", MS_PART_DB, 1, bind_i, value_i, 0, "dB"},
    {"zm", MS_PART_MAG, 1, bind_z, value_z, 0, "ohm"}, {"zp", MS_PART_DEG, 1, bind_z, value_z, 0, "deg"},
    {"zr", MS_PART_RE, 1, bind_z, value_z, 0, "ohm"},  {"zi", MS_PART_IM, 1, bind_z, value_z, 0, "ohm"},
    {"spl", MS_PART_SPL, 1, bind_spl, value_spl, 0, "dB"}, {"splp", MS_PART_DEG, 1, bind_spl, value_spl, 0, "deg"},
    {"x", MS_PART_MAG, 1, bind_mech, value_x, 0, "m"}, {"u", MS_PART_MAG, 1, bind_mech, velocity, 0, "m/s"},
    {"eta", MS_PART_RE, 1, bind_eta, value_eta, 1, ""}, {"gd", MS_PART_GD, 1, NULL, value_gd, 0, "s"},
    {"xpk", MS_PART_MAG, 1, bind_xpk, value_xpk, 0, "m"}, {"q", MS_PART_MAG, 1, bind_mech, value_q, 0, "m^3/s"},
    {"pin", MS_PART_RE, 1, bind_drv, value_pin, 1, "W"}, {"vxmax", MS_PART_RE, 1, bind_drv_x, value_vxmax, 1, "V"},
    {"pxmax", MS_PART_RE, 1, bind_drv_x, value_pxmax, 1, "W"}, {"splmax", MS_PART_SPL, 1, bind_splmax, value_splmax, 0, "dB"},
    {"lw", MS_PART_SPL, 1, bind_avg, value_lw, 1, "dB"}, {"swl", MS_PART_RE, 1, bind_swl, value_swl, 1, "dB"},
    {"di", MS_PART_RE, 1, bind_power, value_di, 1, "dB"}, {"egd", MS_PART_EGD, 1, NULL, value_gd, 0, "s"},
    {"@", MS_PART_CPLX, 2, bind_at, value_at, 0, ""},   /* inside an expression only (analyses/print.c) */
    {"<expr>", MS_PART_CPLX, 2, NULL, value_expr, 0, ""},   /* an output expression: no name to write, no binding */
    {NULL, 0, 0, NULL, NULL, 0, NULL},
};

/* ---- output expressions (ngspice's vector functions, point by point) */

static const struct { const char *name; int real; } ofuncs[] = {
    {"mag", 1}, {"abs", 1}, {"db", 1}, {"ph", 1}, {"phase", 1}, {"real", 1}, {"re", 1}, {"imag", 1}, {"im", 1},
    {"conj", 0}, {"j", 0}, {"sqrt", 0}, {"exp", 0}, {"ln", 0}, {"log", 0}, {"log10", 0}, {"sin", 0}, {"cos", 0},
    {"tan", 0}, {"atan", 0}, {"sinh", 0}, {"cosh", 0}, {"tanh", 0},
};
enum { F_MAG, F_ABS, F_DB, F_PH, F_PHASE, F_REAL, F_RE, F_IMAG, F_IM, F_CONJ, F_J, F_SQRT, F_EXP, F_LN, F_LOG, F_LOG10,
       F_SIN, F_COS, F_TAN, F_ATAN, F_SINH, F_COSH, F_TANH };

int ms_oexpr_func(const char *name, int *real)
{
    static const char *const whole[] = {"cph", "unwrap", "norm", "mean", "avg", "deriv", "group_delay", "integ", "vecd",
                                        "vecmin", "vecmax", "length", "interpolate", "stddev", "rms", "minimum",
                                        "maximum", "sum", "fft", "ifft", NULL};
    for (size_t i = 0; i < sizeof ofuncs / sizeof ofuncs[0]; i++)
        if (!strcmp(name, ofuncs[i].name)) { *real = ofuncs[i].real; return (int)i; }
    for (int i = 0; whole[i]; i++)
        if (!strcmp(name, whole[i])) return -2;
    return -1;
}

/* A real node computes in real numbers (sqrt(-1) is NaN there, as for a
 * real vector), a complex one in complex numbers. */
static double complex ox_eval(const ms_oexpr *e, const ms_sol *s)
{
    double complex a = e->a ? ox_eval(e->a, s) : 0, b = e->b ? ox_eval(e->b, s) : 0, r = 0;
    int c = e->cplx;
    switch (e->op) {
    case MS_OX_NUM: return e->num;
    case MS_OX_Q: return ms_print_value(e->q, s);
    case MS_OX_FREQ: return s->omega / (2 * M_PI);
    case MS_OX_NEG: return -a;
    case MS_OX_ADD: return a + b;
    case MS_OX_SUB: return a - b;
    case MS_OX_MUL: return a * b;
    case MS_OX_DIV: return a / b;
    case MS_OX_POW: return c ? cpow(a, b) : pow(creal(a), creal(b));
    case MS_OX_FUNC:
        switch (e->fn) {
        case F_MAG: case F_ABS: return cabs(a);
        case F_DB: return 20 * log10(cabs(a));
        case F_PH: case F_PHASE: return carg(a);
        case F_REAL: case F_RE: return creal(a);
        case F_IMAG: case F_IM: return cimag(a);
        case F_CONJ: return conj(a);
        case F_J: return I * a;
        case F_SQRT: r = c ? csqrt(a) : sqrt(creal(a)); break;
        case F_EXP: r = c ? cexp(a) : exp(creal(a)); break;
        case F_LN: case F_LOG: r = c ? clog(a) : log(creal(a)); break;
        case F_LOG10: r = c ? clog(a) / M_LN10 : log10(creal(a)); break;
        case F_SIN: r = c ? csin(a) : sin(creal(a)); break;
        case F_COS: r = c ? ccos(a) : cos(creal(a)); break;
        case F_TAN: r = c ? ctan(a) : tan(creal(a)); break;
        case F_ATAN: r = c ? catan(a) : atan(creal(a)); break;
        case F_SINH: r = c ? csinh(a) : sinh(creal(a)); break;
        case F_COSH: r = c ? ccosh(a) : cosh(creal(a)); break;
        case F_TANH: r = c ? ctanh(a) : tanh(creal(a)); break;
        }
        return r;
    }
    return NAN;
}

static double complex value_expr(const ms_print *p, const ms_sol *s) { return ox_eval(p->ox, s); }

static double complex value_gd(const ms_print *p, const ms_sol *s)
{
    return quantities[p->inner->kind].value(p->inner, s);
}

static const ms_quantity *find_q(const char *name)
{
    for (const ms_quantity *q = quantities; q->name; q++)
        if (!strcmp(q->name, name)) return q;
    return NULL;
}

static char *join_args(ms_arena *a, const char *prefix, const char *const *args, int nargs)
{
    size_t n = strlen(prefix) + 3;
    for (int i = 0; i < nargs; i++) n += strlen(args[i]) + 1;
    char *s = ms_alloc(a, n);
    strcpy(s, prefix);
    strcat(s, "(");
    for (int i = 0; i < nargs; i++) {
        if (i) strcat(s, ",");
        strcat(s, args[i]);
    }
    strcat(s, ")");
    return s;
}


ms_print *ms_print_bind(ms_design *dsn, const char *name, const char *const *args, const ms_loc *argloc, int nargs,
                        const ms_loc *loc, ms_diag *dg)
{
    const ms_quantity *q = find_q(name);
    if (!q || !q->bind) {
        ms_error(dg, loc, "unknown output quantity '%s'", name);
        return NULL;
    }
    ms_print *p = ms_alloc(dsn->arena, sizeof *p);
    p->loc = *loc;
    p->col = join_args(dsn->arena, name, args, nargs);
    p->kind = (int)(q - quantities);
    p->part = q->part;
    p->elem = p->elem2 = -1;
    p->listen_slot = -1;
    if (q->bind(dsn, p, args, argloc, nargs, dg)) return NULL;
    return p;
}

ms_print *ms_print_bind_gd(ms_design *dsn, const char *inner, const char *const *args, const ms_loc *argloc, int nargs,
                           const ms_loc *loc, ms_diag *dg, int excess)
{
    ms_print *in = ms_print_bind(dsn, inner, args, argloc, nargs, loc, dg);
    if (!in) return NULL;
    const char *g = excess ? "egd" : "gd";
    if (in->part == MS_PART_GD || in->part == MS_PART_EGD || quantities[in->kind].real) {
        ms_error(dg, loc, "%s() needs a complex quantity such as v(n), i(x) or spl(r)", g);
        return NULL;
    }
    ms_print *p = ms_alloc(dsn->arena, sizeof *p);
    p->listen_slot = -1;
    p->loc = *loc;
    p->col = ms_sprintf(dsn->arena, "%s(%s)", g, in->col);
    p->kind = (int)(find_q(g) - quantities);
    p->part = excess ? MS_PART_EGD : MS_PART_GD;
    p->elem = -1;
    p->inner = in;
    if (excess) {   /* the magnitude beside the phase, for the minimum phase after the sweep */
        ms_print *m = ms_alloc(dsn->arena, sizeof *m);
        *m = *in;
        m->part = MS_PART_MAG;
        if (!in->ox && quantities[in->kind].ncols == 2) {   /* v(), i(): their one-column magnitudes */
            char name[8];
            snprintf(name, sizeof name, "%sm", quantities[in->kind].name);
            m->kind = (int)(find_q(name) - quantities);
        }
        m->col = ms_sprintf(dsn->arena, "|%s|", in->col);
        ms_print_add(dsn, m, 0);
        p->magcol = m;
    }
    return p;
}

ms_print *ms_print_expr(ms_design *dsn, const char *col, const ms_oexpr *e, const ms_loc *loc)
{
    ms_print *p = ms_alloc(dsn->arena, sizeof *p);
    p->listen_slot = -1;
    p->loc = *loc;
    p->col = ms_strdup(dsn->arena, col);
    p->kind = (int)(find_q("<expr>") - quantities);
    p->part = e->cplx ? MS_PART_CPLX : MS_PART_RE;
    p->elem = -1;
    p->ox = e;
    return p;
}

double complex ms_print_value(const ms_print *p, const ms_sol *s)
{
    double complex v = quantities[p->kind].value(p, s);
    switch (p->part) {
    case MS_PART_CPLX: return v;
    case MS_PART_RE: return creal(v);
    case MS_PART_IM: return cimag(v);
    case MS_PART_MAG: return cabs(v);
    case MS_PART_PH: case MS_PART_GD: case MS_PART_EGD: return carg(v);   /* gd: the phase; ms_print_post differentiates */
    case MS_PART_DB: return 20.0 * log10(cabs(v));
    case MS_PART_DEG: return carg(v) * 180.0 / M_PI;
    case MS_PART_SPL: return 20.0 * log10(cabs(v) / 20e-6);
    }
    return NAN;
}

int ms_print_width(const ms_print *p) { return p->ox ? (p->part == MS_PART_CPLX ? 2 : 1) : quantities[p->kind].ncols; }

const char *ms_print_unit(const ms_print *p) { return quantities[p->kind].unit; }

#define NEAR_RADII 2   /* the far field's 1/r: within 0.5 dB on a baffled piston's axis from here on (low ka) */

void ms_print_check(const ms_values *v, ms_diag *dg)
{
    const ms_design *dsn = v->d;
    ms_sol none = {v, NULL, 0, 0};   /* the probes of values only */
    for (int i = 0; i < dsn->prints.n; i++) {
        const ms_print *p = dsn->prints.v[i];
        if (quantities[p->kind].bind != bind_spl && quantities[p->kind].bind != bind_splmax) continue;
        for (int j = 0; j < p->nelem; j++) {
            const ms_elem *e = &v->el[p->elems[j]];
            double complex a = 0;
            if (on_body(ms_design_elem(dsn, p->elems[j]))) continue;   /* its body's field holds near it */
            double r = ms_print_listen(p, v).dist;
            if (e->type->probe(e, &none, MS_EQ_RADIUS, &a) || !(r < NEAR_RADII * creal(a))) continue;
            /* the low-frequency on-axis pressure of a baffled piston of radius a at r, over the far field's */
            double ra = creal(a), ratio = 2 * r * (sqrt(r * r + ra * ra) - r) / (ra * ra);
            ms_warning(dg, &p->loc, "%s: the listening distance %g m is under %d radii of %s '%s' (a = %.4g m), in its "
                       "near field, where the far-field formula does not hold (on a baffled piston's axis the pressure "
                       "there is %.3g of the formula's at low frequencies, and departs further higher up): listen from "
                       "%.3g m or farther", p->col, r, NEAR_RADII, e->type->name, e->name, ra, ratio, NEAR_RADII * ra);
            break;
        }
    }
}

void ms_print_add(ms_design *dsn, ms_print *p, int printed)
{
    ms_vec_push(dsn->arena, &dsn->prints, p);
    if (p->part == MS_PART_GD) dsn->ngd++;
    if (printed) {
        /* printed columns come first: move p before the unprinted ones */
        for (int i = dsn->prints.n - 1; i > dsn->nprint; i--) dsn->prints.v[i] = dsn->prints.v[i - 1];
        dsn->prints.v[dsn->nprint++] = p;
    }
    int col = 0;
    for (int i = 0; i < dsn->prints.n; i++) {
        ms_print *q = dsn->prints.v[i];
        q->col0 = col;
        col += ms_print_width(q);
    }
}

int ms_quantity_known(const char *name) { return name[0] != '@' && find_q(name) != NULL; }   /* @: as @name[q] */

const ms_print *ms_print_add_measured(ms_design *dsn, ms_print *p)
{
    if (p->part == MS_PART_CPLX && p->ox) p->part = MS_PART_RE;   /* the real part, as of v() */
    if (p->part == MS_PART_CPLX) {
        char re[16];
        snprintf(re, sizeof re, "%sr", quantities[p->kind].name);
        p->kind = (int)(find_q(re) - quantities);
        p->part = MS_PART_RE;
    }
    for (int i = 0; i < dsn->prints.n; i++) {
        const ms_print *q = dsn->prints.v[i];
        if (q->kind == p->kind && !strcmp(q->col, p->col)) return q;
    }
    ms_print_add(dsn, p, 0);
    return p;
}

void ms_print_default(ms_design *dsn)
{
    for (int n = 1; n < dsn->nnodes; n++) {
        ms_print *p = ms_alloc(dsn->arena, sizeof *p);
        p->listen_slot = -1;
        const char *name = dsn->nodes.v[n];
        p->col = join_args(dsn->arena, "v", &name, 1);
        p->kind = 0;
        p->part = MS_PART_CPLX;
        p->n1 = n;
        p->elem = -1;
        ms_print_add(dsn, p, 1);
    }
}

const char *ms_print_header(const ms_design *dsn, int col)
{
    for (int i = 0; i < dsn->nprint; i++) {
        const ms_print *p = dsn->prints.v[i];
        const ms_quantity *q = &quantities[p->kind];
        int w = ms_print_width(p);
        if (p->ox) {   /* an expression: E, or real(E) and imag(E), each the column ngspice would print for it */
            if (col < w) return w == 1 ? p->col : ms_sprintf(dsn->arena, "%s(%s)", col ? "imag" : "real", p->col);
            col -= w;
            continue;
        }
        if (col < q->ncols) {
            if (q->ncols == 1) return p->col;
            /* complex: "v(a,b)" -> "vr(a,b)" / "vi(a,b)" */
            const char *paren = strchr(p->col, '(');
            return ms_sprintf(dsn->arena, "%.*s%c%s", (int)(paren - p->col), p->col, col ? 'i' : 'r', paren);
        }
        col -= w;
    }
    return "?";
}

/* -d(phase)/d(omega) of the inner quantity q at the point: q'/q from the
 * solution's exact derivative dx and the quantity's own dependence on omega
 * (a radiator's delay exp(-jkr), a capacitor's j w C), q' by the central
 * difference of q along (x + h dx, omega + h), h = 1e-6 omega: the part
 * through the solution is linear in h, so only q's closed form in omega is
 * differenced, within about 1e-10. */
static double group_delay(const ms_print *p, const ms_sol *s)
{
    const ms_print *in = p->inner;
    double complex (*value)(const ms_print *, const ms_sol *) = quantities[in->kind].value;
    double h = 1e-6 * (s->omega > 0 ? s->omega : 1);
    double complex *xp = s->scratch, *xm = s->scratch + s->n;
    for (int i = 0; i < s->n; i++) xp[i] = s->x[i] + h * s->dx[i], xm[i] = s->x[i] - h * s->dx[i];
    ms_sol sp = *s, sm = *s;
    sp.x = xp, sp.omega = s->omega + h;
    sm.x = xm, sm.omega = s->omega - h;
    double complex q = value(in, s), dq = (value(in, &sp) - value(in, &sm)) / (2 * h);
    return -cimag(dq / q);
}

void ms_print_eval(const ms_design *dsn, const ms_sol *s, double *row)
{
    for (int i = 0; i < dsn->prints.n; i++) {
        const ms_print *p = dsn->prints.v[i];
        double complex v = ms_print_value(p, s);
        if (p->part == MS_PART_GD && s->dx) v = group_delay(p, s);   /* else the phase, for ms_print_post */
        *row++ = creal(v);
        if (p->part == MS_PART_CPLX) *row++ = cimag(v);
    }
}

/* The phase along the sweep taken to the turn nearest its neighbour's
 * (predict: nearest the line through the two points before, so that a delay
 * that turns the phase by more than half a turn between points, a time of
 * flight on a coarse sweep, is followed while it changes slowly). */
static void unwrap(const ms_sweep *sw, double *ph, int npts, int predict)
{
    for (int k = 1; k < npts; k++) {
        double want = ph[k - 1];
        if (predict && k >= 2 && sw->f[k - 1] != sw->f[k - 2])
            want += (ph[k - 1] - ph[k - 2]) * (sw->f[k] - sw->f[k - 1]) / (sw->f[k - 1] - sw->f[k - 2]);
        ph[k] -= 2 * M_PI * round((ph[k] - want) / (2 * M_PI));
    }
}

/* -d(ph)/d(omega) at every point of the sweep: the derivative of the
 * parabola through each point and its neighbours (two points at the ends). */
static void delay_of(const ms_sweep *sw, const double *ph, int npts, double *g)
{
    for (int k = 0; k < npts; k++) {
        g[k] = NAN;
        if (npts < 2) continue;
        int a = k == 0 ? 0 : k - 1, b = k == npts - 1 ? k : k + 1;
        double wa = 2 * M_PI * sw->f[a], wk = 2 * M_PI * sw->f[k], wb = 2 * M_PI * sw->f[b];
        if (a == k || b == k) g[k] = -(ph[b] - ph[a]) / (wb - wa);
        else {
            double h1 = wk - wa, h2 = wb - wk;
            g[k] = -(-h2 / (h1 * (h1 + h2)) * ph[a] + (h2 - h1) / (h1 * h2) * ph[k] + h1 / (h2 * (h1 + h2)) * ph[b]);
        }
    }
}

/* Where an element gives no frequency derivative (phases), gd columns hold
 * the phase until here: unwrap along the sweep and take -d(phase)/d(omega)
 * (three-point differences on the sweep's own grid).
 * egd columns: the same of the phase less the minimum phase of the
 * magnitude over the sweep (util/minphase.h, the sweep's ends continued
 * with their slopes), on a sweep of rising positive frequencies (else NaN). */
void ms_print_post(const ms_design *dsn, const ms_sweep *sw, double *val, int npts, int phases)
{
    int ncols = ms_design_ncols(dsn);
    double *ph = NULL, *g = NULL, *lm = NULL, *mp = NULL;
    for (int i = 0; i < dsn->prints.n; i++) {
        const ms_print *p = dsn->prints.v[i];
        if (p->part != MS_PART_EGD && (p->part != MS_PART_GD || !phases)) continue;
        if (!ph) {
            size_t n = (size_t)(npts ? npts : 1);
            ph = ms_xmalloc(n * sizeof *ph), g = ms_xmalloc(n * sizeof *g);
            lm = ms_xmalloc(n * sizeof *lm), mp = ms_xmalloc(n * sizeof *mp);
        }
        int col = p->col0, ok = 1;
        for (int k = 0; k < npts; k++) ph[k] = val[(size_t)k * ncols + col];
        if (p->part == MS_PART_EGD) {   /* the excess phase, unwrapped as one */
            for (int k = 0; k < npts; k++) lm[k] = log(val[(size_t)k * ncols + p->magcol->col0]);
            ok = npts >= 3 && !ms_minphase(sw->f, lm, npts, NULL, mp, NULL);
            for (int k = 0; ok && k < npts; k++) ph[k] -= mp[k];
            unwrap(sw, ph, npts, 1);
        } else unwrap(sw, ph, npts, 0);
        delay_of(sw, ph, npts, g);
        for (int k = 0; k < npts; k++) val[(size_t)k * ncols + col] = ok ? g[k] : NAN;
    }
    ms_free(ph), ms_free(g), ms_free(lm), ms_free(mp);
}

/* ---- time responses: the complex values of printed quantities */

static const ms_quantity *family(const ms_print *p)
{
    const ms_quantity *q = &quantities[p->kind];
    if (q->real || p->part == MS_PART_GD || p->part == MS_PART_EGD || q->value == value_splmax) return NULL;
    return q;
}

const char *ms_print_cplx_name(const ms_design *dsn, const ms_print *p)
{
    if (p->ox) return p->ox->cplx ? p->col : NULL;
    const ms_quantity *q = family(p);
    if (!q) return NULL;
    const char *paren = strchr(p->col, '(');
    const char *name = q->value == value_v ? "v" : q->value == value_i ? "i" : q->value == value_z ? "z"
                     : q->value == value_spl ? "spl" : q->name;
    return ms_sprintf(dsn->arena, "%s%s", name, paren ? paren : "");
}

double complex ms_print_cplx(const ms_print *p, const ms_sol *s) { return quantities[p->kind].value(p, s); }
