/* YDRIVER name e+ e- front rear re= (bl= cms= rms= (mms= | mmd=) | fs= vas= two of qms= qes= qts=)
 *         (sd= | a=) [le= rle=] [model=rle|lr2|semi  l2= r2= | ke= n=] [file=FILE]
 * file= reads a driver file of another program (io/driverfile.h) once,
 * at elaboration, for the values the card leaves out.
 * A moving-coil driver, stamped directly (no hidden nodes):
 *   electrical:  v(e+,e-) = Z_E i + Bl u                     (gyrator, back-EMF)
 *   mechanical:  Bl i = (Rms + j w Mmd + 1/(j w Cms)) u + Sd (p_front - p_rear)
 *   acoustical:  U = Sd u leaves through `front` and returns through `rear`,
 *                so front and rear loads add (thesis eq. 9); free air is node 0.
 * Z_E (thesis eq. 1): model=rle (default) Re + (j w Le || R'e) (R'e = rle,
 * absent: j w Le alone); model=lr2: Re + j w Le + (j w L2 || R2);
 * model=semi: Re + Ke (j w)^n (the lossy inductance of eq. 20-21).
 * The diaphragm mass is Mmd; Mms = Mmd + 2 M1 with the low-frequency air load
 * M1 = 8 rho a^3/3 on each side (eq. 17), so a deck may give either.
 * The datasheet form gives the free-air small-signal values instead (Small):
 *   Cms = Vas/(rho c^2 Sd^2), Mms = 1/(w_s^2 Cms), Rms = w_s Mms/Qms,
 *   Bl = sqrt(w_s Mms Re/Qes), w_s = 2 pi fs, 1/Qts = 1/Qms + 1/Qes;
 * measured in free air, fs and Vas make Mms the mms= of the card.
 * With mms= (or the datasheet form), a side that a YCAVITY loads and no
 * YRADIATOR does gets M1 back inside the driver: the air the diaphragm
 * moves into a box, taken equal to its free-air load, as Small's closed-
 * and vented-box models do (Mmc = Mms; Beranek's box loading mass is of
 * that size). So the obvious deck (mms=, a radiator in front, a cavity
 * behind) has Small's fc and Qtc. A side on node 0 has no load at all: a
 * warning says what mms= then lacks (elements/box.c). */
#include <math.h>
#include <complex.h>
#include <string.h>
#include <stdio.h>
#include <stdlib.h>
#include "driver.h"
#include "box.h"
#include "../core/design.h"
#include "../io/driverfile.h"
#include "../util/xalloc.h"

enum { P_RE, P_LE, P_RLE, P_BL, P_MMS, P_MMD, P_CMS, P_RMS, P_SD, P_A, P_MODEL, P_L2, P_R2, P_KE, P_N, P_XMAX, P_PE,
       P_FILE, P_FS, P_QMS, P_QES, P_QTS, P_VAS };
static const ms_param params[] = {
    {"re", P_RE, MS_P_REAL, "ohm", "voice-coil DC resistance", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 0.01, .hi = 1000},
    {"le", P_LE, MS_P_REAL, "H", "voice-coil inductance", -1, MS_PF_GE0, 0, .lo = 1e-08, .hi = 0.1},
    {"rle", P_RLE, MS_P_REAL, "ohm", "resistance in parallel with le (eddy-current loss)", -1, MS_PF_GT0, 0, .lo = 0.01, .hi = 100000},
    {"bl", P_BL, MS_P_REAL, "T m", "force factor", -1, MS_PF_NZ, 0, .lo = 0.01, .hi = 100},
    {"mms", P_MMS, MS_P_REAL, "kg", "moving mass including the air load", -1, MS_PF_GT0, 0, .lo = 1e-07, .hi = 1},
    {"mmd", P_MMD, MS_P_REAL, "kg", "diaphragm and coil mass without air load", -1, MS_PF_GT0, 0, .lo = 1e-07, .hi = 1},
    {"cms", P_CMS, MS_P_REAL, "m/N", "suspension compliance", -1, MS_PF_GT0, 0, .lo = 1e-07, .hi = 0.1},
    {"rms", P_RMS, MS_P_REAL, "N s/m", "mechanical resistance", -1, MS_PF_GE0, 0, .lo = 1e-05, .hi = 1000},
    {"sd", P_SD, MS_P_REAL, "m^2", "effective diaphragm area", -1, MS_PF_GT0, 0, .lo = 1e-06, .hi = 1},
    {"a", P_A, MS_P_REAL, "m", "effective diaphragm radius (sd = pi a^2)", -1, MS_PF_GT0, 0, .lo = 0.0005, .hi = 0.6},
    {"model", P_MODEL, MS_P_WORD, "", "coil model: rle (default), lr2, semi", -1, 0, 0},
    {"l2", P_L2, MS_P_REAL, "H", "lr2: second inductance", -1, MS_PF_GT0, 0, .lo = 1e-08, .hi = 0.1},
    {"r2", P_R2, MS_P_REAL, "ohm", "lr2: resistance in parallel with l2", -1, MS_PF_GT0, 0, .lo = 0.01, .hi = 100000},
    {"ke", P_KE, MS_P_REAL, "ohm s^n", "semi: semi-inductance factor", -1, MS_PF_GT0, 0, .lo = 1e-05, .hi = 10},
    {"n", P_N, MS_P_REAL, "", "semi: exponent, 0 < n < 1", -1, MS_PF_GT0, 0},
    {"xmax", P_XMAX, MS_P_REAL, "m", "peak linear excursion (for xpk, vxmax, pxmax, splmax)", -1, MS_PF_GT0, 0,
     .lo = 1e-6, .hi = 0.1},
    {"pe", P_PE, MS_P_REAL, "W", "thermal power limit, dissipated in re (for splmax)", -1, MS_PF_GT0, 0, .lo = 1e-4,
     .hi = 1e4},
    {"file", P_FILE, MS_P_FILE, "", "a driver file (Hornresp, WinISD .wdr, Klippel LPM, .sdrv): the values the card "
     "leaves out", -1, 0, 0},
    {"fs", P_FS, MS_P_REAL, "Hz", "datasheet: free-air resonance", -1, MS_PF_GT0, 0, .lo = 1, .hi = 20000},
    {"qms", P_QMS, MS_P_REAL, "", "datasheet: mechanical Q at fs", -1, MS_PF_GT0, 0, .lo = 0.1, .hi = 100},
    {"qes", P_QES, MS_P_REAL, "", "datasheet: electrical Q at fs", -1, MS_PF_GT0, 0, .lo = 0.01, .hi = 100},
    {"qts", P_QTS, MS_P_REAL, "", "datasheet: total Q at fs (gives qms or qes with the other)", -1, MS_PF_GT0, 0,
     .lo = 0.01, .hi = 100},
    {"vas", P_VAS, MS_P_REAL, "m^3", "datasheet: equivalent volume of the suspension, rho c^2 Sd^2 Cms", -1, MS_PF_GT0,
     0, .lo = 1e-09, .hi = 10},
    {0},
};

int el_coil_model(const char *m)
{
    if (!m || !strcmp(m, "rle")) return EL_COIL_RLE;
    if (!strcmp(m, "lr2")) return EL_COIL_LR2;
    if (!strcmp(m, "semi")) return EL_COIL_SEMI;
    return -1;
}

static int coil_model(const ms_elem *e) { return el_coil_model(ms_sval(e, P_MODEL)); }

/* file=: the file's values where the card gives none. The card's mass (mms
 * or mmd), area (sd or a) and coil (le, rle, model and its values) each
 * replace the file's as a whole, so a card can change one of them; a card
 * in the datasheet form takes none of the file's mechanical values. */
static int file_values(const char *const *sval, const unsigned char *given, const ms_loc *ploc, ms_diag *dg,
                       double *v, const char **word)
{
    if (!given[P_FILE]) return 0;
    ms_driverfile df;
    if (ms_driverfile_read(&df, sval[P_FILE], dg, &ploc[P_FILE])) return -1;
    static const int map[MS_DF_NYD] = {
        [MS_DF_RE] = P_RE, [MS_DF_LE] = P_LE, [MS_DF_BL] = P_BL, [MS_DF_MMS] = P_MMS, [MS_DF_MMD] = P_MMD,
        [MS_DF_CMS] = P_CMS, [MS_DF_RMS] = P_RMS, [MS_DF_SD] = P_SD, [MS_DF_L2] = P_L2, [MS_DF_R2] = P_R2,
        [MS_DF_XMAX] = P_XMAX, [MS_DF_PE] = P_PE};
    int sheet = given[P_FS] || given[P_QMS] || given[P_QES] || given[P_QTS] || given[P_VAS];
    int mass = given[P_MMS] || given[P_MMD] || sheet, area = given[P_SD] || given[P_A];
    int coil = given[P_LE] || given[P_RLE] || given[P_MODEL] || given[P_L2] || given[P_R2] || given[P_KE] || given[P_N];
    for (int i = 0; i < MS_DF_NYD; i++) {
        int id = map[i];
        if (isnan(df.v[i])) continue;
        if ((mass && (id == P_MMS || id == P_MMD)) || (area && id == P_SD) ||
            (sheet && (id == P_BL || id == P_CMS || id == P_RMS)) ||
            (coil && (id == P_LE || id == P_L2 || id == P_R2)))
            continue;
        v[id] = df.v[i];
    }
    if (!isnan(v[P_L2])) word[P_MODEL] = "lr2";
    return 0;
}

static double radius(const ms_elem *e) { return el_piston_radius(e, P_SD, P_A); }
static double area(const ms_elem *e) { return el_piston_area(e, P_SD, P_A); }
static double air_load2(const ms_elem *e) { double a = radius(e); return 16.0 * e->med->rho * a * a * a / 3.0; }

/* The two ways of giving the motor and the suspension. */
static const int mech_ids[] = {P_MMS, P_MMD, P_CMS, P_RMS, P_BL};
static const char *const mech_names[] = {"mms", "mmd", "cms", "rms", "bl"};
static const int sheet_ids[] = {P_FS, P_QMS, P_QES, P_QTS, P_VAS};
static const char *const sheet_names[] = {"fs", "qms", "qes", "qts", "vas"};
static int first_given(const ms_elem *e, const int *ids)
{
    for (int i = 0; i < 5; i++)
        if (e->given[ids[i]]) return i;
    return -1;
}
static int datasheet(const ms_elem *e) { return first_given(e, sheet_ids) >= 0; }

/* The mechanical values of either form (the datasheet's by Small's relations). */
typedef struct mechvals { double mmd, mms, cms, rms, bl; } mechvals;
static void mech(const ms_elem *e, mechvals *m)
{
    const double *p = e->p;
    if (!datasheet(e)) {
        m->mmd = e->given[P_MMD] ? p[P_MMD] : p[P_MMS] - air_load2(e);
        m->mms = m->mmd + air_load2(e);
        m->cms = p[P_CMS];
        m->rms = p[P_RMS];
        m->bl = p[P_BL];
        return;
    }
    double sd = area(e), ws = 2 * M_PI * p[P_FS], rc2 = e->med->rho * e->med->c * e->med->c;
    double qms = e->given[P_QMS] ? p[P_QMS] : 1 / (1 / p[P_QTS] - 1 / p[P_QES]);
    double qes = e->given[P_QES] ? p[P_QES] : 1 / (1 / p[P_QTS] - 1 / p[P_QMS]);
    m->cms = p[P_VAS] / (rc2 * sd * sd);
    m->mms = 1 / (ws * ws * m->cms);
    m->mmd = m->mms - air_load2(e);
    m->rms = ws * m->mms / qms;
    m->bl = sqrt(ws * m->mms * p[P_RE] / qes);
}

/* What derive keeps of a variant's driver: the box loading it adds to Mmd,
 * and the values its load takes at every point (computed as they were at
 * each point: the same bits). */
typedef struct drvkeep { double add; mechvals m; double sd; el_coil coil; } drvkeep;

/* the mass the mechanical branch carries: Mmd and the box loading of derive */
static double mass(const ms_elem *e, const mechvals *m) { return m->mmd + (e->priv ? ((const drvkeep *)e->priv)->add : 0); }


/* One form or the other, complete. */
static int check_form(const ms_elem *e, ms_diag *dg)
{
    int im = first_given(e, mech_ids), is = first_given(e, sheet_ids);
    if (im >= 0 && is >= 0) {
        const ms_loc *lm = ms_ploc(e, mech_ids[im]), *ls = ms_ploc(e, sheet_ids[is]);
        int later = lm->line > ls->line || (lm->line == ls->line && lm->col > ls->col);
        ms_error(dg, later ? lm : ls, "driver '%s': %s= belongs to the mechanical form "
                 "(bl, cms, rms, mms or mmd) and %s= to the datasheet form (fs, vas, two of qms, qes, qts): give one "
                 "form", e->name, mech_names[im], sheet_names[is]);
        return 1;
    }
    if (is < 0) {
        if (im < 0) {
            ms_error(dg, &e->loc, "driver '%s' needs bl, cms, rms and mms or mmd (or the datasheet form: fs, vas and "
                     "two of qms, qes, qts)", e->name);
            return 1;
        }
        static const int need[] = {P_BL, P_CMS, P_RMS};   /* the table's order */
        int n = 0;
        for (int i = 0; i < 3; i++)
            if (!e->given[need[i]]) {
                const ms_param *q = ms_param_by_id(e->type, need[i]);
                ms_error(dg, &e->loc, "driver '%s' needs parameter '%s' (%s)", e->name, q->name, q->help);
                n++;
            }
        return n + el_either(e, dg, P_MMS, P_MMD, "mms", "mmd");
    }
    int n = 0, nq = e->given[P_QMS] + e->given[P_QES] + e->given[P_QTS];
    for (int i = 0; i < 5; i += 4)
        if (!e->given[sheet_ids[i]]) {
            ms_error(dg, &e->loc, "driver '%s' needs %s (the datasheet form: fs, vas and two of qms, qes, qts)", e->name,
                     sheet_names[i]);
            n++;
        }
    if (nq != 2) {
        ms_error(dg, nq == 3 ? ms_ploc(e, P_QTS) : &e->loc, "driver '%s': give two of qms, qes and qts (%d given)",
                 e->name, nq);
        return n + 1;
    }
    if (e->given[P_QTS] && !(e->p[P_QTS] < (e->given[P_QMS] ? e->p[P_QMS] : e->p[P_QES]))) {
        ms_error(dg, ms_ploc(e, P_QTS), "driver '%s': qts=%g must be below %s=%g (1/qts = 1/qms + 1/qes)", e->name,
                 e->p[P_QTS], e->given[P_QMS] ? "qms" : "qes", e->given[P_QMS] ? e->p[P_QMS] : e->p[P_QES]);
        n++;
    }
    return n;
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = check_form(e, dg) + el_either(e, dg, P_SD, P_A, "sd", "a");
    int m = coil_model(e);
    if (m < 0) {
        ms_error(dg, ms_ploc(e, P_MODEL), "driver '%s': unknown coil model '%s' (rle, lr2 or semi)", e->name,
                 ms_sval(e, P_MODEL));
        return MS_ERR_INPUT;
    }
    if (m == EL_COIL_LR2 && (!e->given[P_L2] || !e->given[P_R2])) {
        ms_error(dg, &e->loc, "driver '%s': model=lr2 needs l2 and r2", e->name);
        n++;
    }
    if (m == EL_COIL_SEMI && (!e->given[P_KE] || !e->given[P_N] || e->p[P_N] >= 1)) {
        ms_error(dg, &e->loc, "driver '%s': model=semi needs ke and 0 < n < 1", e->name);
        n++;
    }
    mechvals mv;
    if (!n) mech(e, &mv);
    if (!n && e->given[P_MMS] && !(mv.mmd > 0)) {
        ms_error(dg, ms_ploc(e, P_MMS), "driver '%s': mms=%g is not above the air load 16 rho a^3/3 = %g", e->name,
                 e->p[P_MMS], air_load2(e));
        n++;
    }
    if (!n && datasheet(e) && !(mv.mmd > 0)) {
        ms_error(dg, ms_ploc(e, P_FS), "driver '%s': fs, vas and the area give Mms = %g kg, not above the air load 16 rho "
                 "a^3/3 = %g kg", e->name, mv.mms, air_load2(e));
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

static el_coil coil_of(const ms_elem *e);

/* A side node loaded by a YCAVITY and by no YRADIATOR gets its air load back. */
static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    e->priv = NULL;
    int sheet = datasheet(e);
    double add = 0;
    if (e->given[P_MMS] || sheet) {
        static const char *const names[2] = {"front", "rear"};
        static const el_airload_text mms_txt = {"mms= includes", "mms", "give mmd= (the diaphragm and coil alone)"};
        static const el_airload_text sheet_txt = {"fs= and vas= (free-air values) include", "their Mms",
                                                  "give the mechanical form with mmd= (the diaphragm and coil alone)"};
        add = el_airload_back(e, pp, e->node + 2, names, air_load2(e) / 2, sheet ? &sheet_txt : &mms_txt,
                              ms_ploc(e, sheet ? P_FS : P_MMS));
    }
    drvkeep *k = ms_xmalloc(sizeof *k);
    k->add = add > 0 ? add : 0;
    mech(e, &k->m);
    k->sd = area(e);
    k->coil = coil_of(e);
    e->priv = k;
    return MS_OK;
}

static void destroy(ms_elem *e) { ms_free(e->priv); e->priv = NULL; }

/* its diaphragm between front and rear: Mms/Sd^2 and Cms Sd^2 in series */
static int lumped(const ms_elem *e, ms_lumped *out)
{
    double sd = area(e);
    mechvals m;
    mech(e, &m);
    *out = (ms_lumped){e->node[2], e->node[3], m.mms / (sd * sd), m.cms * sd * sd};
    return 0;
}

double complex el_coil_z(const el_coil *c, double w)
{
    double complex jw = I * w;
    switch (c->model) {
    case EL_COIL_LR2: return c->re + jw * c->le + jw * c->l2 * c->r2 / (c->r2 + jw * c->l2);
    case EL_COIL_SEMI: return c->re + c->ke * cpow(jw, c->n);
    default:
        if (c->rle > 0 && c->le > 0) return c->re + jw * c->le * c->rle / (c->rle + jw * c->le);
        return c->re + jw * c->le;
    }
}

/* dZ_E/domega of el_coil_z */
double complex el_coil_dz(const el_coil *c, double w)
{
    double complex jw = I * w;
    switch (c->model) {
    case EL_COIL_LR2: {
        double complex a = jw * c->l2, b = c->r2;
        return I * c->le + c->r2 * c->r2 * I * c->l2 / ((a + b) * (a + b));
    }
    case EL_COIL_SEMI: return c->ke * c->n * I * cpow(jw, c->n - 1);
    default:
        if (c->rle > 0 && c->le > 0) {
            double complex a = jw * c->le;
            return c->rle * c->rle * I * c->le / ((a + c->rle) * (a + c->rle));
        }
        return I * c->le;
    }
}

static el_coil coil_of(const ms_elem *e)
{
    const double *p = e->p;
    return (el_coil){coil_model(e), p[P_RE], e->given[P_LE] ? p[P_LE] : 0, e->given[P_RLE] ? p[P_RLE] : 0,
                     p[P_L2], p[P_R2], p[P_KE], p[P_N]};
}

static int setup(ms_elem *e, ms_stamp *s)
{
    int bi = e->br[0], bu = e->br[1];
    int fr = ms_unk(e->node[2]), rr = ms_unk(e->node[3]);
    el_reserve_branch(s, e->node[0], e->node[1], bi, e->slot);        /* KCL of i, and v(e+,e-) in row i */
    e->slot[4] = ms_stamp_reserve(s, bi, bi);                          /* -Z_E */
    e->slot[5] = ms_stamp_reserve(s, bi, bu);                          /* -Bl */
    e->slot[6] = ms_stamp_reserve(s, bu, bi);                          /* Bl */
    e->slot[7] = ms_stamp_reserve(s, bu, bu);                          /* -Z_M */
    e->slot[8] = ms_stamp_reserve(s, bu, fr);                          /* -Sd */
    e->slot[9] = ms_stamp_reserve(s, bu, rr);                          /* +Sd */
    e->slot[10] = ms_stamp_reserve(s, fr, bu);                         /* U leaves the element into front */
    e->slot[11] = ms_stamp_reserve(s, rr, bu);
    return 0;
}

/* Z_E' and Z_M' = j M - 1/(j w^2 Cms): the only entries that depend on w */
static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_coil c = coil_of(e);
    mechvals m;
    mech(e, &m);
    ms_stamp_add(s, e->slot[4], -el_coil_dz(&c, w));
    ms_stamp_add(s, e->slot[7], -(I * mass(e, &m) - 1.0 / (I * w * w * m.cms)));
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    const drvkeep *k = e->priv;
    mechvals m;
    el_coil c;
    if (k) m = k->m, c = k->coil;
    else mech(e, &m), c = coil_of(e);
    double bl = m.bl, sd = k ? k->sd : area(e);
    double complex zm = m.rms + I * w * mass(e, &m) + el_recip(I * w * m.cms);
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -el_coil_z(&c, w));
    ms_stamp_add(s, e->slot[5], -bl);
    ms_stamp_add(s, e->slot[6], bl);
    ms_stamp_add(s, e->slot[7], -zm);
    ms_stamp_add(s, e->slot[8], -sd);
    ms_stamp_add(s, e->slot[9], sd);
    ms_stamp_add(s, e->slot[10], -sd);
    ms_stamp_add(s, e->slot[11], sd);
}

/* i: coil current; u: diaphragm velocity; q: volume velocity out of front;
 * vt: the voltage across the coil terminals; re, xmax, pe: the parameters
 * (xmax and pe -1 if absent), for the loudspeaker quantities. */
static const ms_equantity quantities[] = {
    {MS_EQ_I, NULL, "the coil's current"},
    {MS_EQ_U, NULL, "the cone's velocity"},
    {MS_EQ_Q, NULL, "the cone's volume velocity, Sd u"},
    {MS_EQ_VT, NULL, "the voltage across the coil's terminals"},
    {MS_EQ_A, NULL, "the cone's radius, a piston of Sd"},
    {MS_EQ_RADIUS, NULL, "the cone's radius"},
    {MS_EQ_AREA, NULL, "Sd"},
    {MS_EQ_XVOL, NULL, "Sd xmax (-1: no xmax=)"},
    {MS_EQ_RE, NULL, "re="},
    {MS_EQ_XMAX, NULL, "xmax= (-1: not given)"},
    {MS_EQ_PE, NULL, "pe= (-1: not given)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    switch (q) {
    case MS_EQ_I: *out = s->x[e->br[0]]; break;
    case MS_EQ_U: *out = s->x[e->br[1]]; break;
    case MS_EQ_Q: *out = area(e) * s->x[e->br[1]]; break;
    case MS_EQ_VT: *out = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]); break;
    case MS_EQ_A: case MS_EQ_RADIUS: *out = radius(e); break;   /* the cone: a piston of Sd */
    case MS_EQ_AREA: *out = area(e); break;
    case MS_EQ_XVOL: *out = e->given[P_XMAX] ? area(e) * e->p[P_XMAX] : -1; break;   /* displaced at xmax */
    case MS_EQ_RE: *out = e->p[P_RE]; break;
    case MS_EQ_XMAX: *out = e->given[P_XMAX] ? e->p[P_XMAX] : -1; break;
    case MS_EQ_PE: *out = e->given[P_PE] ? e->p[P_PE] : -1; break;
    default: return -1;
    }
    return 0;
}

void el_driver_ts(const ms_elem *e, el_ts *t)
{
    double rho = e->med->rho, c = e->med->c;
    memset(t, 0, sizeof *t);
    t->re = e->p[P_RE];
    t->le = e->given[P_LE] ? e->p[P_LE] : 0;
    mechvals m;
    mech(e, &m);
    t->bl = m.bl;
    t->cms = m.cms;
    t->rms = m.rms;
    t->sd = area(e);
    t->a = radius(e);
    t->mmd = m.mmd;
    t->mms = m.mms;
    double ws = 1.0 / sqrt(t->mms * t->cms), bl2 = t->bl * t->bl, sd2 = t->sd * t->sd;
    t->fs = ws / (2 * M_PI);
    t->qms = ws * t->mms / t->rms;                    /* eq. 18 */
    t->qes = ws * t->mms * t->re / bl2;               /* eq. 19 */
    t->qts = t->qms * t->qes / (t->qms + t->qes);
    t->vas = rho * c * c * sd2 * t->cms;              /* eq. 15 */
    t->mas = t->mms / sd2;
    t->cas = t->cms * sd2;
    t->ras = t->rms / sd2;
    t->res = bl2 / t->rms;
    t->cmes = t->mms / bl2;
    t->lces = t->cms * bl2;
    t->rat = t->ras + bl2 / (t->re * sd2);
    t->rmt = t->rms + bl2 / t->re;
    t->eta0 = rho / (2 * M_PI * c) * bl2 * sd2 / (t->re * t->mms * t->mms);   /* eq. 74, |G| = 1 */
    double p1v = rho * t->bl / (2 * M_PI * t->sd * t->re * t->mas);           /* Pa at 1 m, 1 V, eq. 72 */
    t->spl_1v = 20 * log10(p1v / 20e-6);
    t->spl_1w = t->spl_1v + 20 * log10(sqrt(t->re));
}

double el_driver_xmax(const ms_elem *e) { return e->given[P_XMAX] ? e->p[P_XMAX] : 0; }

void el_driver_card(FILE *f, const ms_elem *e, const char *name, const char *nodes)
{
    mechvals m;
    mech(e, &m);
    const double *p = e->p;
    fprintf(f, "YDRIVER %s %s re=%.10g bl=%.10g cms=%.10g rms=%.10g mms=%.10g sd=%.10g", name, nodes, p[P_RE], m.bl,
            m.cms, m.rms, m.mms, area(e));
    if (e->given[P_LE]) fprintf(f, " le=%.10g", p[P_LE]);
    if (e->given[P_RLE]) fprintf(f, " rle=%.10g", p[P_RLE]);
    int cm = coil_model(e);
    if (cm == EL_COIL_LR2) fprintf(f, " model=lr2 l2=%.10g r2=%.10g", p[P_L2], p[P_R2]);
    if (cm == EL_COIL_SEMI) fprintf(f, " model=semi ke=%.10g n=%.10g", p[P_KE], p[P_N]);
    if (e->given[P_XMAX]) fprintf(f, " xmax=%.10g", p[P_XMAX]);
    if (e->given[P_PE]) fprintf(f, " pe=%.10g", p[P_PE]);
    fputc('\n', f);
}

const ms_elem_type el_driver = {
    .name = "driver", .prefix = "YDRIVER", .flags = MS_EF_DRIVER, .nterm = 4, .nbr = 2, .params = params, .nslot = 12, .nedge = 2,
    .help = "moving-coil driver from Thiele-Small parameters", .file_values = file_values, .check = check, .derive = derive,
    .destroy = destroy, .setup = setup,
    .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .edges = el_edges_twoport, .lumped = lumped,
};
