/* The Burton-Miller boundary element method (formulas in bem.h). */
#include "bem.h"
#include "vec.h"
#include <stdint.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../util/lapack.h"
#include "../util/numlib.h"
#include "../util/xalloc.h"
#include "bemint.h"
#include "quad.h"


#define NLEVEL 80

/* A mesh prepared for the solver: facets, their Gauss points, the sources'
 * facet velocities. The 3 x 3 rule (q3: near a facet, and at high k times
 * its size) is built when first needed (need_q3): a run that reads its
 * solutions and listens from afar uses the 2 x 2 rule alone. */
typedef struct bmesh {
    fld_mesh mesh;
    int n;
    fld_facet *f;
    fld_qp (*q2)[4], (*q3)[9];
    int *n2, *n3;
    double complex *v;      /* v[s n + e]: source s's mean velocity on facet e */
    double hmax;
    double lo[3], hi[3];    /* the bounding box of the nodes */
} bmesh;

typedef struct bem {
    fld_model base;
    fld_bem_opts o;
    int body;               /* 1: meshed per frequency from b */
    fld_body b;
    fld_patch *patch;
    fld_cap *cap;
    fld_vshape *shape;      /* b.nshape */
    int nshape_src;         /* their components: the last sources */
    double h0;
    char **names;           /* o.names' copies (NULL: none) */
    bmesh *lev[NLEVEL];     /* level meshes, built when first needed (a fixed mesh: lev[0]) */
    pthread_mutex_t lock;   /* over lev: the model's own, so that an out-of-memory unwinding that
                             * leaves it held frees it with the model (an OpenMP critical would stay held) */
} bem;

typedef struct bsol {
    fld_sol base;
    const bmesh *bm;
    double complex *p;      /* p[s n + e]: surface pressure of source s on facet e */
    int borrowed;           /* p is the loaded bytes themselves (fld_sol_load's borrow) */
} bsol;


/* ---- meshes ------------------------------------------------------------------ */

static void bmesh_free(bmesh *b)
{
    if (!b) return;
    fld_mesh_free(&b->mesh);
    ms_free(b->f);
    ms_free(b->q2);
    ms_free(b->q3);
    ms_free(b->n2);
    ms_free(b->n3);
    ms_free(b->v);
    ms_free(b);
}

static void make_q3(bmesh *b)
{
    fld_qp (*q)[9] = ms_xmalloc(sizeof *q * (size_t)b->n);
    b->n3 = ms_xmalloc(sizeof(int) * (size_t)b->n);
    for (int e = 0; e < b->n; e++) b->n3[e] = fld_facet_gauss(&b->f[e], 3, q[e]);
    b->q3 = q;
}

/* the mean normal velocity over a facet of component comp of a flat field;
 * the facet's area the field covers, projected on its plane, into *proj */
static double shape_mean(const fld_facet *f, const fld_qp *q, int nq, const fld_vshape *sh, int comp, double *proj)
{
    double *val = ms_xmalloc(sizeof(double) * (size_t)(sh->nb ? sh->nb : 1)), acc = 0, on = 0, cs = fld_vshape_cos(sh, f->n);
    for (int g = 0; g < nq; g++) {
        on += q[g].w * fld_vshape_at(sh, q[g].x, val);
        acc += q[g].w * val[comp];
    }
    ms_free(val);
    *proj = on * cs;
    return acc * cs / f->area;
}

/* source s as messages name it */
static const char *src_name(char *const *names, int s, char *buf, size_t n)
{
    if (names) return names[s];
    snprintf(buf, n, "source %d", s + 1);
    return buf;
}

/* facets, Gauss points and the sources' facet velocities (mean of the nodal shape or a flat field's, or 1/S);
 * kept: a level's mesh kept beside its solutions (bem_load_built), checked closed when it was made */
static bmesh *bmesh_make(fld_mesh *mesh, const fld_source *src, int ns, char *const *names, int kept, char *err,
                         size_t errlen)
{
    char nm[32];
    if (!kept && fld_mesh_check_closed(mesh, err, errlen)) return NULL;
    bmesh *b = ms_xcalloc(1, sizeof *b);
    b->mesh = *mesh;
    memset(mesh, 0, sizeof *mesh);
    int n = b->n = b->mesh.ne;
    b->f = ms_xmalloc(sizeof *b->f * (size_t)n);
    b->q2 = ms_xmalloc(sizeof *b->q2 * (size_t)n);
    b->n2 = ms_xmalloc(sizeof(int) * (size_t)n);
    b->v = ms_xcalloc((size_t)n * (size_t)ns, sizeof *b->v);
    for (int e = 0; e < n; e++) {
        fld_mesh_facet(&b->mesh, e, &b->f[e]);
        b->n2[e] = fld_facet_gauss(&b->f[e], 2, b->q2[e]);
        b->hmax = fmax(b->hmax, b->f[e].size);
    }
    for (int s = 0; s < ns; s++)
        if ((src[s].vn || src[s].shape) && !b->q3) make_q3(b);
    for (int c = 0; c < 3; c++) b->lo[c] = INFINITY, b->hi[c] = -INFINITY;
    for (int i = 0; i < b->mesh.nn; i++)
        for (int c = 0; c < 3; c++) {
            b->lo[c] = fmin(b->lo[c], b->mesh.xyz[3 * i + c]);
            b->hi[c] = fmax(b->hi[c], b->mesh.xyz[3 * i + c]);
        }
    for (int s = 0; s < ns; s++) {
        double S = 0;   /* fld_mesh_group_area's sum, from the facets made above */
        for (int e = 0; e < n; e++)
            if (b->mesh.group[e] == src[s].group) S += b->f[e].area;
        if (!(S > 0)) {
            snprintf(err, errlen, "%s: group %d has no facets", src_name(names, s, nm, sizeof nm), src[s].group);
            bmesh_free(b);
            return NULL;
        }
        /* a flat field: the projected area of the group it covers made its own (the faceting of a curved group) */
        double proj = 0;
        for (int e = 0; e < n; e++) {
            if (b->mesh.group[e] != src[s].group) continue;
            double complex v = 1 / S;
            double pe = 0;
            if (src[s].shape) v = shape_mean(&b->f[e], b->q3[e], b->n3[e], src[s].shape, src[s].comp, &pe);
            else if (src[s].vn) {
                v = 0;
                for (int g = 0; g < b->n3[e]; g++)
                    for (int a = 0; a < b->f[e].nv; a++) v += b->q3[e][g].w * b->q3[e][g].N[a] * src[s].vn[b->mesh.conn[4 * e + a]];
                v /= b->f[e].area;
            }
            b->v[(size_t)s * n + e] = v;
            proj += pe;
        }
        if (src[s].shape && src[s].shape->area > 0) {
            double ratio = proj / src[s].shape->area;
            if (!(ratio > 0.8 && ratio < 1.25)) {   /* its quadrature misses the field, or the group is not its place */
                if (names)
                    snprintf(err, errlen, "%s: its %.3g m^2 velocity field covers %.3g m^2 of the surface it lies on "
                             "(facets up to %.3g m): the surface's facets must be small beside the field and cover it",
                             names[s], src[s].shape->area, proj, b->hmax);
                else
                    snprintf(err, errlen, "source %d: the %.3g m^2 velocity field covers %.3g m^2 of group %d (facets "
                             "up to %.3g m): the group's facets must be small beside the field and cover it", s + 1,
                             src[s].shape->area, proj, src[s].group, b->hmax);
                bmesh_free(b);
                return NULL;
            }
            for (int e = 0; e < n; e++) b->v[(size_t)s * n + e] /= ratio;
        }
    }
    return b;
}

static int body_mesh(const bem *m, double h, fld_mesh *out, char *err, size_t errlen)
{
    const fld_body *b = &m->b;
    if (b->kind == FLD_BODY_BOX) return fld_mesh_box(out, b->dim[0], b->dim[1], b->dim[2], m->patch, b->npatch, h, err, errlen);
    if (b->kind == FLD_BODY_CYLINDER) return fld_mesh_cylinder(out, b->dim[0], b->dim[1], m->patch, b->npatch, h, err, errlen);
    return fld_mesh_sphere(out, b->dim[0], m->cap, b->ncap, h, err, errlen);
}

/* a body's level from its mesh (taken; kept: bmesh_make's), source s the patch of group s + 1 */
static bmesh *level_make(const bem *m, fld_mesh *mesh, int kept, char *err, size_t errlen)
{
    fld_source *src = ms_xmalloc(sizeof *src * (size_t)m->base.nsrc);
    int np = m->base.nsrc - m->nshape_src;
    for (int s = 0; s < np; s++) src[s] = (fld_source){s + 1, NULL};
    for (int i = 0, s = np; i < m->b.nshape; i++)
        for (int c = 0; c < m->shape[i].nb; c++) src[s++] = (fld_source){m->shape[i].group, NULL, &m->shape[i], c};
    bmesh *b = bmesh_make(mesh, src, m->base.nsrc, m->names, kept, err, errlen);
    ms_free(src);
    fld_mesh_free(mesh);
    return b;
}

static void need_q3(const bem *mc, const bmesh *bc)
{
    bem *m = (bem *)mc;
    pthread_mutex_lock(&m->lock);
    if (!bc->q3) make_q3((bmesh *)bc);
    pthread_mutex_unlock(&m->lock);
}

/* the level of a body model for frequency f */
static const bmesh *level_for(const bem *mc, double f, char *err, size_t errlen)
{
    bem *m = (bem *)mc;     /* the levels are a cache: built once, under the model's lock */
    if (!m->body) return m->lev[0];
    double need = m->base.med.c / (m->o.per_lambda * f);
    const bmesh *found = NULL;
    int rc = 0;
    pthread_mutex_lock(&m->lock);
    {
        for (int L = 0; L < NLEVEL && !found && !rc; L++) {
            if (!m->lev[L]) {
                double h = m->h0 * pow(2, -L / 8.0);
                fld_mesh mesh;
                if (body_mesh(m, h, &mesh, err, errlen)) { rc = -1; break; }
                if (mesh.ne > m->o.max_facets) {
                    snprintf(err, errlen,
                             "%.6g Hz needs facets of %.3g mm (%g per wavelength): more than %d facets (%d at %.3g mm)", f,
                             need * 1e3, m->o.per_lambda, m->o.max_facets, mesh.ne, h * 1e3);
                    fld_mesh_free(&mesh);
                    rc = -1;
                    break;
                }
                m->lev[L] = level_make(m, &mesh, 0, err, errlen);
                if (!m->lev[L]) { rc = -1; break; }
            }
            if (m->lev[L]->hmax <= need) found = m->lev[L];
        }
        if (!found && !rc) snprintf(err, errlen, "%.6g Hz: no mesh fine enough within %d levels", f, NLEVEL);
    }
    pthread_mutex_unlock(&m->lock);
    return found;
}

const fld_mesh *fld_bem_mesh(const fld_model *m, double f, char *err, size_t errlen)
{
    const bmesh *b = level_for((const bem *)m, f, err, errlen);
    return b ? &b->mesh : NULL;
}

/* ---- CHIEF points ------------------------------------------------------------------ */

/* the i-th point of the Halton sequence in bases 2, 3, 5 */
static void halton(int i, double *u)
{
    static const int base[3] = {2, 3, 5};
    for (int c = 0; c < 3; c++) {
        double f = 1, r = 0;
        for (int j = i; j > 0; j /= base[c]) {
            f /= base[c];
            r += f * (j % base[c]);
        }
        u[c] = r;
    }
}

/* M points inside the body, each at least 1.5 facet sizes from every facet and
 * a twentieth of the body's smallest extent from its surface: the first
 * that the Halton sequence puts there in the body's bounding box. The inside
 * test: the facets' solid angles add up to 4 pi. */
static int chief_points(const bmesh *b, int M, double *pts)
{
    const double *lo = b->lo, *hi = b->hi;
    double ext = fmin(hi[0] - lo[0], fmin(hi[1] - lo[1], hi[2] - lo[2]));
    int got = 0;
    for (int i = 1; got < M && i < 200 * M; i++) {
        double u[3], x[3];
        halton(i, u);
        for (int c = 0; c < 3; c++) x[c] = lo[c] + u[c] * (hi[c] - lo[c]);
        double om = 0, dmin = INFINITY;
        int close = 0;
        for (int e = 0; e < b->n && !close; e++) {
            const fld_facet *f = &b->f[e];
            double d[3] = {x[0] - f->c[0], x[1] - f->c[1], x[2] - f->c[2]}, r = sqrt(fld_dot3(d, d));
            if (r < 1.5 * f->size) close = 1;
            dmin = fmin(dmin, r);
            om += fld_bemint_solid_angle(f, x);
        }
        if (close || dmin < ext / 20 || fabs(om) < 2 * M_PI) continue;
        memcpy(pts + 3 * got, x, sizeof(double) * 3);
        got++;
    }
    return got;
}

/* ---- assembly and solution ----------------------------------------------------- */

/* the integrals of facet j seen from x (normal nx): the rule by distance */
static void facet_int(const bmesh *b, int j, const double *x, const double *nx, double k, int self, fld_bemint *r)
{
    const fld_facet *f = &b->f[j];
    double d[3] = {x[0] - f->c[0], x[1] - f->c[1], x[2] - f->c[2]}, dist = sqrt(fld_dot3(d, d));
    if (self || dist < 2 * f->size) fld_bemint_near(f, x, nx, k, self, r);
    else if (dist < 4 * f->size || k * f->size > 2) fld_bemint_far(b->q3[j], b->n3[j], f->n, x, nx, k, r);
    else fld_bemint_far(b->q2[j], b->n2[j], f->n, x, nx, k, r);
}

/* facet_int's S and K alone, from a field point (normal the facet's own) */
static void facet_int_sk(const bmesh *b, int j, const double *x, double k, fld_bemint *r)
{
    const fld_facet *f = &b->f[j];
    double d[3] = {x[0] - f->c[0], x[1] - f->c[1], x[2] - f->c[2]}, dist = sqrt(fld_dot3(d, d));
    if (dist < 2 * f->size) fld_bemint_near(f, x, f->n, k, 0, r);
    else if (dist < 4 * f->size || k * f->size > 2) fld_bemint_far_sk(b->q3[j], b->n3[j], f->n, x, k, &r->S, &r->K);
    else fld_bemint_far_sk(b->q2[j], b->n2[j], f->n, x, k, &r->S, &r->K);
}

static void bem_z(const fld_sol *s, double complex *Z)
{
    const bsol *r = (const bsol *)s;
    const bmesh *b = r->bm;
    int ns = s->model->nsrc, n = b->n;
    for (int i = 0; i < ns; i++)
        for (int j = 0; j < ns; j++) {
            double complex acc = 0;
            for (int e = 0; e < n; e++) {
                double complex vi = b->v[(size_t)i * n + e];
                if (vi != 0) acc += b->f[e].area * conj(vi) * r->p[(size_t)j * n + e];
            }
            Z[(size_t)i * ns + j] = acc;
        }
}

static int bem_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen)
{
    const bsol *r = (const bsol *)s;
    const bmesh *b = r->bm;
    int ns = s->model->nsrc, n = b->n;
    double complex jwr = I * s->omega * s->model->med.rho;
    for (int q = 0; q < np; q++) {
        const double *x = xyz + 3 * q;
        /* outside: the closed surface subtends no solid angle (4 pi from inside); a point
         * outside the bounding box is outside */
        int boxed = 1, near = 1;   /* near: within 4 facet sizes of the box (facet_int's 3 x 3 rule) */
        for (int c = 0; c < 3; c++) {
            boxed &= x[c] >= b->lo[c] && x[c] <= b->hi[c];
            near &= x[c] > b->lo[c] - 4 * b->hmax && x[c] < b->hi[c] + 4 * b->hmax;
        }
        if (near || s->k * b->hmax > 2) need_q3((const bem *)s->model, b);
        double om = 0;
        for (int e = 0; boxed && e < n; e++) om += fld_bemint_solid_angle(&b->f[e], x);
        if (fabs(om) > 2 * M_PI) {
            snprintf(err, errlen, "point (%g, %g, %g) m is inside the body", x[0], x[1], x[2]);
            return -1;
        }
        double complex *pq = p + (size_t)q * ns;
        for (int j = 0; j < ns; j++) pq[j] = 0;
        for (int e = 0; e < n; e++) {
            fld_bemint t;
            facet_int_sk(b, e, x, s->k, &t);
            for (int j = 0; j < ns; j++)
                pq[j] += r->p[(size_t)j * n + e] * t.K + jwr * b->v[(size_t)j * n + e] * t.S;
        }
    }
    return 0;
}

static void bem_far(const fld_sol *s, int nd, const double *dir, double complex *p)
{
    const bsol *r = (const bsol *)s;
    const bmesh *b = r->bm;
    int ns = s->model->nsrc, n = b->n;
    double k = s->k;
    double complex jwr = I * s->omega * s->model->med.rho;
    if (k * b->hmax > 2) need_q3((const bem *)s->model, b);
    for (int q = 0; q < nd; q++) {
        const double *d = dir + 3 * q;
        double complex *pq = p + (size_t)q * ns;
        for (int j = 0; j < ns; j++) pq[j] = 0;
        for (int e = 0; e < n; e++) {
            const fld_qp *g = k * b->f[e].size > 2 ? b->q3[e] : b->q2[e];
            int ng = k * b->f[e].size > 2 ? b->n3[e] : b->n2[e];
            double complex ph = 0;
            for (int i = 0; i < ng; i++) {
                double sn, cs;
                sincos(k * fld_dot3(d, g[i].x), &sn, &cs);
                ph += g[i].w * (cs + I * sn);
            }
            double complex kn = I * k * fld_dot3(d, b->f[e].n);
            for (int j = 0; j < ns; j++) pq[j] += (kn * r->p[(size_t)j * n + e] + jwr * b->v[(size_t)j * n + e]) * ph;
        }
        for (int j = 0; j < ns; j++) pq[j] /= 4 * M_PI;
    }
}

static void bem_sol_free(fld_sol *s)
{
    bsol *r = (bsol *)s;
    if (!r->borrowed) ms_free(r->p);
    ms_free(r);
}

/* the bytes: the mesh level, its facet count, 8 zeros (so that the pressures start 16 bytes in,
 * aligned where the bytes are), the surface pressures */
#define SOL_HEAD 16
static size_t bem_save(const fld_sol *s, void *out)
{
    const bsol *r = (const bsol *)s;
    const bem *m = (const bem *)s->model;
    int32_t hd[4] = {0, r->bm->n, 0, 0};
    while (hd[0] < NLEVEL && m->lev[hd[0]] != r->bm) hd[0]++;
    size_t np = sizeof *r->p * (size_t)hd[1] * (size_t)s->model->nsrc;
    if (out) {
        memcpy(out, hd, SOL_HEAD);
        memcpy((unsigned char *)out + SOL_HEAD, r->p, np);
    }
    return SOL_HEAD + np;
}

static const fld_sol_ops sol_ops = {bem_z, bem_pressure, bem_far, bem_sol_free, bem_save};

/* The bsystem: rows of the collocation (n) and of the CHIEF points (M), A
 * (n x n) and C (M x n), right-hand sides b (n x ns) and c (M x ns). */
typedef struct bsystem {
    int n, M, ns;
    double complex *A, *C, *b, *c;
} bsystem;

static void assemble(const bem *m, const bmesh *b, double k, double omega, const double *cp, bsystem *sy)
{
    int n = sy->n, M = sy->M, ns = sy->ns, bm = m->o.method == FLD_BEM_BURTON_MILLER;
    double complex beta = -I / k, jwr = I * omega * m->base.med.rho;
    /* column j: facet j's integrals seen from every collocation point, then from the CHIEF points:
     * collocation p/2 - K p (+ beta H p); CHIEF: the exterior representation vanishes inside */
#pragma omp parallel for schedule(dynamic, 16) num_threads(m->o.threads)
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n + M; i++) {
            fld_bemint t;
            const double *x = i < n ? b->f[i].c : cp + 3 * (i - n), *nx = i < n ? b->f[i].n : b->f[j].n;
            facet_int(b, j, x, nx, k, i == j, &t);
            if (i < n) sy->A[(size_t)j * n + i] = (i == j ? 0.5 : 0) - t.K + (bm ? beta * t.H : 0);
            else sy->C[(size_t)j * M + i - n] = t.K;
        }
    /* right-hand sides, row by row over the sources' facets in order: j w rho S v (- beta (Kt v + v/2));
     * CHIEF: - j w rho S v */
    int *sf = ms_xmalloc(sizeof(int) * (size_t)n), nsf = 0;
    for (int j = 0; j < n; j++) {
        int src = 0;
        for (int s = 0; s < ns; s++) src |= b->v[(size_t)s * n + j] != 0;
        if (src) sf[nsf++] = j;
    }
#pragma omp parallel for schedule(dynamic, 16) num_threads(m->o.threads)
    for (int i = 0; i < n + M; i++) {
        const double *x = i < n ? b->f[i].c : cp + 3 * (i - n);
        for (int q = 0; q < nsf; q++) {
            int j = sf[q];
            fld_bemint t;
            facet_int(b, j, x, i < n ? b->f[i].n : b->f[j].n, k, i == j, &t);
            for (int s = 0; s < ns; s++) {
                double complex v = b->v[(size_t)s * n + j];
                if (v == 0) continue;
                if (i < n) sy->b[(size_t)s * n + i] += jwr * (bm ? t.S - beta * t.Kt : t.S) * v;
                else sy->c[(size_t)s * M + i - n] -= jwr * t.S * v;
            }
        }
        if (bm && i < n)
            for (int s = 0; s < ns; s++) sy->b[(size_t)s * n + i] -= beta * jwr * b->v[(size_t)s * n + i] / 2;
    }
    ms_free(sf);
}

/* Least squares over [A; C] p = [b; c] through the LU of A: the normal
 * equations (A^H A + C^H C) p = A^H b + C^H c solved by Woodbury's identity,
 *     p = p0 - W (I + C W)^{-1} (C p0 - c),  p0 = A^{-1} b,  W = A^{-1} A^{-H} C^H,
 * at the cost of the LU and 2 M more right-hand sides (M << n). -1 when A is
 * singular or so ill-conditioned (reciprocal condition below 1e-9) that the
 * squared conditioning of this route would cost the answer's accuracy. */
static int solve_lu(bsystem *sy, double complex *p)
{
    int n = sy->n, M = sy->M, ns = sy->ns, info = 0;
    double anorm = 0, rcond = 0;
    MS_LAPACK(anorm = zlange_("1", &n, &n, sy->A, &n, NULL, 1));
    int *ipiv = ms_xmalloc(sizeof(int) * (size_t)n);
    MS_LAPACK(zgetrf_(&n, &n, sy->A, &n, ipiv, &info));
    if (info == 0) {
        double complex *w = ms_xmalloc(sizeof *w * 2 * (size_t)n);
        double *rw = ms_xmalloc(sizeof(double) * 2 * (size_t)n);
        MS_LAPACK(zgecon_("1", &n, sy->A, &n, &anorm, &rcond, w, rw, &info, 1));
        ms_free(w);
        ms_free(rw);
    }
    if (info != 0 || rcond < (M > 0 ? 1e-9 : 1e-14)) {
        ms_free(ipiv);
        return -1;
    }
    memcpy(p, sy->b, sizeof *p * (size_t)n * (size_t)ns);
    MS_LAPACK(zgetrs_("N", &n, &ns, sy->A, &n, ipiv, p, &n, &info, 1));
    if (M > 0) {
        double complex *W = ms_xmalloc(sizeof *W * (size_t)n * (size_t)M), *T = ms_xmalloc(sizeof *T * (size_t)M * M);
        double complex *r = ms_xmalloc(sizeof *r * (size_t)M * (size_t)ns), one = 1, zero = 0, mone = -1;
        for (int q = 0; q < M; q++)
            for (int i = 0; i < n; i++) W[(size_t)q * n + i] = conj(sy->C[(size_t)i * M + q]);     /* C^H */
        MS_LAPACK(zgetrs_("C", &n, &M, sy->A, &n, ipiv, W, &n, &info, 1));
        MS_LAPACK(zgetrs_("N", &n, &M, sy->A, &n, ipiv, W, &n, &info, 1));
        /* T = I + C W, r = C p0 - c */
        MS_LAPACK(zgemm_("N", "N", &M, &M, &n, &one, sy->C, &M, W, &n, &zero, T, &M, 1, 1));
        for (int q = 0; q < M; q++) T[(size_t)q * M + q] += 1;
        memcpy(r, sy->c, sizeof *r * (size_t)M * (size_t)ns);
        MS_LAPACK(zgemm_("N", "N", &M, &ns, &n, &one, sy->C, &M, p, &n, &mone, r, &M, 1, 1));
        int *ip2 = ms_xmalloc(sizeof(int) * (size_t)M);
        MS_LAPACK(zgetrf_(&M, &M, T, &M, ip2, &info));
        if (info == 0) MS_LAPACK(zgetrs_("N", &M, &ns, T, &M, ip2, r, &M, &info, 1));
        if (info == 0) MS_LAPACK(zgemm_("N", "N", &n, &ns, &M, &mone, W, &n, r, &M, &one, p, &n, 1, 1));
        ms_free(ip2);
        ms_free(W);
        ms_free(T);
        ms_free(r);
    }
    ms_free(ipiv);
    return info == 0 ? 0 : -1;
}

/* the same by QR of the stacked (n + M) x n bsystem */
static int solve_qr(bsystem *sy, double complex *p)
{
    int n = sy->n, M = sy->M, ns = sy->ns, ld = n + M, info = 0, lwork = -1;
    double complex *A = ms_xmalloc(sizeof *A * (size_t)ld * (size_t)n), *B = ms_xmalloc(sizeof *B * (size_t)ld * (size_t)ns), wq;
    for (int j = 0; j < n; j++) {
        memcpy(A + (size_t)j * ld, sy->A + (size_t)j * n, sizeof *A * (size_t)n);
        memcpy(A + (size_t)j * ld + n, sy->C + (size_t)j * M, sizeof *A * (size_t)M);
    }
    for (int s = 0; s < ns; s++) {
        memcpy(B + (size_t)s * ld, sy->b + (size_t)s * n, sizeof *B * (size_t)n);
        memcpy(B + (size_t)s * ld + n, sy->c + (size_t)s * M, sizeof *B * (size_t)M);
    }
    MS_LAPACK(zgels_("N", &ld, &n, &ns, A, &ld, B, &ld, &wq, &lwork, &info, 1));
    lwork = (int)creal(wq);
    double complex *work = ms_xmalloc(sizeof *work * (size_t)(lwork > 1 ? lwork : 1));
    MS_LAPACK(zgels_("N", &ld, &n, &ns, A, &ld, B, &ld, work, &lwork, &info, 1));
    for (int s = 0; s < ns; s++) memcpy(p + (size_t)s * n, B + (size_t)s * ld, sizeof *p * (size_t)n);
    ms_free(work);
    ms_free(A);
    ms_free(B);
    return info == 0 ? 0 : -1;
}

static void system_free(bsystem *sy)
{
    ms_free(sy->A);
    ms_free(sy->C);
    ms_free(sy->b);
    ms_free(sy->c);
}

static fld_sol *bem_solve(const fld_model *mb, double f, char *err, size_t errlen)
{
    const bem *m = (const bem *)mb;
    const bmesh *b = level_for(m, f, err, errlen);
    if (!b) return NULL;
    need_q3(m, b);
    double omega = 2 * M_PI * f, k = omega / mb->med.c;
    if (!m->body && m->o.per_lambda > 0 && fld_mesh_check_freq(&b->mesh, f, mb->med.c, m->o.per_lambda, err, errlen))
        return NULL;
    bsystem sy = {b->n, 0, mb->nsrc, NULL, NULL, NULL, NULL};
    /* CHIEF: more points as the interior modes get denser (k times the body's extent) */
    double *cp = NULL;
    if (m->o.method == FLD_BEM_CHIEF) {
        int want = 8 + (int)ceil(k * 2 * mb->radius);
        cp = ms_xmalloc(sizeof(double) * 3 * (size_t)want);
        sy.M = chief_points(b, want, cp);
    }
    int n = sy.n, M = sy.M, ns = sy.ns;
    /* a matrix larger than the machine's memory is the model's error (its
     * size said); any other failing allocation is out of memory */
    size_t bytes = sizeof *sy.A * (size_t)n * (size_t)n;
    double phys = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    sy.A = phys > 0 && (double)bytes > phys ? NULL : ms_xmalloc(bytes);
    if (!sy.A) {
        ms_free(cp);
        snprintf(err, errlen, "%.6g Hz: the %d x %d system needs %.3g GB, more than this machine's %.3g GB", f, n, n,
                 bytes / 1e9, phys / 1e9);
        return NULL;
    }
    sy.C = ms_xcalloc((size_t)(M > 0 ? M : 1) * (size_t)n, sizeof *sy.C);
    sy.b = ms_xcalloc((size_t)n * (size_t)ns, sizeof *sy.b);
    sy.c = ms_xcalloc((size_t)(M > 0 ? M : 1) * (size_t)ns, sizeof *sy.c);
    assemble(m, b, k, omega, cp, &sy);
    double complex *p = ms_xmalloc(sizeof *p * (size_t)n * (size_t)ns);
    /* the frequencies run on several threads (fld_sweep): LAPACK's calls in
     * solve_lu and solve_qr one at a time (util/lapack.h); the assembly,
     * the larger part of a solve, on every thread */
    int rc = solve_lu(&sy, p);
    if (rc && M > 0) {
        /* A is near-singular here (an interior resonance of the plain equation): the QR route */
        memset(sy.b, 0, sizeof *sy.b * (size_t)n * (size_t)ns);
        memset(sy.c, 0, sizeof *sy.c * (size_t)M * (size_t)ns);
        assemble(m, b, k, omega, cp, &sy);
        rc = solve_qr(&sy, p);
    }
    ms_free(cp);
    system_free(&sy);
    if (rc) {
        ms_free(p);
        snprintf(err, errlen, "%.6g Hz: the BEM bsystem is singular", f);
        return NULL;
    }
    bsol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(&s->base, &sol_ops, mb, f);
    s->bm = b;
    s->p = p;
    return &s->base;
}

static void bem_free(fld_model *mb)
{
    bem *m = (bem *)mb;
    for (int L = 0; L < NLEVEL; L++) bmesh_free(m->lev[L]);
    pthread_mutex_destroy(&m->lock);
    ms_free(m->patch);
    ms_free(m->cap);
    for (int i = 0; i < m->b.nshape; i++) fld_vshape_free(&m->shape[i]);
    ms_free(m->shape);
    for (int i = 0; m->names && i < m->base.nsrc; i++) ms_free(m->names[i]);
    ms_free(m->names);
    ms_free(m);
}

/* the frequency's level, built as a solve would build it: the same facets */
static fld_sol *bem_load(const fld_model *mb, double f, const void *in, size_t nb, int borrow, char *err,
                         size_t errlen)
{
    const bem *m = (const bem *)mb;
    const unsigned char *b = in;
    int32_t hd[4];
    if (nb < SOL_HEAD) {
        snprintf(err, errlen, "%.6g Hz: the solution's bytes are cut short", f);
        return NULL;
    }
    memcpy(hd, b, SOL_HEAD);
    int L = hd[0], n = hd[1];
    const bmesh *bm = level_for(m, f, err, errlen);
    if (!bm) return NULL;
    size_t np = sizeof(double complex) * (size_t)bm->n * (size_t)mb->nsrc;
    if (L < 0 || L >= NLEVEL || m->lev[L] != bm || n != bm->n || hd[2] || hd[3] || nb != SOL_HEAD + np) {
        snprintf(err, errlen, "%.6g Hz: the solution is not on this model's mesh", f);
        return NULL;
    }
    bsol *s = ms_xcalloc(1, sizeof *s);
    fld_sol_init(&s->base, &sol_ops, mb, f);
    s->bm = bm;
    s->borrowed = borrow && (uintptr_t)(b + SOL_HEAD) % _Alignof(double complex) == 0;
    if (s->borrowed) s->p = (double complex *)(uintptr_t)(b + SOL_HEAD);
    else {
        s->p = ms_xmalloc(np ? np : 1);
        memcpy(s->p, b + SOL_HEAD, np);
    }
    return &s->base;
}

/* A body's levels built so far (those from the coarsest on: level_for builds
 * them in order) as bytes: their count, then per level its node and facet
 * counts, nodes (3 doubles), connectivity (4 ints) and groups. */
static size_t bem_save_built(const fld_model *mb, void *out)
{
    const bem *m = (const bem *)mb;
    int32_t nl = 0;
    while (m->body && nl < NLEVEL && m->lev[nl]) nl++;
    if (!nl) return 0;
    size_t at = 0;
    unsigned char *o = out;
#define PUT(p, n) do { if (o) memcpy(o + at, (p), (n)); at += (n); } while (0)
    PUT(&nl, sizeof nl);
    for (int L = 0; L < nl; L++) {
        const fld_mesh *g = &m->lev[L]->mesh;
        int32_t hd[2] = {g->nn, g->ne};
        PUT(hd, sizeof hd);
        PUT(g->xyz, sizeof(double) * 3 * (size_t)g->nn);
        PUT(g->conn, sizeof(int) * 4 * (size_t)g->ne);
        PUT(g->group, sizeof(int) * (size_t)g->ne);
    }
#undef PUT
    return at;
}

/* the levels from those bytes, where not built yet; every index checked (the
 * meshes were checked closed when they were made, and the entry's checksum
 * holds them as they were written). One level after the other, under the
 * model's lock (threads unused): made on several threads, a call that ran
 * out of memory after them freed memory twice when the design was closed
 * (tests/cli/library.sh's failing allocations). */
static int bem_load_built(fld_model *mb, const void *in, size_t nb, int threads, char *err, size_t errlen)
{
    bem *m = (bem *)mb;
    const unsigned char *b = in;
    size_t at = 0;
    int32_t nl = 0;
    int took[NLEVEL] = {0};
    if (nb == 0) return 0;
    if (!m->body || nb < sizeof nl) goto bad;
    memcpy(&nl, b, sizeof nl);
    at = sizeof nl;
    if (nl < 1 || nl > NLEVEL) goto bad;
    for (int L = 0; L < nl; L++) {
        int32_t hd[2];
        if (nb - at < sizeof hd) goto bad;
        memcpy(hd, b + at, sizeof hd);
        at += sizeof hd;
        int nn = hd[0], ne = hd[1];
        if (nn < 4 || ne < 4 || ne > m->o.max_facets || (size_t)nn > (nb - at) / 24) goto bad;
        size_t sx = sizeof(double) * 3 * (size_t)nn, sc = sizeof(int) * 4 * (size_t)ne, sg = sizeof(int) * (size_t)ne;
        if (nb - at < sx + sc + sg) goto bad;
        fld_mesh g = {nn, ms_xmalloc(sx), ne, ms_xmalloc(sc), ms_xmalloc(sg), nn, ne};
        memcpy(g.xyz, b + at, sx);
        memcpy(g.conn, b + at + sx, sc);
        memcpy(g.group, b + at + sx + sc, sg);
        at += sx + sc + sg;
        int ok = 1;
        for (int e = 0; e < ne && ok; e++) {
            for (int a = 0; a < 4; a++) ok &= (g.conn[4 * e + a] >= 0 && g.conn[4 * e + a] < nn) || (a == 3 && g.conn[4 * e + a] == -1);
            ok &= g.group[e] >= 0 && g.group[e] <= mb->nsrc;
        }
        for (int i = 0; i < 3 * nn && ok; i++) ok &= isfinite(g.xyz[i]);
        pthread_mutex_lock(&m->lock);
        if (ok && !m->lev[L]) ok = (took[L] = (m->lev[L] = level_make(m, &g, 1, err, errlen)) != NULL);
        pthread_mutex_unlock(&m->lock);
        fld_mesh_free(&g);
        if (!ok) goto bad;
    }
    if (at == nb) return 0;
bad:
    for (int L = 0; L < NLEVEL; L++)   /* none of them taken */
        if (took[L]) { bmesh_free(m->lev[L]); m->lev[L] = NULL; }
    snprintf(err, errlen, "the meshes kept are not this body's");
    return -1;
}

static const fld_model_ops model_ops = {bem_solve, bem_free, bem_load, bem_save_built, bem_load_built};

static bem *bem_alloc(fld_medium med, const fld_bem_opts *o, int ns)
{
    bem *m = ms_xcalloc(1, sizeof *m);
    pthread_mutex_init(&m->lock, NULL);
    m->base.ops = &model_ops;
    m->base.med = med;
    m->base.nsrc = ns;
    if (o) m->o = *o;
    if (m->o.per_lambda == 0) m->o.per_lambda = 6;
    if (m->o.max_facets <= 0) m->o.max_facets = 40000;
    if (m->o.threads <= 0) m->o.threads = 1;
    if (m->o.names) {
        m->names = ms_xmalloc(sizeof *m->names * (size_t)ns);
        for (int i = 0; i < ns; i++) m->names[i] = ms_xstrdup(m->o.names[i]);
    }
    m->o.names = NULL;
    return m;
}

static double mesh_radius(const fld_mesh *m)
{
    double r = 0;
    for (int i = 0; i < m->nn; i++) r = fmax(r, sqrt(fld_dot3(m->xyz + 3 * i, m->xyz + 3 * i)));
    return r;
}

fld_model *fld_bem_new(const fld_mesh *mesh, const fld_source *src, int n, fld_medium med, const fld_bem_opts *o,
                       char *err, size_t errlen)
{
    if (n < 1) {
        snprintf(err, errlen, "a BEM model needs at least one source");
        return NULL;
    }
    bem *m = bem_alloc(med, o, n);
    fld_mesh copy = {0};
    fld_mesh_append(&copy, mesh);
    m->lev[0] = bmesh_make(&copy, src, n, m->names, 0, err, errlen);
    fld_mesh_free(&copy);
    if (!m->lev[0]) {
        bem_free(&m->base);
        return NULL;
    }
    m->base.radius = mesh_radius(&m->lev[0]->mesh);
    return &m->base;
}

fld_model *fld_bem_body_new(const fld_body *b, fld_medium med, const fld_bem_opts *o, char *err, size_t errlen)
{
    int ns = b->kind == FLD_BODY_SPHERE ? b->ncap : b->npatch, nsh = 0;
    if (ns < 1) {
        snprintf(err, errlen, "a body needs at least one radiating patch");
        return NULL;
    }
    for (int i = 0; i < b->nshape; i++) nsh += b->shape[i].nb;
    bem *m = bem_alloc(med, o, ns + nsh);
    m->nshape_src = nsh;
    if (b->nshape) {
        m->shape = ms_xcalloc((size_t)b->nshape, sizeof *m->shape);
        for (int i = 0; i < b->nshape; i++) fld_vshape_copy(&m->shape[i], &b->shape[i]);
    }
    m->body = 1;
    m->b = *b;
    if (b->npatch) {
        m->patch = ms_xmalloc(sizeof *m->patch * (size_t)b->npatch);
        memcpy(m->patch, b->patch, sizeof *m->patch * (size_t)b->npatch);
    }
    if (b->ncap) {
        m->cap = ms_xmalloc(sizeof *m->cap * (size_t)b->ncap);
        memcpy(m->cap, b->cap, sizeof *m->cap * (size_t)b->ncap);
    }
    m->b.patch = NULL;
    m->b.cap = NULL;
    m->b.shape = NULL;
    /* the coarsest mesh resolves the body itself: a quarter of its smallest dimension (a box or
     * cylinder); a twelfth of the radius (a sphere, whose caps' impedance converges as h^1.5 about
     * their rims: within 2 % from R/12, docs/radiation.md) */
    double dmin, rad;
    if (b->kind == FLD_BODY_BOX) {
        dmin = fmin(b->dim[0], fmin(b->dim[1], b->dim[2]));
        rad = sqrt(b->dim[0] * b->dim[0] / 4 + b->dim[1] * b->dim[1] / 4 + b->dim[2] * b->dim[2]);
        m->h0 = dmin / 4;
    } else if (b->kind == FLD_BODY_CYLINDER) {
        dmin = fmin(2 * b->dim[0], b->dim[1]);
        rad = hypot(b->dim[0], b->dim[1]);
        m->h0 = dmin / 4;
    } else {
        dmin = 2 * b->dim[0];
        rad = 2 * b->dim[0];
        m->h0 = b->dim[0] / 12;
    }
    if (m->o.h_coarse > 0) m->h0 = m->o.h_coarse;
    m->base.radius = rad;
    /* the coarsest mesh now: a body or patch that does not mesh is an error here, not at the first solve */
    fld_mesh mesh;
    if (!(dmin > 0) || body_mesh(m, m->h0, &mesh, err, errlen)) {
        if (!(dmin > 0)) snprintf(err, errlen, "the body's dimensions must be positive");
        bem_free(&m->base);
        return NULL;
    }
    fld_mesh_free(&mesh);
    return &m->base;
}
