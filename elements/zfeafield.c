/* A YZFEA's own sound field (zfeafield.h). The surface's velocity is a
 * sum of a few vectors (the modes its ports' loads move and their static
 * residuals, fea_model_surface): each is one source of a Rayleigh model
 * built once per table, and a solved point's field is their sum with the
 * coefficients of the element's forces there:
 *   v(node) = j w sum_j sum_b coef_jb(f) uz_b(node) F_j.
 * The surface's nodes are projected on the baffle's plane and the velocity
 * along its normal is each node's axial one: exact for a flat diaphragm,
 * and for a dome or a roll whose height is small beside the wavelength.
 * The listening frame: the FEA mesh's origin, +z the side the surface's
 * normals face (the mesh turned half round x where they face -z). The
 * circuit's phasors are RMS, the field library's peak: the pressures are
 * linear in them alike, the power of RMS amplitudes is twice the library's. */
#include "zfeafield.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../core/design.h"
#include "../core/quantity.h"
#include "../field/rayleigh.h"
#include "../util/xalloc.h"

typedef struct el_zfea_field {
    fld_model *ray;             /* one source per basis vector */
    const fea_surface *sf;      /* the table's */
    double sign;                /* +1, or -1: the mesh turned half round x */
    double radius;
} el_zfea_field;

void el_zfea_field_free(void *p)
{
    el_zfea_field *f = p;
    if (!f) return;
    fld_model_free(f->ray);
    free(f);
}

/* an output of the design radiates e */
static int radiated(const ms_elem *e, const ms_prep *pp)
{
    const ms_design *d = pp->v->d;
    for (int i = 0; i < d->prints.n; i++) {
        const ms_print *p = d->prints.v[i];
        for (int j = 0; j < p->nelem; j++)
            if (p->elems[j] == e->index) return 1;
    }
    return 0;
}

static el_zfea_field *build(const fea_surface *sf, const ms_medium *med, const ms_elem *e, ms_diag *dg)
{
    double nz = 0;   /* the surface's orientation: the sum of its elements' projected areas */
    for (int i = 0; i < sf->ne; i++) {
        const int *c = sf->conn + 4 * i;
        int nv = c[3] < 0 ? 3 : 4;
        for (int a = 0; a < nv; a++) {
            const double *p = sf->xyz + 3 * c[a], *q = sf->xyz + 3 * c[(a + 1) % nv];
            nz += 0.5 * (p[0] * q[1] - q[0] * p[1]);
        }
    }
    double sign = nz < 0 ? -1 : 1;
    fld_mesh m = {0};
    for (int i = 0; i < sf->nn; i++) fld_mesh_add_node(&m, sf->xyz[3 * i], sign * sf->xyz[3 * i + 1], 0);
    double radius = 0;
    for (int i = 0; i < sf->nn; i++) radius = fmax(radius, hypot(sf->xyz[3 * i], sf->xyz[3 * i + 1]));
    for (int i = 0; i < sf->ne; i++) {
        const int *c = sf->conn + 4 * i;
        int nv = c[3] < 0 ? 3 : 4;
        double a2 = 0, l2 = 0;   /* the projected facet's signed area, its size */
        for (int a = 0; a < nv; a++) {
            const double *p = m.xyz + 3 * c[a], *q = m.xyz + 3 * c[(a + 1) % nv];
            a2 += p[0] * q[1] - q[0] * p[1];
            l2 = fmax(l2, (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]));
        }
        if (fabs(a2) <= 1e-9 * l2) continue;   /* a wall along the axis: no area in the baffle's plane */
        if (a2 > 0) fld_mesh_add_facet(&m, c[0], c[1], c[2], nv == 4 ? c[3] : -1, 1);
        else if (nv == 4) fld_mesh_add_facet(&m, c[3], c[2], c[1], c[0], 1);
        else fld_mesh_add_facet(&m, c[2], c[1], c[0], -1, 1);
    }
    fld_source *src = ms_xmalloc(sizeof *src * (size_t)(sf->nb ? sf->nb : 1));
    double complex *vn = ms_xmalloc(sizeof *vn * (size_t)(sf->nb ? sf->nb : 1) * (size_t)(sf->nn ? sf->nn : 1));
    for (int b = 0; b < sf->nb; b++) {
        for (int i = 0; i < sf->nn; i++) vn[(size_t)b * sf->nn + i] = sign * sf->uz[(size_t)b * sf->nn + i];
        src[b] = (fld_source){1, vn + (size_t)b * sf->nn};
    }
    char err[256];
    fld_model *ray = fld_rayleigh_new(&m, src, sf->nb, (fld_medium){med->rho, med->c}, err, sizeof err);
    free(src);
    free(vn);
    fld_mesh_free(&m);
    if (!ray) {
        ms_error(dg, &e->loc, "%s '%s': its surface's field: %s", e->type->prefix, e->name, err);
        return NULL;
    }
    el_zfea_field *f = ms_xcalloc(1, sizeof *f);
    f->ray = ray;
    f->sf = sf;
    f->sign = sign;
    f->radius = radius;
    return f;
}

int el_zfea_field_derive(ms_elem *e, const ms_prep *pp, int model_id)
{
    el_zfea_priv *pv = e->priv;
    if (!radiated(e, pp)) return 0;
    if (e->med->fullspace) {
        ms_error(pp->d, &e->loc, "%s '%s' radiates its own field from an infinite baffle (the Rayleigh integral), "
                 "and .options space=full puts the circuit's radiators in free space: radiate it as a piston (a "
                 "YRADIATOR on its surface port) or leave space=full out", e->type->prefix, e->name);
        return -1;
    }
    if (!pv->t->field) {
        const fea_surface *sf = el_shell63_surface(pp, e->sval[model_id], pv->t, &e->loc);
        if (!sf) return -1;
        pv->t->field = build(sf, e->med, e, pp->d);
        if (!pv->t->field) return -1;
    }
    pv->fld = pv->t->field;
    return 0;
}

/* the basis vectors' velocity amplitudes at the solved point; the surface's
 * volume velocity into *q */
static double complex *amplitudes(const ms_elem *e, const ms_sol *s, double complex *q)
{
    const el_zfea_priv *pv = e->priv;
    const fea_surface *sf = pv->fld->sf;
    double complex F[2];
    pv->forces(e, s, F);
    const double complex *y = pv->t->ports.y + (size_t)s->k * 4;
    *q = pv->t->area * (y[2] * F[0] + y[3] * F[1]);
    double complex *a = ms_xmalloc(sizeof *a * (size_t)(sf->nb ? sf->nb : 1));
    for (int b = 0; b < sf->nb; b++) {
        double complex v = 0;
        for (int j = 0; j < sf->nl; j++) v += sf->coef[((size_t)s->k * sf->nl + j) * sf->nb + b] * F[j];
        a[b] = I * s->omega * v;
    }
    return a;
}

int el_zfea_field_probe(const ms_elem *e, const ms_sol *s, const char *q, double complex *out)
{
    const el_zfea_priv *pv = e->priv;
    if (!pv) return -1;
    if (!strcmp(q, "a") && pv->fld) { *out = pv->fld->radius; return 0; }
    if (strcmp(q, "q") || !s->x) return -1;
    double complex F[2];
    pv->forces(e, s, F);
    const double complex *y = pv->t->ports.y + (size_t)s->k * 4;
    *out = pv->t->area * (y[2] * F[0] + y[3] * F[1]);
    return 0;
}

/* pressure (field_p) or far field (far) of the element's state, per unit volume velocity */
static int field(const ms_elem *e, const ms_sol *s, const double at[3], int far, double complex *h)
{
    const el_zfea_priv *pv = e->priv;
    if (!pv || !pv->fld) return -1;
    *h = 0;
    if (at[2] < 0) return 0;   /* behind the baffle */
    const el_zfea_field *f = pv->fld;
    int nb = f->sf->nb;
    double complex q, *a = amplitudes(e, s, &q), *p = ms_xmalloc(sizeof *p * (size_t)(nb ? nb : 1));
    char err[256];
    fld_sol *so = fld_solve(f->ray, s->omega / (2 * M_PI), err, sizeof err);
    int r = 0;
    if (far) fld_far(so, 1, at, p);
    else r = fld_pressure(so, 1, at, p, err, sizeof err);
    fld_sol_free(so);
    double complex sum = 0;
    for (int b = 0; b < nb && !r; b++) sum += a[b] * p[b];
    *h = q != 0 ? sum / q : 0;
    free(a);
    free(p);
    return r;
}

int el_zfea_field_p(const ms_elem *e, const ms_sol *s, const double at[3], double complex *h)
{
    return field(e, s, at, 0, h);
}

int el_zfea_field_far(const ms_elem *e, const ms_sol *s, const double dir[3], double complex *h)
{
    return field(e, s, dir, 1, h);
}

/* its own power per |q|^2, from its far field over the front half space
 * (fld_power_far: exact for the field's angular bandwidth); RMS amplitudes */
int el_zfea_field_w(const ms_elem *e, const ms_elem *other, const ms_sol *s, double complex *w)
{
    const el_zfea_priv *pv = e->priv;
    if (other != e || !pv || !pv->fld) return -1;
    double complex q, *a = amplitudes(e, s, &q);
    char err[256];
    fld_sol *so = fld_solve(pv->fld->ray, s->omega / (2 * M_PI), err, sizeof err);
    double P = 2 * fld_power_far(so, a, 0);
    fld_sol_free(so);
    free(a);
    *w = q != 0 ? P / (creal(q) * creal(q) + cimag(q) * cimag(q)) : 0;
    return 0;
}
