#include "check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"


int fea_check_extent(const fea_model *fm, ms_diag *dg, const ms_loc *loc)
{
    if (fm->scale_given || !fm->mesh.ne) return 0;
    double lo[3], hi[3], span = 0;
    fea_mesh_bbox(&fm->mesh, lo, hi);
    for (int k = 0; k < 3; k++) if (hi[k] - lo[k] > span) span = hi[k] - lo[k];
    if (span >= 5e-4 && span <= 2) return 0;
    /* the units a mesh is commonly written in, largest first */
    static const struct { double m; const char *name, *scale; } units[] = {
        {25.4e-3, "inches", "25.4m"}, {1e-2, "centimetres", "10m"}, {1e-3, "millimetres", "1m"}, {1e-6, "micrometres", "1u"},
    };
    char hint[160] = "give scale=, the length of one of the file's units in metres";
    for (size_t u = sizeof units / sizeof units[0]; u-- > 0;) {
        double s = span * units[u].m;
        if (span > 2 && s >= 5e-4 && s <= 2) {   /* the smallest unit that makes it a diaphragm: mm before inches */
            snprintf(hint, sizeof hint, "written in %s? scale=%s reads it so (scale= is the length of one of the "
                     "file's units, in m)", units[u].name, units[u].scale);
            break;
        }
    }
    ms_error(dg, loc, "model '%s': the mesh spans %.4g m (x %.4g to %.4g, y %.4g to %.4g, z %.4g to %.4g, its "
             "coordinates read as metres), outside a diaphragm's 0.5 mm to 2 m: %s; scale=1 says it is in metres",
             fm->card.name, span, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], hint);
    return -1;
}

/* The groups an element is in, for a message ("'a', 'b'" or "no group"). */
static void groups_of(const fea_mesh *m, int e, char *buf, size_t cap)
{
    buf[0] = 0;
    for (int s = 0; s < m->nset; s++) {
        const fea_set *st = m->set[s];
        if (st->kind != FEA_SET_ELEMS) continue;
        for (int i = 0; i < st->n; i++)
            if (st->items[i] == e) {
                size_t l = strlen(buf);
                snprintf(buf + l, cap - l, "%s'%s'", l ? ", " : "", st->name);
                break;
            }
    }
    if (!buf[0]) snprintf(buf, cap, "no group");
}

typedef struct ekey { int v[4]; int e; } ekey;
static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }
static int cmp_ekey(const void *a, const void *b)
{
    const ekey *p = a, *q = b;
    for (int i = 0; i < 4; i++) if (p->v[i] != q->v[i]) return p->v[i] < q->v[i] ? -1 : 1;
    return p->e - q->e;
}

int fea_check_duplicates(const fea_model *fm, ms_diag *dg, const ms_loc *loc)
{
    const fea_mesh *m = &fm->mesh;
    ekey *k = ms_xmalloc(sizeof *k * (size_t)(m->ne ? m->ne : 1));
    for (int e = 0; e < m->ne; e++) {
        for (int i = 0; i < 4; i++) k[e].v[i] = m->conn[4 * e + i];
        qsort(k[e].v, 4, sizeof(int), cmp_int);
        k[e].e = e;
    }
    qsort(k, (size_t)m->ne, sizeof *k, cmp_ekey);
    int rc = 0, ndup = 0, a = -1, b = -1;
    for (int i = 1; i < m->ne; i++)
        if (!memcmp(k[i].v, k[i - 1].v, sizeof k[i].v)) {
            if (!ndup++) a = k[i - 1].e, b = k[i].e;
        }
    ms_free(k);
    if (ndup) {
        char ga[200], gb[200];
        groups_of(m, a, ga, sizeof ga);
        groups_of(m, b, gb, sizeof gb);
        ms_error(dg, loc, "model '%s': elements %d (in %s) and %d (in %s) lie on the same nodes, and %d more pairs "
                 "like them: the mesh holds a surface twice (two surfaces meshed over each other, or physical groups "
                 "that overlap in different entities): mesh each surface once and put it in every group it belongs to",
                 fm->card.name, a + 1, ga, b + 1, gb, ndup - 1);
        rc = -1;
    }
    return rc;
}

/* Each node of the set: held along z (its Uz among the fixed DOFs)? */
static int count_held(const fea_model *fm, const fea_set *set, const fea_fix *fx, int nfix, int *total, char *who,
                      size_t cap)
{
    int *nodes, n = fea_set_nodes(&fm->mesh, set, &nodes), held = 0;
    char *mark = ms_xcalloc((size_t)(fm->mesh.nn ? fm->mesh.nn : 1), 1);
    who[0] = 0;
    for (int f = 0; f < nfix; f++) {
        if (!(fx[f].dofs & 4u)) continue;
        int *fn, k = fea_set_nodes(&fm->mesh, fx[f].set, &fn), hit = 0;
        for (int i = 0; i < k; i++) mark[fn[i]] |= 1;
        for (int i = 0, j = 0; i < n && j < k;) {   /* both sorted */
            if (nodes[i] == fn[j]) { hit = 1; break; }
            if (nodes[i] < fn[j]) i++; else j++;
        }
        if (hit) {
            size_t l = strlen(who);
            snprintf(who + l, cap - l, "%sfix=%s", l ? ", " : "", fm->fix[f].group);
        }
        ms_free(fn);
    }
    for (int i = 0; i < n; i++) held += mark[nodes[i]] != 0;
    ms_free(mark);
    ms_free(nodes);
    *total = n;
    return held;
}

int fea_check_drive(const fea_model *fm, const fea_set *drive, const fea_set *rad, ms_diag *dg, const ms_loc *loc)
{
    fea_fix fx[16];
    for (int i = 0; i < fm->nfix; i++) {
        fx[i].set = fea_mesh_find_set(&fm->mesh, fm->fix[i].group);
        fx[i].dofs = fm->fix[i].dofs;
        if (!fx[i].set) return 0;   /* reported where the sets are looked up */
    }
    char who[400];
    int total;
    if (drive) {
        int held = count_held(fm, drive, fx, fm->nfix, &total, who, sizeof who);
        if (total && held == total) {
            ms_error(dg, loc, "model '%s': drive=%s lies where %s holds it along z (all of its %d nodes): the force "
                     "would act on nothing; drive a group that can move", fm->card.name, fm->drive, who, total);
            return -1;
        }
        if (held && drive->kind != FEA_SET_ELEMS)   /* a pressure's share at a support is its reaction, as meant */
            ms_warning(dg, loc, "model '%s': %d of the %d nodes of drive=%s are held along z by %s: their share of the "
                       "force is lost", fm->card.name, held, total, fm->drive, who);
    }
    if (rad) {
        int held = count_held(fm, rad, fx, fm->nfix, &total, who, sizeof who);
        if (total && held == total) {
            ms_error(dg, loc, "model '%s': radiate=%s cannot move: %s holds all of its %d nodes along z", fm->card.name,
                     fm->radiate, who, total);
            return -1;
        }
    }
    return 0;
}

/* The element's longest side. */
static double longest(const fea_mesh *m, int e)
{
    int nn = m->conn[4 * e + 3] < 0 ? 3 : 4;
    double h = 0;
    for (int k = 0; k < nn; k++) {
        const double *a = m->xyz + 3 * m->conn[4 * e + k], *b = m->xyz + 3 * m->conn[4 * e + (k + 1) % nn];
        double l = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        if (l > h) h = l;
    }
    return h;
}

void fea_check_resolution(const fea_model *fm, double fmax, ms_diag *dg, const ms_loc *loc)
{
    const fea_mesh *m = &fm->mesh;
    if (!(fmax > 0) || !m->ne) return;
    int nmat = 2 + fm->ngmat;
    double *lam = ms_xmalloc(sizeof(double) * (size_t)nmat), w = 2 * M_PI * fmax;
    for (int r = 0; r < nmat; r++) {
        double D, mu;
        fea_material_bending(&fm->mat[r], &D, &mu);
        if (fm->mat[r].visco && fm->visco.kind) D *= cabs(fea_visco_kappa(&fm->visco, fmax));
        lam[r] = 2 * M_PI * pow(D / mu, 0.25) / sqrt(w);   /* the flat plate's bending wave */
    }
    double worst = INFINITY, hw = 0;
    int we = -1;
    for (int e = 0; e < m->ne; e++) {
        int r = m->reg[e] < nmat ? m->reg[e] : 0;
        double h = longest(m, e), per = lam[r] / h;
        if (per < worst) { worst = per; we = e; hw = h; }
    }
    if (worst < 3) {
        int r = m->reg[we] < nmat ? m->reg[we] : 0;
        char where[220];
        if (r >= 2) snprintf(where, sizeof where, "group '%s'", fm->gmat[r - 2].group);
        else snprintf(where, sizeof where, "the %s", r == 1 ? "coil" : "film");
        char high[48];   /* 250/N^2 %: bench/fea/resolution.py, a simply supported plate against Navier */
        if (worst >= 2) snprintf(high, sizeof high, "about %.0f %%", 250 / (worst * worst));
        else snprintf(high, sizeof high, "more than 60 %%");
        ms_warning(dg, loc, "model '%s': the mesh is coarse for the sweep's top frequency, %.6g Hz: the bending wave is "
                   "%.3g mm long there in %s and its elements reach %.3g mm, %.2g a wavelength, where a flat plate's "
                   "modes come out %s high (28 %% at 3 a wavelength, 7 %% at 6): refine the mesh, "
                   "or end the sweep lower", fm->card.name, fmax, 1e3 * lam[r], where, 1e3 * hw, worst, high);
    }
    ms_free(lam);
}

void fea_check_basis(const fea_model *fm, double ftop_modes, double fmax, ms_diag *dg, const ms_loc *loc)
{
    if (!(fmax > 0) || ftop_modes >= 1.25 * fmax) return;
    char why[96];
    if (fm->nmodes) snprintf(why, sizeof why, "nmodes=%d", fm->nmodes);
    else snprintf(why, sizeof why, "modesfactor=%g", fm->modes_factor);
    ms_warning(dg, loc, "model '%s': the modal basis (%s) reaches %.6g Hz, too little for the sweep's top, %.6g Hz: "
               "near and above the basis's top the left-out modes count only as a static residual, which misses "
               "their resonances (121 %% off at the top of a microspeaker's sweep with its basis just there, 1.7 %% "
               "with 1.25 times it): let the basis reach 1.25 times the top or more (without nmodes=, every mode "
               "below modesfactor x ftop, by default 40 kHz, is summed)", fm->card.name, why, ftop_modes, fmax);
}
