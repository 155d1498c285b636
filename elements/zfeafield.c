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
#include "../util/lapack.h"
#include "../util/numlib.h"
#include "../util/xalloc.h"
#include "../core/common.h"


/* The air load of one medium: the loaded mobility and coefficients. */
typedef struct el_zfea_air {
    double rho, c;
    double complex *y;          /* nf 4 */
    double complex *coef;       /* nf nl nb */
    struct el_zfea_air *next;
} el_zfea_air;

typedef struct el_zfea_field {
    /* one source per basis vector, then a uniform unit velocity (the
     * surface's resultant force, for the air load) */
    fld_model *ray;
    double rho, c;              /* the medium ray was built for */
    const fea_surface *sf;      /* the table's */
    double sign;                /* +1, or -1: the mesh turned half round x */
    double radius;
    double complex *coef;       /* nf nl nb: h g, the unloaded response */
    el_zfea_air *air;
} el_zfea_field;

void el_zfea_field_free(void *p)
{
    el_zfea_field *f = p;
    if (!f) return;
    fld_model_free(f->ray);
    ms_free(f->coef);
    for (el_zfea_air *a = f->air, *n; a; a = n) {
        n = a->next;
        ms_free(a->y);
        ms_free(a->coef);
        ms_free(a);
    }
    ms_free(f);
}

/* a quantity radiates e: its sources, the quantity gd() differentiates,
 * those of an output expression */
static int names(const ms_print *p, int index);
static int names_expr(const ms_oexpr *x, int index)
{
    if (!x) return 0;
    return (x->op == MS_OX_Q && names(x->q, index)) || names_expr(x->a, index) || names_expr(x->b, index);
}

static int names(const ms_print *p, int index)
{
    if (!p) return 0;
    for (int j = 0; j < p->nelem; j++)
        if (p->elems[j] == index) return 1;
    return names(p->inner, index) || names_expr(p->ox, index);
}

/* an output of the design radiates e */
static int radiated(const ms_elem *e, const ms_prep *pp)
{
    const ms_design *dsn = pp->v->d;
    for (int i = 0; i < dsn->prints.n; i++)
        if (names(dsn->prints.v[i], e->index)) return 1;
    return 0;
}

/* the surface's orientation: +1, or -1 where its normals face -z (the sum
 * of its elements' projected areas) */
static double orientation(const fea_surface *sf)
{
    double nz = 0;
    for (int i = 0; i < sf->ne; i++) {
        const int *c = sf->conn + 4 * i;
        int nv = c[3] < 0 ? 3 : 4;
        for (int a = 0; a < nv; a++) {
            const double *p = sf->xyz + 3 * c[a], *q = sf->xyz + 3 * c[(a + 1) % nv];
            nz += 0.5 * (p[0] * q[1] - q[0] * p[1]);
        }
    }
    return nz < 0 ? -1 : 1;
}

static el_zfea_field *build(const fea_surface *sf, const ms_medium *med, const ms_elem *e, ms_diag *dg)
{
    double sign = orientation(sf);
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
    fld_source *src = ms_xmalloc(sizeof *src * (size_t)(sf->nb + 1));
    double complex *vn = ms_xmalloc(sizeof *vn * (size_t)(sf->nb + 1) * (size_t)(sf->nn ? sf->nn : 1));
    for (int b = 0; b <= sf->nb; b++) {
        for (int i = 0; i < sf->nn; i++) vn[(size_t)b * sf->nn + i] = b < sf->nb ? sign * sf->uz[(size_t)b * sf->nn + i] : 1;
        src[b] = (fld_source){1, vn + (size_t)b * sf->nn};
    }
    char err[256];
    fld_model *ray = fld_rayleigh_new(&m, src, sf->nb + 1, (fld_medium){med->rho, med->c}, err, sizeof err);
    ms_free(src);
    ms_free(vn);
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
    f->rho = med->rho;
    f->c = med->c;
    int nb = sf->nb, nl = sf->nl;
    f->coef = ms_xmalloc(sizeof *f->coef * (size_t)(sf->nf ? sf->nf : 1) * nl * nb);
    for (int k = 0; k < sf->nf; k++)
        for (int j = 0; j < nl; j++)
            for (int b = 0; b < nb; b++)
                f->coef[((size_t)k * nl + j) * nb + b] = sf->h[(size_t)k * nb + b] * sf->g[(size_t)b * nl + j];
    return f;
}

/* One frequency of an air load in the element: with zrow[i] the air's
 * impedance row of basis vector i (NULL: none on it) the air's generalized
 * force on i is -j w sum_b zrow[i][b] a_b (a the displacement
 * coefficients), and fx (nx rows of nb) more generalized forces, so
 *   (I + j w diag(h) Zg) [a_j | x_m] = diag(h) [g_j | fx_m],
 *   Y_ij = j w w_i . a_j,   the ports' velocities of x_m: j w w_i . x_m.
 * coef (nl nb), y (4), xc (nx nb) and xy (nx 2) of point k; the LAPACK info. */
static int loaded(const fea_surface *sf, int k, double w, const double complex *const *zrow, int nx,
                  const double complex *fx, double complex *coef, double complex *y, double complex *xc,
                  double complex *xy)
{
    int nb = sf->nb, nl = sf->nl, nc = nl + nx;
    double complex *A = ms_xmalloc(sizeof *A * (size_t)nb * nb), *B = ms_xmalloc(sizeof *B * (size_t)nb * nc);
    int *ipiv = ms_xmalloc(sizeof(int) * (size_t)nb);
    const double complex *h = sf->h + (size_t)k * nb;
    for (int i = 0; i < nb; i++) {
        for (int b = 0; b < nb; b++)   /* column-major for LAPACK */
            A[(size_t)b * nb + i] = (i == b) + (zrow[i] ? I * w * h[i] * zrow[i][b] : 0);
        for (int j = 0; j < nl; j++) B[(size_t)j * nb + i] = h[i] * sf->g[(size_t)i * nl + j];
        for (int m = 0; m < nx; m++) B[(size_t)(nl + m) * nb + i] = h[i] * fx[(size_t)m * nb + i];
    }
    int info = 0, n = nb, nr = nc;
    MS_LAPACK(zgetrf_(&n, &n, A, &n, ipiv, &info));   /* the frequencies may run on threads: util/lapack.h */
    if (!info) MS_LAPACK(zgetrs_("N", &n, &nr, A, &n, ipiv, B, &n, &info, 1));
    for (int j = 0; j < nl; j++)
        for (int b = 0; b < nb; b++) coef[(size_t)j * nb + b] = B[(size_t)j * nb + b];
    for (int i = 0; i < nl; i++)
        for (int j = 0; j < nc; j++) {
            double complex u = 0;
            for (int b = 0; b < nb; b++) u += sf->w[(size_t)i * nb + b] * B[(size_t)j * nb + b];
            if (j < nl) y[2 * i + j] = I * w * u;
            else xy[(size_t)(j - nl) * 2 + i] = I * w * u;
        }
    for (int m = 0; m < nx; m++)
        for (int b = 0; b < nb; b++) xc[(size_t)m * nb + b] = B[(size_t)(nl + m) * nb + b];
    ms_free(A); ms_free(B); ms_free(ipiv);
    return info;
}

/* The baffle's: Z the Rayleigh matrix of the basis and of the uniform
 * velocity (row nb: the resultant force); on a mode its own row, on the
 * surface's residual the resultant (the air's pressure, spread as the
 * uniform pressure that residual is the response to), none on the coil's. */
typedef struct airctx { const el_zfea_field *f; el_zfea_air *air; int *bad; } airctx;

static void air_point(const fld_sol *so, int k, void *ctx)
{
    const airctx *ac = ctx;
    const fea_surface *sf = ac->f->sf;
    int nb = sf->nb, nl = sf->nl, ns = nb + 1;
    double complex *Z = ms_xmalloc(sizeof *Z * (size_t)ns * ns);
    const double complex **zrow = ms_xmalloc(sizeof *zrow * (size_t)nb);
    fld_z(so, Z);
    for (int i = 0; i < nb; i++) {
        int row = i < nb - nl ? i : i == nb - 1 ? nb : -1;   /* a mode, the surface's residual, the coil's */
        zrow[i] = row >= 0 ? Z + (size_t)row * ns : NULL;
    }
    if (loaded(sf, k, so->omega, zrow, 0, NULL, ac->air->coef + (size_t)k * nl * nb, ac->air->y + (size_t)k * 4, NULL,
               NULL))
        ac->bad[k] = 1;
    ms_free(Z);
    ms_free(zrow);
}

static const el_zfea_air *air_load(el_zfea_field *f, const ms_elem *e, const ms_prep *pp)
{
    for (el_zfea_air *a = f->air; a; a = a->next)
        if (a->rho == e->med->rho && a->c == e->med->c) return a;
    const fea_surface *sf = f->sf;
    const ms_sweep *sw = ms_prep_sweep(pp);
    el_zfea_air *a = ms_xcalloc(1, sizeof *a);
    a->rho = e->med->rho;
    a->c = e->med->c;
    a->y = ms_xcalloc((size_t)(sw->n ? sw->n : 1) * 4, sizeof *a->y);
    a->coef = ms_xcalloc((size_t)(sw->n ? sw->n : 1) * sf->nl * sf->nb, sizeof *a->coef);
    int *bad = ms_xcalloc((size_t)(sw->n ? sw->n : 1), sizeof(int));
    airctx ac = {f, a, bad};
    char err[256];
    int threads = ms_common_threads(pp->cm);
    int rc = fld_sweep(f->ray, sw->f, sw->n, threads, air_point, &ac, err, sizeof err);
    for (int k = 0; k < sw->n && !rc; k++)
        if (bad[k]) {
            snprintf(err, sizeof err, "the loaded modal system is singular at %g Hz", sw->f[k]);
            rc = -1;
        }
    ms_free(bad);
    if (rc) {
        ms_error(pp->d, &e->loc, "%s '%s': airload=rayleigh: %s", e->type->prefix, e->name, err);
        ms_free(a->y); ms_free(a->coef); ms_free(a);
        return NULL;
    }
    a->next = f->air;
    f->air = a;
    return a;
}

/* ---- on an enclosure ---- */

static int param_id(const ms_elem *e, const char *name)
{
    for (const ms_param *q = e->type->params; q->name; q++)
        if (!strcmp(q->name, name)) return q->id;
    return -1;
}

int el_zfea_place(const ms_elem *e, el_place *out)
{
    int id = (e->type->flags & MS_EF_FEA) ? param_id(e, "enclosure") : -1;
    if (id < 0 || !e->given[id]) return -1;
    *out = (el_place){ms_sval(e, id), 0, e->p[id + 2], e->p[id + 3], e->given[id + 2], e->given[id + 3],
                      e->given[id + 1] ? ms_sval(e, id + 1) : NULL, e->loc, e->loc, *ms_ploc(e, id + 2), *ms_ploc(e, id + 3),
                      *ms_ploc(e, id + 1)};
    return 0;
}

int el_zfea_body_model(const ms_delem *de)
{
    int id = (de->e.type->flags & MS_EF_FEA) ? param_id(&de->e, "enclosure") : -1;
    return id >= 0 && de->e.given[id] ? *ms_delem_ref(de, id) : -1;
}

int el_zfea_check_place(const ms_elem *e, int id, ms_diag *dg)
{
    static const char *const key[3] = {"face", "x", "y"};
    if (!e->given[id]) {
        for (int i = 0; i < 3; i++)
            if (e->given[id + 1 + i]) {
                ms_error(dg, ms_ploc(e, id + 1 + i), "%s '%s': %s= places it on an enclosure, and it names none "
                         "(enclosure=)", e->type->prefix, e->name, key[i]);
                return 1;
            }
        return 0;
    }
    return 0;
}

int el_zfea_vshape(const ms_elem *e, const ms_prep *pp, fld_vshape *out, double *area)
{
    const char *model = ms_sval(e, 0);   /* model= is the first parameter of both types */
    el_fea_ports *t = (el_fea_ports *)el_shell63_ports(pp, model, &e->loc);
    const fea_surface *sf = t ? el_shell63_surface(pp, model, t, &e->loc) : NULL;
    if (!sf) return -1;
    double sign = orientation(sf);
    memset(out, 0, sizeof *out);
    out->nn = sf->nn;
    out->ne = sf->ne;
    out->nb = sf->nb;
    out->uv = ms_xmalloc(sizeof(double) * 2 * (size_t)(sf->nn ? sf->nn : 1));
    out->conn = ms_xmalloc(sizeof(int) * 4 * (size_t)(sf->ne ? sf->ne : 1));
    out->val = ms_xmalloc(sizeof(double) * (size_t)(sf->nb ? sf->nb : 1) * (size_t)(sf->nn ? sf->nn : 1));
    for (int i = 0; i < sf->nn; i++) {
        out->uv[2 * i] = sf->xyz[3 * i];
        out->uv[2 * i + 1] = sign * sf->xyz[3 * i + 1];
    }
    memcpy(out->conn, sf->conn, sizeof(int) * 4 * (size_t)sf->ne);
    /* reach: twice the sagitta of the longest edge on the outer radius, the
     * most a polygonal rim of the body's patch (a disc of the same area)
     * strays past the FEA's */
    double lmax = 0, rout = 0;
    for (int i = 0; i < sf->nn; i++) rout = fmax(rout, hypot(out->uv[2 * i], out->uv[2 * i + 1]));
    for (int i = 0; i < sf->ne; i++) {
        const int *c = sf->conn + 4 * i;
        for (int a = 0, nv = c[3] < 0 ? 3 : 4; a < nv; a++) {
            const double *p = out->uv + 2 * c[a], *q = out->uv + 2 * c[(a + 1) % nv];
            lmax = fmax(lmax, hypot(p[0] - q[0], p[1] - q[1]));
        }
    }
    out->reach = rout > 0 ? lmax * lmax / (4 * rout) : 0;
    for (size_t i = 0; i < (size_t)sf->nb * (size_t)sf->nn; i++) out->val[i] = sign * sf->uz[i];
    *area = out->area = t->area;
    return 0;
}

/* The air on a body, in the element. airload=piston: the piston's self
 * term Z_jj (acoustic) on the surface port as the mechanical S^2 Z_jj
 * against u_mean, what a YRADIATOR of the same area there puts on it
 * through a transformer of ratio S: with D = diag(0, Zm) the loaded
 * mobility Y' = (I + Y D)^{-1} Y, and the basis vectors' forces
 * F + [0; -Zm u_r] = M F, M = [1 0; -Zm Y'_rc 1 - Zm Y'_rr]. The flow U_m of
 * the body's radiator m presses on the surface with the mean pressure
 * Z_jm U_m: the force -S Z_jm U_m on the surface port, through Y' and M.
 * airload=rayleigh: the body's modal matrix of the shapes (loaded(): a
 * mode's row Z_(s0+i, s0+b), the surface residual's the resultant
 * S Z_(j, s0+b)), and the radiators' pressures projected on the same rows
 * as generalized forces -Z_(s0+i, m) U_m, -S Z_(j, m) U_m. The body's
 * other diaphragms' shapes press on it as the radiators do, per unit
 * displacement (their velocity j w): gx and gu, which el_zfea_couple
 * eliminates. */
static int body_derive(ms_elem *e, const ms_prep *pp, int model_id, const char *encl, int airload)
{
    el_zfea_priv *pv = e->priv;
    const el_body *b = el_body_solve(pp, encl, &e->loc);
    if (!b) return -1;
    const fea_surface *sf = el_shell63_surface(pp, ms_sval(e, model_id), pv->t, &e->loc);
    if (!sf) return -1;
    pv->body = b;
    pv->j = el_body_index(b, e);
    pv->s0 = el_body_shape0(b, pv->j);
    int nf = sf->nf, nl = sf->nl, nb = sf->nb, N = el_body_count(b), j = pv->j, s0 = pv->s0;
    double S = pv->t->area;
    /* the body's radiators, and its other diaphragms' shapes */
    pv->mj = ms_xmalloc(sizeof(int) * (size_t)(N ? N : 1));
    pv->mr = ms_xmalloc(sizeof *pv->mr * (size_t)(N ? N : 1));
    pv->od = ms_xmalloc(sizeof *pv->od * (size_t)(N ? N : 1));
    pv->go = ms_xmalloc(sizeof(int) * (size_t)(N + 1));
    pv->gj = ms_xmalloc(sizeof(int) * (size_t)(N ? N : 1));
    pv->nm = pv->nd = pv->ng = 0;
    for (int i = 0; i < N; i++)
        if (i != j && el_body_shape0(b, i) < 0 && el_body_elem(b, i) >= 0) {
            pv->mj[pv->nm] = i;
            pv->mr[pv->nm++] = &pp->v->el[el_body_elem(b, i)];
        } else if (i != j && el_body_shape0(b, i) >= 0) {
            pv->od[pv->nd] = &pp->v->el[el_body_elem(b, i)];
            pv->go[pv->nd++] = pv->ng;
            for (int q = 0; q < el_body_nshape(b, i); q++) pv->gj[pv->ng++] = el_body_shape0(b, i) + q;
        }
    pv->go[pv->nd] = pv->ng;
    int nm = pv->nm, ng = pv->ng, nd = pv->nd, nx = nm + ng, nfk = nf ? nf : 1;
    pv->own = ms_xcalloc((size_t)nfk * (4 + (size_t)nl * nb), sizeof *pv->own);
    pv->mx = ms_xcalloc((size_t)nfk * (size_t)(nm ? nm : 1) * nb, sizeof *pv->mx);
    pv->mu = ms_xcalloc((size_t)nfk * (size_t)(nm ? nm : 1) * 2, sizeof *pv->mu);
    pv->gx = ms_xcalloc((size_t)nfk * (size_t)(ng ? ng : 1) * nb, sizeof *pv->gx);
    pv->gu = ms_xcalloc((size_t)nfk * (size_t)(ng ? ng : 1) * 2, sizeof *pv->gu);
    pv->cx = ms_xcalloc((size_t)nfk * (size_t)(nd ? nd : 1) * 2 * nb, sizeof *pv->cx);
    pv->cu = ms_xcalloc((size_t)nfk * (size_t)(nd ? nd : 1) * 4, sizeof *pv->cu);
    double complex *y1 = pv->own, *c1 = pv->own + (size_t)nfk * 4;
    const double complex **zrow = ms_xmalloc(sizeof *zrow * (size_t)nb);
    double complex *res = ms_xmalloc(sizeof *res * (size_t)nb), *fx = ms_xmalloc(sizeof *fx * (size_t)(nx ? nx : 1) * nb);
    double complex *xc = ms_xmalloc(sizeof *xc * (size_t)(nx ? nx : 1) * nb), *xy = ms_xmalloc(sizeof *xy * (size_t)(nx ? nx : 1) * 2);
    const ms_sweep *sw = ms_prep_sweep(pp);
    int rc = 0;
    for (int k = 0; k < nf && !rc; k++) {
        const double complex *Z = el_body_z(b, k);
        double w = 2 * M_PI * sw->f[k];
        /* what presses on it: the radiators per unit flow, the shapes per
         * unit displacement (their velocity j w) */
        for (int m = 0; m < nx; m++) {
            int src = m < nm ? pv->mj[m] : pv->gj[m - nm];
            for (int i = 0; i < nb; i++) {
                int mode = i < nb - nl, surf = i == nb - 1;
                double complex f = mode ? -Z[(size_t)(s0 + i) * N + src] : surf ? -S * Z[(size_t)j * N + src] : 0;
                fx[(size_t)m * nb + i] = m < nm ? f : I * w * f;
            }
        }
        if (airload) {
            for (int q = 0; q < nb; q++) res[q] = S * Z[(size_t)j * N + s0 + q];
            for (int i = 0; i < nb; i++) {
                int mode = i < nb - nl, surf = i == nb - 1;
                zrow[i] = mode ? Z + (size_t)(s0 + i) * N + s0 : surf ? res : NULL;
            }
            if (loaded(sf, k, w, zrow, nx, fx, c1 + (size_t)k * nl * nb, y1 + 4 * (size_t)k, xc, xy)) {
                ms_error(pp->d, &e->loc, "%s '%s': airload=rayleigh on enclosure '%s': the loaded modal system is "
                         "singular at %g Hz", e->type->prefix, e->name, encl, sw->f[k]);
                rc = -1;
            }
        } else {
            const double complex *y = pv->t->ports.y + (size_t)k * 4;
            double complex Zm = S * S * Z[(size_t)j * N + j], d = 1 + y[3] * Zm, *yl = y1 + 4 * (size_t)k;
            yl[0] = y[0] - y[1] * Zm * y[2] / d;
            yl[1] = y[1] / d;
            yl[2] = y[2] / d;
            yl[3] = y[3] / d;
            double complex M[2][2] = {{1, 0}, {-Zm * yl[2], 1 - Zm * yl[3]}};
            for (int jl = 0; jl < nl; jl++)
                for (int q = 0; q < nb; q++) {
                    double complex v = 0;
                    for (int i = 0; i < nl; i++) v += sf->h[(size_t)k * nb + q] * sf->g[(size_t)q * nl + i] * M[i][jl];
                    c1[((size_t)k * nl + jl) * nb + q] = v;
                }
            for (int m = 0; m < nx; m++) {   /* the piston's mean pressure: the force -S Z_jm on the surface port */
                double complex Fm = fx[(size_t)m * nb + nb - 1];
                xy[2 * m] = yl[1] * Fm;
                xy[2 * m + 1] = yl[3] * Fm;
                for (int q = 0; q < nb; q++) xc[(size_t)m * nb + q] = c1[((size_t)k * nl + 1) * nb + q] * Fm;
            }
        }
        memcpy(pv->mx + (size_t)k * nm * nb, xc, sizeof *xc * (size_t)nm * nb);
        memcpy(pv->mu + (size_t)k * nm * 2, xy, sizeof *xy * (size_t)nm * 2);
        memcpy(pv->gx + (size_t)k * ng * nb, xc + (size_t)nm * nb, sizeof *xc * (size_t)ng * nb);
        memcpy(pv->gu + (size_t)k * ng * 2, xy + (size_t)nm * 2, sizeof *xy * (size_t)ng * 2);
    }
    ms_free(zrow);
    ms_free(res);
    ms_free(fx);
    ms_free(xc);
    ms_free(xy);
    if (rc) return -1;
    pv->y = y1;
    pv->coef = c1;
    return 0;
}

void el_zfea_mutual(const ms_elem *e, const ms_sol *s, double complex u[2], double complex *x)
{
    const el_zfea_priv *pv = e->priv;
    int nb = pv->t->surface->nb;
    for (int m = 0; m < (pv->body ? pv->nm : 0); m++) {
        double complex U = s->x[pv->mr[m]->br[0]];
        const double complex *mu = pv->mu + ((size_t)s->k * pv->nm + m) * 2, *mx = pv->mx + ((size_t)s->k * pv->nm + m) * nb;
        if (u) u[0] += mu[0] * U, u[1] += mu[1] * U;
        for (int b = 0; x && b < nb; b++) x[b] += mx[b] * U;
    }
    for (int c = 0; c < (pv->body ? pv->nd : 0); c++) {   /* the other diaphragms' forces, through the coupled system */
        const ms_elem *o = pv->od[c];
        double complex F[2];
        ((const el_zfea_priv *)o->priv)->forces(o, s, F);
        const double complex *cu = pv->cu + ((size_t)s->k * pv->nd + c) * 4;
        const double complex *cx = pv->cx + ((size_t)s->k * pv->nd + c) * 2 * nb;
        if (u) u[0] += cu[0] * F[0] + cu[1] * F[1], u[1] += cu[2] * F[0] + cu[3] * F[1];
        for (int b = 0; x && b < nb; b++) x[b] += cx[b] * F[0] + cx[nb + b] * F[1];
    }
}

void el_zfea_force_map(const ms_elem *e, double a[2][4])
{
    const el_zfea_priv *pv = e->priv;
    memset(a, 0, sizeof(double) * 8);
    a[0][0] = 1, a[0][1] = -1;
    if (e->nnode < 4) return;               /* YZFEA: F_c = v(m+,m-) */
    if (pv->oneport) a[0][2] = -1, a[0][3] = 1;   /* F_c = v(c+,c-) - v(r+,r-) */
    else a[1][2] = -1, a[1][3] = 1;         /* F_r = -v(r+,r-) */
}

/* With D the body's diaphragms and x_d the basis coefficients of d, each
 * under its own air load,
 *     x_d - sum_(e != d) G_de x_e = coef_d F_d + sum_m mx_dm U_m,
 * G_de = gx (d's response to e's shapes' pressure per unit displacement).
 * One dense LU of all the shapes a point, solved for every diaphragm's
 * forces and every radiator's flow, gives x_d in all of them; the ports'
 * velocities are the own air load's plus gu of the others' shapes. */
int el_zfea_couple(ms_elem *d, const ms_prep *pp)
{
    el_zfea_priv *pd = d->priv;
    int K = pd->nd + 1, nm = pd->nm, nf = pd->t->surface->nf;
    ms_elem **dia = ms_xmalloc(sizeof *dia * (size_t)K);
    int *off = ms_xmalloc(sizeof(int) * (size_t)(K + 1)), *col = ms_xmalloc(sizeof(int) * (size_t)(K + 1));
    dia[0] = d;
    for (int c = 0; c < pd->nd; c++) dia[c + 1] = pd->od[c];
    off[0] = col[0] = 0;
    for (int q = 0; q < K; q++) {
        const el_zfea_priv *p = dia[q]->priv;
        off[q + 1] = off[q] + p->t->surface->nb;
        col[q + 1] = col[q] + p->t->surface->nl;
    }
    int T = off[K], NC = col[K] + nm, info = 0;
    /* where diaphragm r is in q's list of the others */
    int *at = ms_xmalloc(sizeof(int) * (size_t)K * K);
    for (int q = 0; q < K; q++) {
        const el_zfea_priv *p = dia[q]->priv;
        for (int r = 0; r < K; r++) {
            at[q * K + r] = -1;
            for (int c = 0; c < p->nd; c++)
                if (p->od[c] == dia[r]) at[q * K + r] = c;
        }
    }
    double complex *A = ms_xmalloc(sizeof *A * (size_t)T * T), *B = ms_xmalloc(sizeof *B * (size_t)T * NC);
    int *ipiv = ms_xmalloc(sizeof(int) * (size_t)T);
    for (int k = 0; k < nf && !info; k++) {
        memset(A, 0, sizeof *A * (size_t)T * T);
        memset(B, 0, sizeof *B * (size_t)T * NC);
        for (int q = 0; q < K; q++) {   /* column-major for LAPACK */
            const el_zfea_priv *p = dia[q]->priv;
            int nb = p->t->surface->nb, nl = p->t->surface->nl;
            for (int i = 0; i < nb; i++) A[(size_t)(off[q] + i) * T + off[q] + i] = 1;
            for (int r = 0; r < K; r++) {
                int c = at[q * K + r];
                if (c < 0) continue;
                for (int g = p->go[c]; g < p->go[c + 1]; g++)
                    for (int i = 0; i < nb; i++)
                        A[(size_t)(off[r] + g - p->go[c]) * T + off[q] + i] = -p->gx[((size_t)k * p->ng + g) * nb + i];
            }
            for (int l = 0; l < nl; l++)
                for (int i = 0; i < nb; i++)
                    B[(size_t)(col[q] + l) * T + off[q] + i] = p->coef[((size_t)k * nl + l) * nb + i];
            for (int m = 0; m < nm; m++)
                for (int i = 0; i < nb; i++)
                    B[(size_t)(col[K] + m) * T + off[q] + i] = p->mx[((size_t)k * nm + m) * nb + i];
        }
        int n = T, nr = NC;
        MS_LAPACK(zgetrf_(&n, &n, A, &n, ipiv, &info));
        if (!info) MS_LAPACK(zgetrs_("N", &n, &nr, A, &n, ipiv, B, &n, &info, 1));
        if (info) {
            ms_error(pp->d, &d->loc, "%s '%s': the diaphragms on its enclosure, coupled through it, are singular "
                     "at %g Hz", d->type->prefix, d->name, ms_prep_sweep(pp)->f[k]);
            break;
        }
        for (int q = 0; q < K; q++) {
            el_zfea_priv *p = dia[q]->priv;
            int nb = p->t->surface->nb, nl = p->t->surface->nl;
            /* the ports' velocities of column cc: the own air load's share
             * (given) plus the others' shapes' through gu */
            double complex uv[2];
#define UV(cc)                                                                                                        \
    do {                                                                                                              \
        uv[0] = uv[1] = 0;                                                                                            \
        for (int r = 0; r < K; r++) {                                                                                 \
            int c = at[q * K + r];                                                                                    \
            for (int g = c < 0 ? 0 : p->go[c]; c >= 0 && g < p->go[c + 1]; g++) {                                     \
                double complex xg = B[(size_t)(cc) * T + off[r] + g - p->go[c]];                                      \
                uv[0] += p->gu[((size_t)k * p->ng + g) * 2] * xg;                                                     \
                uv[1] += p->gu[((size_t)k * p->ng + g) * 2 + 1] * xg;                                                 \
            }                                                                                                         \
        }                                                                                                             \
    } while (0)
            double complex *y = p->own + 4 * (size_t)k, *coef = p->own + (size_t)(nf ? nf : 1) * 4 + (size_t)k * nl * nb;
            for (int l = 0; l < nl; l++) {
                UV(col[q] + l);
                y[l] += uv[0];
                y[2 + l] += uv[1];
                for (int i = 0; i < nb; i++) coef[(size_t)l * nb + i] = B[(size_t)(col[q] + l) * T + off[q] + i];
            }
            for (int m = 0; m < nm; m++) {
                UV(col[K] + m);
                p->mu[((size_t)k * nm + m) * 2] += uv[0];
                p->mu[((size_t)k * nm + m) * 2 + 1] += uv[1];
                for (int i = 0; i < nb; i++) p->mx[((size_t)k * nm + m) * nb + i] = B[(size_t)(col[K] + m) * T + off[q] + i];
            }
            for (int r = 0; r < K; r++) {
                int c = at[q * K + r];
                if (c < 0) continue;
                const el_zfea_priv *pr = dia[r]->priv;
                double complex *cu = p->cu + ((size_t)k * p->nd + c) * 4, *cx = p->cx + ((size_t)k * p->nd + c) * 2 * nb;
                for (int l = 0; l < pr->t->surface->nl && l < 2; l++) {
                    UV(col[r] + l);
                    cu[l] = uv[0];
                    cu[2 + l] = uv[1];
                    for (int i = 0; i < nb; i++) cx[(size_t)l * nb + i] = B[(size_t)(col[r] + l) * T + off[q] + i];
                }
            }
#undef UV
        }
    }
    for (int q = 0; q < K; q++) ((el_zfea_priv *)dia[q]->priv)->coupled = 1;
    ms_free(A); ms_free(B); ms_free(ipiv); ms_free(at); ms_free(dia); ms_free(off); ms_free(col);
    return info ? -1 : 0;
}

int el_zfea_field_derive(ms_elem *e, const ms_prep *pp, int model_id, int airload)
{
    el_zfea_priv *pv = e->priv;
    pv->y = pv->t->ports.y;
    el_place pl;
    if (!el_zfea_place(e, &pl)) return body_derive(e, pp, model_id, pl.enclosure, airload);
    if (!airload && !radiated(e, pp)) return 0;
    if (e->med->fullspace) {
        ms_error(pp->d, &e->loc, "%s '%s' radiates its own field from an infinite baffle (the Rayleigh integral), "
                 "and .options space=full puts the circuit's radiators in free space: radiate it as a piston (a "
                 "YRADIATOR on its surface port) or leave space=full out", e->type->prefix, e->name);
        return -1;
    }
    el_zfea_field *f = pv->t->field;
    if (f && (f->rho != e->med->rho || f->c != e->med->c)) {   /* another medium: the field again */
        ms_error(pp->d, &e->loc, "%s '%s': its field is built for one medium per run, and this variant's (rho %g, "
                 "c %g) differs from the first's (rho %g, c %g)", e->type->prefix, e->name, e->med->rho, e->med->c,
                 f->rho, f->c);
        return -1;
    }
    if (!f) {
        const fea_surface *sf = el_shell63_surface(pp, ms_sval(e, model_id), pv->t, &e->loc);
        if (!sf) return -1;
        f = pv->t->field = build(sf, e->med, e, pp->d);
        if (!f) return -1;
    }
    pv->fld = f;
    pv->coef = f->coef;
    if (airload) {
        const el_zfea_air *a = air_load(f, e, pp);
        if (!a) return -1;
        pv->y = a->y;
        pv->coef = a->coef;
    }
    return 0;
}

/* the basis vectors' velocity amplitudes at the solved point; the surface's
 * volume velocity into *q */
static double complex *amplitudes(const ms_elem *e, const ms_sol *s, double complex *q)
{
    const el_zfea_priv *pv = e->priv;
    const fea_surface *sf = pv->t->surface;
    double complex F[2];
    pv->forces(e, s, F);
    const double complex *y = pv->y + (size_t)s->k * 4;
    double complex u[2] = {0, y[2] * F[0] + y[3] * F[1]};
    double complex *a = ms_xcalloc((size_t)sf->nb + 1, sizeof *a);   /* the uniform source at rest */
    for (int b = 0; b < sf->nb; b++)
        for (int j = 0; j < sf->nl; j++) a[b] += pv->coef[((size_t)s->k * sf->nl + j) * sf->nb + b] * F[j];
    el_zfea_mutual(e, s, u, a);   /* the body's radiators' pressure on it */
    *q = pv->t->area * u[1];
    for (int b = 0; b < sf->nb; b++) a[b] *= I * s->omega;
    return a;
}

int el_zfea_field_probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    const el_zfea_priv *pv = e->priv;
    if (!pv) return -1;
    if (q == MS_EQ_A && pv->fld) { *out = pv->fld->radius; return 0; }
    if (q != MS_EQ_Q || !s->x) return -1;
    double complex F[2];
    pv->forces(e, s, F);
    const double complex *y = pv->y + (size_t)s->k * 4;
    double complex u[2] = {0, y[2] * F[0] + y[3] * F[1]};
    el_zfea_mutual(e, s, u, NULL);
    *out = pv->t->area * u[1];
    return 0;
}

/* pressure (field_p) or far field (far) of the element's state, per unit volume velocity */
/* the same on a body: its shapes' fields in the body's, summed */
static int body_field(const ms_elem *e, const ms_sol *s, const double at[3], int far, double complex *h)
{
    const el_zfea_priv *pv = e->priv;
    int N = el_body_count(pv->body), nb = pv->t->surface->nb;
    double complex q, *a = amplitudes(e, s, &q), *p = ms_xmalloc(sizeof *p * (size_t)N), sum = 0;
    if (far) el_body_far_all(pv->body, s->k, at, p);
    else el_body_pressure_all(pv->body, s->k, at, p);   /* inside the body: NaN */
    for (int b = 0; b < nb; b++) sum += a[b] * p[pv->s0 + b];
    *h = q != 0 ? sum / q : 0;
    ms_free(a);
    ms_free(p);
    return 0;
}

static int field(const ms_elem *e, const ms_sol *s, const double at[3], int far, double complex *h)
{
    const el_zfea_priv *pv = e->priv;
    if (pv && pv->body) return body_field(e, s, at, far, h);
    if (!pv || !pv->fld) return -1;
    *h = 0;
    if (at[2] < 0) return 0;   /* behind the baffle */
    const el_zfea_field *f = pv->fld;
    int nb = f->sf->nb;
    double complex q, *a = amplitudes(e, s, &q), *p = ms_xmalloc(sizeof *p * (size_t)(nb + 1));
    char err[256];
    fld_sol *so = fld_solve(f->ray, s->omega / (2 * M_PI), err, sizeof err);
    int r = 0;
    if (far) fld_far(so, 1, at, p);
    else r = fld_pressure(so, 1, at, p, err, sizeof err);
    fld_sol_free(so);
    double complex sum = 0;
    for (int b = 0; b < nb && !r; b++) sum += a[b] * p[b];
    *h = q != 0 ? sum / q : 0;
    ms_free(a);
    ms_free(p);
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
/* On a body: W = Z of the sources, so W_ij = a_i^H Z_(i's shapes, j's) a_j
 * / (conj(q_i) q_j), a radiator's the unit flow of its piston. */
static double complex body_w(const el_body *b, int k, int ri, const double complex *ai, int ni, int rj,
                             const double complex *aj, int nj)
{
    int N = el_body_count(b);
    const double complex *Z = el_body_z(b, k);
    double complex w = 0;
    for (int x = 0; x < (ai ? ni : 1); x++)
        for (int y = 0; y < (aj ? nj : 1); y++)
            w += (ai ? conj(ai[x]) : 1) * Z[(size_t)(ri + x) * N + rj + y] * (aj ? aj[y] : 1);
    return w;
}

int el_zfea_field_w_to(const ms_elem *fea, const el_body *b, int jr, const ms_sol *s, double complex *w)
{
    const el_zfea_priv *pv = fea->type->flags & MS_EF_FEA ? fea->priv : NULL;
    if (!pv || pv->body != b) return -1;
    double complex q, *a = amplitudes(fea, s, &q);
    *w = q != 0 ? body_w(b, s->k, jr, NULL, 1, pv->s0, a, pv->t->surface->nb) / q : 0;
    ms_free(a);
    return 0;
}

int el_zfea_field_w(const ms_elem *e, const ms_elem *other, const ms_sol *s, double complex *w)
{
    const el_zfea_priv *pv = e->priv;
    if (pv && pv->body) {
        const el_body *ob;
        int jr = other->type->flags & MS_EF_RADIATOR ? el_radiator_source(other, &ob) : -1;
        const el_zfea_priv *po = other->type->flags & MS_EF_FEA ? other->priv : NULL;
        if (jr >= 0 ? ob != pv->body : !po || po->body != pv->body) return -1;
        double complex q, *a = amplitudes(e, s, &q), qo = 1, *ao = po ? amplitudes(other, s, &qo) : NULL;
        double complex z = body_w(pv->body, s->k, pv->s0, a, pv->t->surface->nb, jr >= 0 ? jr : po->s0, ao,
                                  po ? po->t->surface->nb : 1);
        *w = q != 0 && qo != 0 ? z / (conj(q) * qo) : 0;
        ms_free(a);
        ms_free(ao);
        return 0;
    }
    if (other != e || !pv || !pv->fld) return -1;
    double complex q, *a = amplitudes(e, s, &q);
    char err[256];
    fld_sol *so = fld_solve(pv->fld->ray, s->omega / (2 * M_PI), err, sizeof err);
    double P = 2 * fld_power_far(so, a, 0);
    fld_sol_free(so);
    ms_free(a);
    *w = q != 0 ? P / (creal(q) * creal(q) + cimag(q) * cimag(q)) : 0;
    return 0;
}
