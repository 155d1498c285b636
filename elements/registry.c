#include "registry.h"
#include <math.h>
#include <string.h>
#include <strings.h>

/* Every element type, in the manual's order: X(NAME) for the el_NAME that
 * its file defines. A new type is its file and one line here. */
#define EL_TYPES(X) \
    X(resistor) X(capacitor) X(inductor) X(mutual) X(vsource) X(isource) \
    X(vcvs) X(cccs) X(vccs) X(ccvs) X(gyrator) X(transformer) X(cavity) X(port) \
    X(tube) X(slit) X(perforate) X(screen) X(radiator) X(waveguide) X(horn) X(driver) X(passive) \
    X(zfea) X(zfea2) X(table) X(frd) \
    X(tline) X(ltra) X(rlgc)
#define EL_DECLARE(n) extern const ms_elem_type el_##n;
#define EL_ENTRY(n) &el_##n,
EL_TYPES(EL_DECLARE)
const ms_elem_type *const el_types[] = {EL_TYPES(EL_ENTRY) NULL};

const ms_model_type *const el_model_types[] = {&el_model_shell63, &el_model_r, &el_model_c, &el_model_l, &el_model_ltra,
                                               &el_model_w, &el_model_enclosure, NULL};

const ms_model_type *el_model_lookup(const char *name)
{
    if (!strcasecmp(name, "res")) return &el_model_r;   /* ngspice's (and LTspice's) other name of R */
    for (int i = 0; el_model_types[i]; i++)
        if (!strcasecmp(el_model_types[i]->name, name)) return el_model_types[i];
    return NULL;
}

const ms_elem_type *el_lookup(const char *word)
{
    for (int i = 0; el_types[i]; i++) {
        const char *p = el_types[i]->prefix;
        if (strlen(p) == 1) {
            if (strncasecmp(word, p, 1) == 0 && word[0] != 'y' && word[0] != 'Y') return el_types[i];
        } else if (!strcasecmp(word, p))
            return el_types[i];
    }
    return NULL;
}

void el_reserve_branch(ms_stamp *s, int np, int nm, int br, int *slots)
{
    slots[0] = ms_stamp_reserve(s, ms_unk(np), br);
    slots[1] = ms_stamp_reserve(s, ms_unk(nm), br);
    slots[2] = ms_stamp_reserve(s, br, ms_unk(np));
    slots[3] = ms_stamp_reserve(s, br, ms_unk(nm));
}

int el_dload_none(const ms_elem *e, ms_stamp *s, double omega, int k) { return 0; }

int el_dload_closed(const ms_elem *e, ms_stamp *s, double omega, int k)
{
    ms_stamp own = {0}, *t = s->scratch;
    if (!t) { ms_stamp_alloc(&own, s->pat); t = &own; }
    static const double wt[4] = {1.0 / 12, -8.0 / 12, 8.0 / 12, -1.0 / 12}, at[4] = {-2, -1, 1, 2};
    double h = 1e-4 * (omega > 0 ? omega : 1);
    int n = e->type->nslot;
    for (int q = 0; q < 4; q++) {
        for (int j = 0; j < n; j++) if (e->slot[j] >= 0) t->Ax[s->pat->pos[e->slot[j]]] = 0;
        e->type->ac_load(e, t, omega + at[q] * h, k);
        for (int j = 0; j < n; j++) {
            int pos = e->slot[j] >= 0 ? s->pat->pos[e->slot[j]] : -1, first = pos >= 0;
            for (int i = 0; i < j && first; i++) first = !(e->slot[i] >= 0 && s->pat->pos[e->slot[i]] == pos);
            if (first) s->Ax[pos] += wt[q] * t->Ax[pos] / h;   /* each matrix entry once, however many slots */
        }
    }
    if (t == &own) ms_stamp_release(&own);
    return 0;
}

void el_reserve_cpar(ms_stamp *s, const ms_elem *e, int given, int *slots)
{
    if (given) ms_stamp_reserve4(s, ms_unk(e->node[0]), ms_unk(e->node[1]), slots);
    else slots[0] = slots[1] = slots[2] = slots[3] = -1;
}

void el_load_cpar(ms_stamp *s, const int *slots, double omega, double cpar)
{
    ms_stamp_y4(s, slots, I * omega * cpar);   /* slots of -1 load nothing */
}

void el_dload_cpar(ms_stamp *s, const int *slots, double cpar) { ms_stamp_y4(s, slots, I * cpar); }

int el_edges_vdef(const ms_elem *e, ms_edge *out)
{
    out[0] = (ms_edge){e->node[0], e->node[1], MS_E_VDEF};
    return 1;
}

int el_edges_idef(const ms_elem *e, ms_edge *out)
{
    out[0] = (ms_edge){e->node[0], e->node[1], MS_E_IDEF};
    return 1;
}

int el_edges_twoport(const ms_elem *e, ms_edge *out)
{
    out[0] = (ms_edge){e->node[0], e->node[1], MS_E_CONDUCT};
    out[1] = (ms_edge){e->node[2], e->node[3], MS_E_CONDUCT};
    return 2;
}

int el_probe_duct(const ms_elem *e, const ms_sol *s, int q, double complex *out, double area)
{
    switch (q) {
    case MS_EQ_RADIUS: *out = sqrt(area / M_PI); return 0;   /* of the open area (its near field) */
    case MS_EQ_AREA: *out = area; return 0;
    case MS_EQ_U: *out = s->x[e->br[0]] / area; return 0;
    default: return el_probe_branch(e, s, q, out);
    }
}

int el_probe_branch(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = s->x[e->br[0]];
    return 0;
}

const ms_equantity el_q_current[] = {
    {MS_EQ_I, NULL, "the current into terminal 1"},
    {MS_EQ_NONE, NULL, NULL},
};

int el_either(const ms_elem *e, ms_diag *dg, int p1, int p2, const char *n1, const char *n2)
{
    if (e->given[p1] && e->given[p2]) {
        ms_error(dg, ms_ploc(e, p2), "%s '%s': give %s or %s, not both", e->type->name, e->name, n1, n2);
        return 1;
    }
    if (!e->given[p1] && !e->given[p2]) {
        ms_error(dg, &e->loc, "%s '%s' needs %s or %s", e->type->name, e->name, n1, n2);
        return 1;
    }
    return 0;
}

double el_piston_area(const ms_elem *e, int sd, int a) { return e->given[sd] ? e->p[sd] : M_PI * e->p[a] * e->p[a]; }
double el_piston_radius(const ms_elem *e, int sd, int a) { return e->given[a] ? e->p[a] : sqrt(e->p[sd] / M_PI); }
