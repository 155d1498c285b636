/* YRADIATOR name a+ a- a=RADIUS [model=baffle|tube|exact]: radiation
 * impedance of a rigid circular piston; the volume velocity through it is the
 * radiated flow that spl() sums.
 *  baffle (default): Beranek's analogous circuit for a piston in an infinite
 *    baffle (thesis eq. 31-34), arranged as eq. 60:
 *      Z = j w M1 || (R2 + (R1 || 1/(j w C1)))
 *      M1 = 8 rho/(3 pi^2 a), R1 = 0.4410 rho c/(pi a^2), R2 = rho c/(pi a^2), C1 = 5.94 a^3/(rho c^2)
 *  tube: the same circuit for the end of a long tube (eq. 35-38):
 *      M1 = 0.6133 rho/(pi a), R1 = 0.5045 rho c/(pi a^2), R2 = rho c/(pi a^2), C1 = 0.55 pi^2 a^3/(rho c^2)
 *  exact: the baffled piston, Z = rho c/(pi a^2) [1 - J1(2ka)/(ka) + j H1(2ka)/(ka)].
 * x=, y=: where its centre sits on the baffle, for spl() off axis and for
 * sources at different places.
 * enclosure=NAME [face=...]: a piston on the body of a `.model NAME
 * enclosure` card (elements/body.c) instead: its impedance the self term of
 * the body's radiation impedance matrix, solved with every radiator on that
 * body (their mutual terms stamped by the body's coupling element,
 * elements/radcouple.c), its sound the body's field. Group delays there
 * come from the phase over the sweep (no frequency derivative: the table
 * holds the sweep's points only). */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "../util/memo.h"
#include "../util/specfun.h"
#include "../util/xalloc.h"
#include <stdlib.h>
#include "body.h"
#include "impedance.h"
#include "zfeafield.h"

enum { P_A, P_MODEL, P_X, P_Y, P_ENCL, P_FACE };
static const ms_param params[] = {
    {"a", P_A, MS_P_REAL, "m", "piston radius", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 0.0001, .hi = 1},
    {"model", P_MODEL, MS_P_WORD, "", "baffle (default), tube or exact", -1, 0, 0},
    {"x", P_X, MS_P_REAL, "m", "position of the centre on the baffle, across the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {"y", P_Y, MS_P_REAL, "m", "position of the centre on the baffle, out of the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {"enclosure", P_ENCL, MS_P_MODEL, "", "name of an enclosure .model the piston sits on (instead of a baffle)", -1, 0,
     0, .model_type = &el_model_enclosure},
    {"face", P_FACE, MS_P_WORD, "", "its face of the enclosure: front (default), back, left, right, top, bottom; "
     "on a mesh, its physical surface", -1, 0, 0},
    {0},
};

enum { M_BAFFLE, M_TUBE, M_EXACT };

static int model(const ms_elem *e)
{
    const char *m = ms_sval(e, P_MODEL);
    if (!m || !strcmp(m, "baffle")) return M_BAFFLE;
    if (!strcmp(m, "tube")) return M_TUBE;
    if (!strcmp(m, "exact")) return M_EXACT;
    return -1;
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_ENCL] && e->given[P_MODEL]) {
        ms_error(dg, ms_ploc(e, P_MODEL), "radiator '%s': model= is the load of a piston in a baffle or a tube; on "
                 "enclosure '%s' the load is the enclosure's", e->name, ms_sval(e, P_ENCL));
        return MS_ERR_INPUT;
    }
    if (e->given[P_FACE] && !e->given[P_ENCL]) {
        ms_error(dg, ms_ploc(e, P_FACE), "radiator '%s': face= places it on an enclosure, and it names none (enclosure=)",
                 e->name);
        return MS_ERR_INPUT;
    }
    if (model(e) < 0) {
        ms_error(dg, ms_ploc(e, P_MODEL), "radiator '%s': unknown model '%s' (baffle, tube or exact)", e->name,
                 ms_sval(e, P_MODEL));
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

/* The lumped networks' mass, resistance and compliance (baffled or free). */
static void network(double a, int mdl, double rho, double c, double *M1, double *R1, double *C1)
{
    double z0 = rho * c / (M_PI * a * a);
    if (mdl == M_BAFFLE) {
        *M1 = 8 * rho / (3 * M_PI * M_PI * a);
        *R1 = 0.4410 * z0;
        *C1 = 5.94 * a * a * a / (rho * c * c);
    } else {
        *M1 = 0.6133 * rho / (M_PI * a);
        *R1 = 0.5045 * z0;
        *C1 = 0.55 * M_PI * M_PI * a * a * a / (rho * c * c);
    }
}

static double complex radiator_z(double a, int mdl, double rho, double c, double w)
{
    double S = M_PI * a * a, z0 = rho * c / S;
    if (mdl == M_EXACT) {
        double ka = w / c * a;
        if (ka < 1e-4)   /* series limits, avoiding 0/0: R ~ (ka)^2/2, X ~ 8ka/(3 pi) */
            return z0 * (ka * ka / 2 + I * 8 * ka / (3 * M_PI));
        return z0 * (1 - j1(2 * ka) / ka + I * ms_struve_h1(2 * ka) / ka);
    }
    double M1, R1, C1;
    network(a, mdl, rho, c, &M1, &R1, &C1);
    double complex zc = el_recip(I * w * C1);
    return el_par(I * w * M1, z0 + el_par(R1, zc));
}

/* The impedance is a function of its five inputs alone, and a stepped run
 * asks each variant for the same radii, medium and frequencies: the values
 * are kept per thread, by the inputs' bits (util/memo.h). In 2^10 sets of
 * two slots, the 600 keys of three radii at 200 points leave about 50 a
 * variant to be computed again (those of the sets that three keys share). */
#define ZMEMO_LG 10
static _Thread_local MS_MEMO_TABLE(ZMEMO_LG) memo;

double complex el_radiator_z(double a, int mdl, double rho, double c, double w)
{
    const uint64_t key[MS_MEMO_KEYS] = {ms_memo_bits(w), ms_memo_bits(a), ms_memo_bits(rho), ms_memo_bits(c),
                                        (uint64_t)mdl};
    int hit;
    ms_memo_slot *m = ms_memo_find(memo.slot, memo.older, ZMEMO_LG, key, &hit);
    if (!hit) m->z = radiator_z(a, mdl, rho, c, w);
    return m->z;
}

/* dZ/domega of el_radiator_z. Exact: with x = 2ka, d/dx[J1(x)/x] = -J2(x)/x
 * and d/dx[H1(x)/x] = (x H0(x) - 2 H1(x))/x^2 (H1' = H0 - H1/x). The
 * circuits: d(a || b) with a = j w M1, b = Z0 + (R1 || 1/(j w C1)). */
static double complex dz_radiator(double a, int mdl, double rho, double c, double w)
{
    double S = M_PI * a * a, z0 = rho * c / S;
    if (mdl == M_EXACT) {
        double x = 2 * w / c * a, dx = 2 * a / c;
        if (x < 2e-4) return z0 * dx * (x / 4 + I * 4 / (3 * M_PI));   /* the series limits' slopes */
        double dj = -jn(2, x) / x, dh = (x * ms_struve_h0(x) - 2 * ms_struve_h1(x)) / (x * x);
        return z0 * dx * (-2 * dj + 2 * I * dh);   /* Z = z0 (1 - 2 J1(x)/x + 2j H1(x)/x) */
    }
    double M1, R1, C1;
    network(a, mdl, rho, c, &M1, &R1, &C1);
    double complex zc = 1.0 / (I * w * C1), dzc = -zc / w;
    double complex b = z0 + el_par(R1, zc), db = el_dpar(R1, zc, 0, dzc);
    return el_dpar(I * w * M1, b, I * M1, db);
}

/* On a body: the body and this radiator's source index in it. */
typedef struct onbody { const el_body *b; int j; } onbody;

int el_radiator_place(const ms_elem *e, el_place *out)
{
    if (e->type != &el_radiator || !e->given[P_ENCL]) return -1;
    *out = (el_place){ms_sval(e, P_ENCL), e->p[P_A], e->p[P_X], e->p[P_Y], e->given[P_X], e->given[P_Y],
                      e->given[P_FACE] ? ms_sval(e, P_FACE) : NULL, e->loc, *ms_ploc(e, P_A), *ms_ploc(e, P_X), *ms_ploc(e, P_Y),
                      *ms_ploc(e, P_FACE)};
    return 0;
}

int el_radiator_body_model(const ms_delem *de)
{
    return de->e.type == &el_radiator && de->e.given[P_ENCL] ? *ms_delem_ref(de, P_ENCL) : -1;
}

int el_radiator_source(const ms_elem *e, const el_body **b)
{
    const onbody *o = e->type == &el_radiator ? e->priv : NULL;
    if (!o) return -1;
    *b = o->b;
    return o->j;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    if (!e->given[P_ENCL]) return MS_OK;
    const el_body *b = el_body_solve(pp, ms_sval(e, P_ENCL), &e->loc);
    if (!b) return MS_ERR_INPUT;
    onbody *o = ms_xmalloc(sizeof *o);
    *o = (onbody){b, el_body_index(b, e)};
    e->priv = o;
    return MS_OK;
}

static void destroy(ms_elem *e) { ms_free(e->priv); }

static int field_p(const ms_elem *e, const ms_sol *s, const double at[3], double complex *h)
{
    const onbody *o = e->priv;
    if (!o) return -1;
    el_body_pressure(o->b, s->k, o->j, at, h);
    return 0;
}

static int field_far(const ms_elem *e, const ms_sol *s, const double dir[3], double complex *h)
{
    const onbody *o = e->priv;
    if (!o) return -1;
    el_body_far(o->b, s->k, o->j, dir, h);
    return 0;
}

static int field_w(const ms_elem *e, const ms_elem *other, const ms_sol *s, double complex *w)
{
    const onbody *o = e->priv, *q = other->type == &el_radiator ? other->priv : NULL;
    if (o && (other->type->flags & MS_EF_FEA)) return el_zfea_field_w_to(other, o->b, o->j, s, w);   /* a diaphragm on it */
    if (!o || !q || o->b != q->b) return -1;
    *w = el_body_w(o->b, s->k)[o->j * el_body_count(o->b) + q->j];
    return 0;
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    if (e->priv) return -1;
    el_z_dload(e, s, dz_radiator(e->p[P_A], model(e), e->med->rho, e->med->c, w));
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    const onbody *o = e->priv;
    if (o) {
        el_z_load(e, s, el_body_z(o->b, pt)[o->j * el_body_count(o->b) + o->j]);
        return;
    }
    el_z_load(e, s, el_radiator_z(e->p[P_A], model(e), e->med->rho, e->med->c, w));
}

/* i: the radiated volume velocity; a, x, y: the piston's radius and position,
 * for spl()'s directivity and path lengths. */
static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "the volume velocity it radiates"},
    {MS_EQ_A, NULL, "a="},
    {MS_EQ_RADIUS, NULL, "a="},
    {MS_EQ_AREA, NULL, "pi a^2"},
    {MS_EQ_X, NULL, "x= (0: not given)"},
    {MS_EQ_Y, NULL, "y= (0: not given)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    switch (q) {
    case MS_EQ_A: case MS_EQ_RADIUS: *out = e->p[P_A]; break;
    case MS_EQ_AREA: *out = M_PI * e->p[P_A] * e->p[P_A]; break;
    case MS_EQ_X: *out = e->given[P_X] ? e->p[P_X] : 0; break;
    case MS_EQ_Y: *out = e->given[P_Y] ? e->p[P_Y] : 0; break;
    default: return el_probe_branch(e, s, q, out);
    }
    return 0;
}

const ms_elem_type el_radiator = {
    .name = "radiator", .prefix = "YRADIATOR", .flags = MS_EF_RADIATOR, .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "radiation impedance of a piston (baffle, tube end, exact)", .check = check,
    .derive = derive, .destroy = destroy, .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .field_p = field_p, .field_far = field_far, .field_w = field_w,
};
