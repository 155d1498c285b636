/* .model NAME enclosure (shape=sphere r= | shape=box w= h= d= |
 * shape=cylinder r= l= | mesh=FILE.msh) [solver=series|bem|edge]
 * [per_lambda=N]: the body the YRADIATORs naming it sit on, and their
 * sound field (field/field.h).
 *
 * Solvers: a sphere by its exact series (field/sphere.h; solver=bem for a
 * comparison, caps at the poles only); a box, a cylinder and a mesh by the
 * boundary-element method (field/bem.h: CHIEF, per_lambda facets per
 * wavelength, 6 by default, the box and the cylinder meshed per frequency);
 * a box's or a cylinder's front face by the edge-diffraction model
 * (solver=edge, field/edge.h: the front's pistons and its edges, a
 * 270-degree wedge; the load is the infinite baffle's).
 *
 * Frames (field/mesher.h): the listening origin at the centre of the front
 * face of a box or a cylinder, at the front pole of a sphere, at a mesh's
 * own origin; the front axis +z, x horizontal, y up. A radiator's x= and
 * y= are its centre from its face's centre, in the face's own axes seen
 * from outside. On a sphere a radiator is the cap about the axis of its
 * face= (front +z, back -z, right +x, left -x, top +y, bottom -y) whose rim
 * radius is a=; on a mesh face= names its physical surface. */
#include "body.h"
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../core/common.h"
#include "../core/quantity.h"
#include "../core/store.h"
#include "../fea/gmsh.h"
#include "../field/bem.h"
#include "../field/edge.h"
#include "../field/sphere.h"
#include "zfeafield.h"
#include "../util/diskcache.h"
#include "../util/hash.h"
#include "../util/path.h"
#include "../util/sivalue.h"
#include "../util/xalloc.h"

enum { S_SPHERE, S_BOX, S_CYLINDER, S_MESH };
enum { V_SERIES, V_BEM, V_EDGE };

struct el_body {
    int n, nf;
    int *elem;                   /* the sources' design indices (-1: a diaphragm's velocity shape) */
    int *shape0;                 /* a diaphragm's piston: the index of its first velocity shape (-1: none) */
    double complex *Z;           /* nf n n */
    double complex *W;           /* nf n n: the power matrix (the edge model's; NULL: Z) */
    fld_model *m;
    fld_sol **sol;               /* nf; NULL at 0 Hz */
    fld_mesh mesh;               /* a mesh= card's */
    ms_cache_view entry;         /* the disk cache's entry that the solutions use in place (map NULL: none) */
    /* per point, the field of every source at the last point (and the last
     * direction) asked for: spl(), lw() and di() of several radiators ask
     * for each radiator's field at one point, which the solution gives for
     * all of them at once; under lock, as variants on several threads share
     * the body */
    struct memo { int have, rc; double at[3]; double complex *p; } *near, *far;
    double complex *memo_p;       /* the memos' fields: 2 nf rows of n */
    pthread_mutex_t lock;
};

/* ---- the card ---- */

typedef struct card {
    int shape, solver;
    double r, w, h, d, l, per_lambda;
    const char *mesh;            /* as written */
    const ms_kv *kv_shape, *kv_mesh;
} card;

static const ms_kv *key(const ms_modelval *m, const char *k)
{
    for (int i = 0; i < m->n; i++)
        if (!strcmp(m->kv[i].key, k)) return &m->kv[i];
    return NULL;
}

static const char *const shapes[] = {"sphere", "box", "cylinder", NULL};
static const char *const solvers[] = {"series", "bem", "edge", NULL};

static int word(const char *t, const char *const *w, int n)
{
    for (int i = 0; i < n; i++)
        if (!strcasecmp(t, w[i])) return i;
    return -1;
}

/* The card's keys: the words, then the dimensions (SI unit, plausible
 * range, meaning; positive). */
#define DIM(k, u, l, h, hl) {.name = k, .type = MS_P_REAL, .unit = u, .help = hl, .pos = -1, .flags = MS_PF_GT0, .lo = l, .hi = h}
const ms_param el_enclosure_keys[] = {
    {.name = "shape", .type = MS_P_WORD, .unit = "", .help = "sphere, box or cylinder", .pos = -1, .words = shapes},
    {.name = "mesh", .type = MS_P_FILE, .unit = "", .help = "a closed Gmsh mesh instead of a shape", .pos = -1},
    {.name = "solver", .type = MS_P_WORD, .unit = "", .help = "series (sphere), bem or edge (box, cylinder)", .pos = -1,
     .words = solvers},
    DIM("r", "m", 0.005, 10, "sphere: radius; cylinder: radius"),
    DIM("w", "m", 0.01, 10, "box: width (x)"),
    DIM("h", "m", 0.01, 10, "box: height (y)"),
    DIM("d", "m", 0.01, 10, "box: depth (z, behind the front face)"),
    DIM("l", "m", 0.01, 10, "cylinder: length (z, behind the front face)"),
    DIM("per_lambda", "", 3, 50, "BEM: facets per wavelength (default 6)"),
    {NULL},
};

/* The card read and checked: errors at its keys. */
static int read_card(const ms_modelval *m, card *c, ms_diag *dg)
{
    memset(c, 0, sizeof *c);
    c->per_lambda = 6;
    int nerr = 0;
    for (int i = 0; i < m->n; i++) {
        const ms_kv *kv = &m->kv[i];
        const ms_param *p = ms_ptable_find(el_enclosure_keys, kv->key);
        int twice = 0;
        for (int j = 0; j < i && !twice; j++) twice = !strcmp(m->kv[j].key, kv->key);
        if (twice) {   /* the card reads one value a key */
            ms_error(dg, &kv->loc, "parameter '%s' of model '%s' is given twice", kv->key, m->name);
            nerr++;
        } else if (!p) {
            const ms_ptable *tab = el_enclosure_keys;
            char list[160], hint[80];
            ms_ptable_list(tab, list, sizeof list);
            ms_error(dg, &kv->loc, "unknown parameter '%s' for a .model of type enclosure (%s)%s", kv->key, list,
                     ms_ptable_hint(&tab, 1, kv->key, hint, sizeof hint));
            nerr++;
        } else if (p->type == MS_P_REAL && (!kv->isnum || ms_ptable_rule(p, kv->num) != MS_PR_OK || !isfinite(kv->num))) {
            ms_error(dg, &kv->vloc, "'%s' of enclosure '%s' must be a positive number (m%s), found '%s'", kv->key, m->name,
                     strcmp(p->name, "per_lambda") ? "" : "; facets per wavelength", kv->text);
            nerr++;
        } else if (p->type == MS_P_REAL) {
            char owner[96];
            snprintf(owner, sizeof owner, "model '%s'", m->name);
            ms_si_plausible(dg, &kv->vloc, kv->key, owner, strcmp(kv->text, "{...}") ? kv->text : NULL, kv->num, p->unit,
                            p->lo, p->hi);
        }
    }
    if (nerr) return nerr;
    c->kv_shape = key(m, "shape");
    c->kv_mesh = key(m, "mesh");
    const ms_kv *kv;
    if (c->kv_shape && c->kv_mesh) {
        ms_error(dg, &c->kv_mesh->loc, "enclosure '%s': give shape= or mesh=, not both", m->name);
        return 1;
    }
    if (!c->kv_shape && !c->kv_mesh) {
        ms_error(dg, &m->loc, "enclosure '%s' needs shape=sphere, box or cylinder, or mesh=FILE.msh", m->name);
        return 1;
    }
    if (c->kv_mesh) {
        c->shape = S_MESH;
        c->mesh = c->kv_mesh->text;
    } else if ((c->shape = ms_ptable_word_index(ms_ptable_find(el_enclosure_keys, "shape"), c->kv_shape->text)) < 0) {
        const char *near = ms_ptable_word_near(ms_ptable_find(el_enclosure_keys, "shape"), c->kv_shape->text);
        ms_error(dg, &c->kv_shape->vloc, "enclosure '%s': unknown shape '%s' (sphere, box or cylinder)%s%s%s", m->name,
                 c->kv_shape->text, near ? ": did you mean '" : "", near ? near : "", near ? "'?" : "");
        return 1;
    }
    static const char *const need[4][4] = {{"r"}, {"w", "h", "d"}, {"r", "l"}, {NULL}};
    for (int s = 0; s < 4; s++)
        if (s != c->shape)
            for (int q = 0; need[s][q]; q++) {
                int mine = 0;
                for (int t = 0; need[c->shape][t]; t++) mine |= !strcmp(need[c->shape][t], need[s][q]);
                if (!mine && (kv = key(m, need[s][q]))) {
                    ms_error(dg, &kv->loc, "enclosure '%s': '%s' is not a dimension of a %s", m->name, need[s][q],
                             c->shape == S_MESH ? "mesh" : shapes[c->shape]);
                    nerr++;
                }
            }
    for (int q = 0; need[c->shape][q]; q++) {
        if (!(kv = key(m, need[c->shape][q]))) {
            ms_error(dg, &m->loc, "enclosure '%s': a %s needs %s=", m->name, shapes[c->shape], need[c->shape][q]);
            nerr++;
            continue;
        }
        double *dst = kv->key[0] == 'r' ? &c->r : kv->key[0] == 'w' ? &c->w : kv->key[0] == 'h' ? &c->h
                    : kv->key[0] == 'd' ? &c->d : &c->l;
        *dst = kv->num;
    }
    if ((kv = key(m, "per_lambda"))) c->per_lambda = kv->num;
    c->solver = c->shape == S_SPHERE ? V_SERIES : V_BEM;
    if ((kv = key(m, "solver"))) {
        int v = ms_ptable_word_index(ms_ptable_find(el_enclosure_keys, "solver"), kv->text);
        static const char *const allowed[4] = {"series or bem", "bem or edge", "bem or edge", "bem"};
        int ok = v >= 0 && (c->shape == S_SPHERE ? v != V_EDGE : c->shape == S_MESH ? v == V_BEM : v != V_SERIES);
        if (!ok) {
            ms_error(dg, &kv->vloc, "enclosure '%s': solver '%s' is not one of a %s (%s)", m->name, kv->text,
                     c->shape == S_MESH ? "mesh" : shapes[c->shape], allowed[c->shape]);
            nerr++;
        } else c->solver = v;
    }
    if ((kv = key(m, "per_lambda")) && c->solver != V_BEM)
        ms_warning(dg, &kv->loc, "enclosure '%s': per_lambda= is for the BEM; the %s model has no mesh", m->name,
                   solvers[c->solver]);
    return nerr;
}

static ms_status check(const ms_modelval *m, ms_diag *dg)
{
    card c;
    return read_card(m, &c, dg) ? MS_ERR_INPUT : MS_OK;
}

static const char *const file_keys[] = {"mesh", NULL};

const ms_model_type el_model_enclosure = {
    .name = "enclosure", .help = "a body that radiators sit on (sphere, box, cylinder or Gmsh mesh): its sound field",
    .check = check, .file_keys = file_keys,
};

/* ---- placing the radiators ---- */

static const char *const faces[] = {"front", "back", "left", "right", "top", "bottom"};
static const int face_id[] = {FLD_FRONT, FLD_BACK, FLD_LEFT, FLD_RIGHT, FLD_TOP, FLD_BOTTOM};

/* A face's half extents (u, v) in its own axes (field/mesher.h). */
static void face_size(const card *c, int f, double *hu, double *hv)
{
    if (f == FLD_FRONT || f == FLD_BACK) *hu = c->w / 2, *hv = c->h / 2;
    else if (f == FLD_LEFT || f == FLD_RIGHT) *hu = c->d / 2, *hv = c->h / 2;
    else *hu = c->w / 2, *hv = c->d / 2;
}

typedef struct src {
    int face;
    double a, x, y;
    double ax[3];                /* a cap's axis */
    const el_place *p;
    const char *kind, *name;     /* as messages name it: "radiator 'w'", "YZFEA 'dia'" */
} src;

/* Radiator q's face (FLD_*), or -1 after an error. */
static int place_face(const ms_modelval *m, const card *c, const src *q, ms_diag *dg)
{
    const el_place *p = q->p;
    int f = p->face ? word(p->face, faces, 6) : 0;
    if (f < 0) {
        ms_error(dg, &p->at_face, "%s '%s': unknown face '%s' of enclosure '%s' (front, back, left, right, top or "
                 "bottom)", q->kind, q->name, p->face, m->name);
        return -1;
    }
    f = face_id[f];
    int front_only = c->solver == V_EDGE, poles = c->shape == S_CYLINDER || (c->shape == S_SPHERE && c->solver == V_BEM);
    if ((front_only && f != FLD_FRONT) || (poles && f != FLD_FRONT && f != FLD_BACK)) {
        ms_error(dg, &p->at_face, "%s '%s': the %s %s of enclosure '%s' has radiators on its %s only", q->kind, q->name,
                 c->shape == S_CYLINDER ? "cylinder" : shapes[c->shape],
                 c->solver == V_EDGE ? "edge model" : c->solver == V_BEM ? "BEM" : "series",
                 m->name, front_only ? "front" : "front and back");
        return -1;
    }
    return f;
}

/* Radiator q on its face and within it: 0 or errors. */
static int place_one(const ms_modelval *m, const card *c, src *q, ms_diag *dg)
{
    const el_place *p = q->p;
    int nerr = 0;
    q->a = p->a;
    q->x = p->given_x ? p->x : 0;
    q->y = p->given_y ? p->y : 0;
    if (c->shape == S_MESH) {
        if (!p->face) {
            ms_error(dg, &p->at, "%s '%s' on the mesh of enclosure '%s' needs face=, the name of its physical "
                     "surface", q->kind, q->name, m->name);
            nerr++;
        }
        if (p->given_x || p->given_y) {
            ms_error(dg, p->given_x ? &p->at_x : &p->at_y, "%s '%s': x= and y= have no meaning on a mesh "
                     "(its physical surface is where it is)", q->kind, q->name);
            nerr++;
        }
        return nerr;
    }
    if ((q->face = place_face(m, c, q, dg)) < 0) return 1;
    if (c->shape == S_SPHERE) {
        if (p->given_x || p->given_y) {
            ms_error(dg, p->given_x ? &p->at_x : &p->at_y, "%s '%s': on the sphere of enclosure '%s' a "
                     "radiator is the cap about its face's axis: x= and y= have no meaning", q->kind, q->name, m->name);
            return 1;
        }
        if (q->a > c->r) {
            ms_error(dg, &p->at_a, "%s '%s': a=%g m is larger than the radius of the sphere of enclosure "
                     "'%s' (%g m)", q->kind, q->name, q->a, m->name, c->r);
            return 1;
        }
        static const double axes[6][3] = {{0, 0, 1}, {0, 0, -1}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
        memcpy(q->ax, axes[q->face], sizeof q->ax);
        return nerr;
    }
    if (c->shape == S_CYLINDER) {
        if (hypot(q->x, q->y) + q->a > c->r * (1 + 1e-9)) {
            ms_error(dg, &p->at, "%s '%s' (a=%g m at x=%g, y=%g) is off the %s disc of enclosure '%s' "
                     "(radius %g m)", q->kind, q->name, q->a, q->x, q->y, faces[q->face], m->name, c->r);
            nerr++;
        }
        return nerr;
    }
    double hu, hv;
    face_size(c, q->face, &hu, &hv);
    if (2 * q->a > 2 * fmin(hu, hv) * (1 + 1e-9)) {
        ms_error(dg, &p->at_a, "%s '%s': a=%g m is larger than the %s face of enclosure '%s' (%g by %g m)",
                 q->kind, q->name, q->a, faces[q->face], m->name, 2 * hu, 2 * hv);
        nerr++;
    } else if (fabs(q->x) + q->a > hu * (1 + 1e-9) || fabs(q->y) + q->a > hv * (1 + 1e-9)) {
        ms_error(dg, &p->at, "%s '%s' (a=%g m at x=%g, y=%g) is off the %s face of enclosure '%s' (%g by %g "
                 "m, x within +-%g and y within +-%g for this radius)", q->kind, q->name, q->a, q->x, q->y,
                 faces[q->face], m->name, 2 * hu, 2 * hv, hu - q->a, hv - q->a);
        nerr++;
    }
    return nerr;
}

/* Each radiator on its face, within it and clear of the others: 0 or errors. */
static int place(const ms_modelval *m, const card *c, src *s, int n, ms_diag *dg)
{
    int nerr = 0, bad[EL_BODY_MAX];
    for (int i = 0; i < n; i++) {
        bad[i] = place_one(m, c, &s[i], dg);
        nerr += bad[i];
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i && !bad[i]; j++) {
            if (bad[j]) continue;
            int overlap;
            if (c->shape == S_MESH) overlap = !strcasecmp(s[i].p->face, s[j].p->face);
            else if (c->shape == S_SPHERE) {
                double cg = s[i].ax[0] * s[j].ax[0] + s[i].ax[1] * s[j].ax[1] + s[i].ax[2] * s[j].ax[2];
                overlap = acos(fmax(-1, fmin(1, cg))) < fld_cap_alpha(c->r, s[i].a) + fld_cap_alpha(c->r, s[j].a);
            } else overlap = s[i].face == s[j].face && hypot(s[i].x - s[j].x, s[i].y - s[j].y) < s[i].a + s[j].a;
            if (overlap) {
                ms_error(dg, &s[i].p->at, "%s '%s' overlaps %s '%s' on enclosure '%s'", s[i].kind, s[i].name,
                         s[j].kind, s[j].name, m->name);
                nerr++;
                break;
            }
        }
    return nerr;
}

/* ---- the mesh= file ---- */

/* The Gmsh file as a field mesh, radiator i's physical surface group i + 1. */
static int read_mesh(const ms_modelval *m, const card *c, const src *s, int n, fld_mesh *out, ms_diag *dg)
{
    char *path = ms_path_beside(m->loc.file ? m->loc.file->path : NULL, c->mesh);
    fea_mesh fm = {0};
    char err[512];
    int rc = 0;
    if (fea_gmsh_read(path, &fm, err, sizeof err)) {
        ms_error(dg, &c->kv_mesh->vloc, "enclosure '%s': %s", m->name, err);
        rc = -1;
    }
    int *grp = rc ? NULL : ms_xcalloc((size_t)(fm.ne ? fm.ne : 1), sizeof *grp);
    for (int i = 0; i < n && !rc; i++) {
        const fea_set *set = fea_mesh_find_set(&fm, s[i].p->face);
        if (!set || set->kind != FEA_SET_ELEMS) {
            ms_error(dg, &s[i].p->at_face, "%s '%s': the mesh '%s' of enclosure '%s' has no physical surface '%s'",
                     s[i].kind, s[i].name, c->mesh, m->name, s[i].p->face);
            rc = -1;
            break;
        }
        for (int q = 0; q < set->n; q++) grp[set->items[q]] = i + 1;
    }
    if (!rc) {
        memset(out, 0, sizeof *out);
        for (int k = 0; k < fm.nn; k++) fld_mesh_add_node(out, fm.xyz[3 * k], fm.xyz[3 * k + 1], fm.xyz[3 * k + 2]);
        for (int e = 0; e < fm.ne; e++) {
            const int *q = fm.conn + 4 * e;
            fld_mesh_add_facet(out, q[0], q[1], q[2], q[3], grp[e]);
        }
        if (fld_mesh_check_closed(out, err, sizeof err)) {
            ms_error(dg, &c->kv_mesh->vloc, "enclosure '%s': the mesh '%s' is no closed surface with outward normals: %s",
                     m->name, c->mesh, err);
            fld_mesh_free(out);
            rc = -1;
        }
        for (int i = 0; i < n && !rc; i++) {
            double area = fld_mesh_group_area(out, i + 1), pa = M_PI * s[i].a * s[i].a;
            if (fabs(area - pa) > 0.05 * area)
                ms_warning(dg, &s[i].p->at_a, "%s '%s': a=%g m gives an area of %g m^2; its surface '%s' has %g "
                           "m^2 (a=%g m), which is what radiates", s[i].kind, s[i].name, s[i].a, pa, s[i].p->face, area,
                           sqrt(area / M_PI));
        }
    }
    ms_free(grp);
    fea_mesh_free(&fm);
    ms_free(path);
    return rc;
}

/* ---- listening points ---- */

/* The point x (m, the listening frame) inside the body of a shape card
 * (a mesh's: its solution tells). */
static int inside(const card *c, const double x[3])
{
    const double tol = 1e-9;
    if (c->shape == S_SPHERE) return hypot(hypot(x[0], x[1]), x[2] + c->r) < c->r * (1 - tol);
    if (c->shape == S_BOX)
        return fabs(x[0]) < c->w / 2 * (1 - tol) && fabs(x[1]) < c->h / 2 * (1 - tol) && x[2] < -tol * c->d &&
               x[2] > -c->d * (1 - tol);
    if (c->shape == S_CYLINDER) return hypot(x[0], x[1]) < c->r * (1 - tol) && x[2] < -tol * c->l && x[2] > -c->l * (1 - tol);
    return 0;
}

/* Every output of the design that listens to a radiator of the body at a
 * distance (spl(), lw(), swl() and di() with r=) has its point outside it:
 * 0, or errors at the outputs. sol: a solution of a mesh's body (NULL: the
 * shape's own test). */
static int check_points(const ms_values *v, const ms_modelval *m, const card *c, const int *elem, int n,
                        const fld_sol *sol, ms_diag *dg)
{
    int nerr = 0;
    const ms_design *dz = v->d;
    for (int i = 0; i < dz->prints.n; i++) {
        const ms_print *p = dz->prints.v[i];
        int mine = 0;
        for (int q = 0; q < p->nelem && !mine; q++)
            for (int j = 0; j < n; j++) mine |= p->elems[q] == elem[j];
        ms_listen g = ms_print_listen(p, v);
        if (!mine || !(g.dist > 0)) continue;
        double x[3];
        ms_listening_point(g.dist, g.angle, g.phi, x);
        for (int k = 0; k < 3; k++) x[k] = fabs(x[k]) < 1e-12 * g.dist ? 0 : x[k];   /* cos(pi) etc. */
        double complex *h = sol ? ms_xmalloc(sizeof *h * (size_t)sol->model->nsrc) : NULL;
        char err[256];
        int in = sol ? fld_pressure(sol, 1, x, h, err, sizeof err) != 0 : inside(c, x);
        ms_free(h);
        if (in) {
            ms_error(dg, &p->loc, "'%s': the listening point (%.4g, %.4g, %.4g) m is inside enclosure '%s'", p->col, x[0],
                     x[1], x[2], m->name);
            nerr++;
        }
    }
    return nerr;
}

/* ---- the model and its sweep ---- */

/* The BEM's model; its messages name each source by its element (a diaphragm's components by its own). */
static fld_model *bem_build(const card *c, const src *s, int n, const fld_vshape *sh, int nsh, fld_medium med,
                            fld_mesh *mesh, char *err, size_t len)
{
    int ns = n;
    for (int i = 0; i < nsh; i++) ns += sh[i].nb;
    char *lab[EL_BODY_MAX];
    const char **names = ms_xmalloc(sizeof *names * (size_t)ns);
    for (int i = 0; i < n; i++) {
        size_t k = strlen(s[i].kind) + strlen(s[i].name) + 4;
        lab[i] = ms_xmalloc(k);
        snprintf(lab[i], k, "%s '%s'", s[i].kind, s[i].name);
        names[i] = lab[i];
    }
    for (int i = 0, q = n; i < nsh; i++)
        for (int b = 0; b < sh[i].nb; b++) names[q++] = lab[sh[i].group - 1];
    fld_bem_opts o = {.per_lambda = c->per_lambda, .threads = 1, .names = names};
    fld_model *r;
    if (c->shape == S_MESH) {
        fld_source *src = ms_xmalloc(sizeof *src * (size_t)ns);
        for (int i = 0; i < n; i++) src[i] = (fld_source){i + 1, NULL};
        for (int i = 0, q = n; i < nsh; i++)
            for (int b = 0; b < sh[i].nb; b++) src[q++] = (fld_source){sh[i].group, NULL, &sh[i], b};
        o.per_lambda = -1;    /* a fixed mesh: its size is told against the sweep as a warning */
        r = fld_bem_new(mesh, src, ns, med, &o, err, len);
        ms_free(src);
    } else {
        fld_patch pt[EL_BODY_MAX];
        fld_cap cap[EL_BODY_MAX];
        for (int i = 0; i < n; i++) {
            pt[i] = (fld_patch){s[i].face, s[i].x, s[i].y, s[i].a};
            cap[i] = (fld_cap){{s[i].ax[0], s[i].ax[1], s[i].ax[2]}, fld_cap_alpha(c->r, s[i].a)};
        }
        fld_body b = {c->shape == S_BOX ? FLD_BODY_BOX : c->shape == S_CYLINDER ? FLD_BODY_CYLINDER : FLD_BODY_SPHERE,
                      {c->shape == S_BOX ? c->w : c->r, c->shape == S_BOX ? c->h : c->l, c->d}, pt, n, cap, n, sh, nsh};
        if (c->shape == S_SPHERE) b.npatch = 0;
        else b.ncap = 0;
        r = fld_bem_body_new(&b, med, &o, err, len);
    }
    for (int i = 0; i < n; i++) ms_free(lab[i]);
    ms_free(names);
    return r;
}

static fld_model *build(const card *c, const src *s, int n, const fld_vshape *sh, int nsh, fld_medium med,
                        fld_mesh *mesh, char *err, size_t len)
{
    if (c->shape == S_SPHERE && c->solver == V_SERIES) {
        fld_cap cap[EL_BODY_MAX];
        for (int i = 0; i < n; i++) {
            memcpy(cap[i].dir, s[i].ax, sizeof cap[i].dir);
            cap[i].alpha = fld_cap_alpha(c->r, s[i].a);
        }
        return fld_sphere_new(c->r, cap, n, med, err, len);
    }
    if (c->solver == V_EDGE) {
        fld_piston p[EL_BODY_MAX];
        for (int i = 0; i < n; i++) p[i] = (fld_piston){s[i].x, s[i].y, s[i].a};
        fld_baffle b = {c->shape == S_BOX ? FLD_BAFFLE_RECT : FLD_BAFFLE_DISC, c->w, c->h, c->r, 1.5 * M_PI};
        return fld_edge_new(&b, p, n, med, err, len);
    }
    return bem_build(c, s, n, sh, nsh, med, mesh, err, len);
}

static void body_free(void *p)
{
    el_body *b = p;
    for (int k = 0; k < b->nf; k++) fld_sol_free(b->sol[k]);
    fld_model_free(b->m);
    fld_mesh_free(&b->mesh);
    ms_cache_close(&b->entry);   /* after the solutions that use it */
    ms_free(b->near);
    ms_free(b->far);
    ms_free(b->memo_p);
    pthread_mutex_destroy(&b->lock);
    ms_free(b->sol);
    ms_free(b->Z);
    ms_free(b->W);
    ms_free(b->elem);
    ms_free(b->shape0);
    ms_free(b);
}

typedef struct sweepctx { el_body *b; const int *at; } sweepctx;

/* The Gram matrix of the sources' far fields, by polarisation of the
 * library's power integral P(a) = 1/(2 rho c) integral |sum a_j F_j|^2:
 * G = 2 (the RMS power's), G_ii = 2 P(e_i), Re G_ij from P(e_i + e_j),
 * Im G_ij from P(e_i + j e_j). */
static void gram(const fld_sol *s, int n, double complex *G)
{
    double complex a[EL_BODY_MAX] = {0};
    double d[EL_BODY_MAX];
    for (int i = 0; i < n; i++) {
        a[i] = 1;
        d[i] = fld_power_far(s, a, 0);
        a[i] = 0;
        G[i * n + i] = 2 * d[i];
    }
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            a[i] = 1;
            a[j] = 1;
            double re = (fld_power_far(s, a, 0) - d[i] - d[j]) / 2;
            a[j] = I;
            double im = (d[i] + d[j] - fld_power_far(s, a, 0)) / 2;
            a[i] = a[j] = 0;
            G[i * n + j] = 2 * (re + I * im);
            G[j * n + i] = conj(G[i * n + j]);
        }
}

static void each(const fld_sol *s, int k, void *ctx)
{
    const sweepctx *c = ctx;
    size_t at = (size_t)c->at[k] * (size_t)(c->b->n * c->b->n);
    fld_z(s, c->b->Z + at);
    if (c->b->W) gram(s, c->b->n, c->b->W + at);
}

/* What the body's field depends on, as bytes (the key of the run's store
 * and of the disk cache, util/diskcache.h): the card, the mesh file's bytes,
 * the radiators' places, the medium and the frequencies. The version names
 * the solvers' numbers: a change to them that changes a result changes it. */
static void body_key(const ms_modelval *m, const card *c, const src *s, int n, fld_medium med, const ms_sweep *sw,
                     ms_bytes *k)
{
    memset(k, 0, sizeof *k);
    ms_bytes_str(k, "msspice-body-2");
    for (int i = 0; i < m->n; i++) {
        ms_bytes_str(k, m->kv[i].key);
        if (m->kv[i].isnum) { ms_bytes_put(k, "n", 1); ms_bytes_put(k, &m->kv[i].num, sizeof m->kv[i].num); }
        else { ms_bytes_put(k, "t", 1); ms_bytes_str(k, m->kv[i].text); }
    }
    if (c->mesh) {
        char *path = ms_path_beside(m->loc.file ? m->loc.file->path : NULL, c->mesh);
        uint64_t h = ms_path_digest(MS_HASH_INIT, path);
        ms_free(path);
        ms_bytes_put(k, &h, sizeof h);
    }
    for (int i = 0; i < n; i++) {
        double v[3] = {s[i].a, s[i].p->given_x ? s[i].x : 0, s[i].p->given_y ? s[i].y : 0};
        ms_bytes_put(k, v, sizeof v);
        ms_bytes_str(k, s[i].p->face ? s[i].p->face : "");
    }
    ms_bytes_put(k, &med, sizeof med);
    ms_bytes_put(k, &sw->n, sizeof sw->n);
    ms_bytes_put(k, sw->f, sizeof(double) * (size_t)sw->n);
}

/* A disk cache entry (the BEM's only: the series and the edge model are
 * closed forms, faster to compute than to read): the radiator count, the
 * frequency count and 8 zeros, Z (nf n n), then per frequency of the sweep
 * the length of its solution's bytes (0 at 0 Hz) and 8 zeros, the bytes
 * (fld_sol_save) and zeros up to a multiple of 16, then the length of what
 * the model built for them (fld_model_save_built: the meshes, which a hit
 * then does not build again), 8 zeros and its bytes. Every part starts on
 * a multiple of 16 bytes of the payload (itself aligned: util/diskcache.h),
 * so that a hit's solutions use their pressures in place in the mapped
 * entry (fld_sol_load's borrow). 3: the checksum XXH3's, the parts aligned. */
static const char magic[16] = "MSSPICE-FLD-3\n";

/* a part's length, then 8 zeros */
static void put_len(ms_bytes *pay, uint64_t n)
{
    uint64_t hd[2] = {n, 0};
    ms_bytes_put(pay, hd, sizeof hd);
}

static void cache_write(const el_body *b, const char *path, uint64_t key, const ms_bytes *ck)
{
    ms_bytes pay = {0};
    int32_t hd[4] = {b->n, b->nf, 0, 0};
    ms_bytes_put(&pay, hd, sizeof hd);
    ms_bytes_put(&pay, b->Z, sizeof *b->Z * (size_t)b->nf * (size_t)(b->n * b->n));
    for (int k = 0; k < b->nf; k++) {
        uint64_t n = b->sol[k] ? fld_sol_save(b->sol[k], NULL) : 0;
        put_len(&pay, n);
        if (pay.n + n > pay.cap) {
            pay.cap = 2 * (pay.n + n);
            pay.b = ms_xrealloc(pay.b, pay.cap);
        }
        if (n) fld_sol_save(b->sol[k], pay.b + pay.n);
        pay.n += n;
        ms_bytes_align(&pay, 16);
    }
    uint64_t nm = fld_model_save_built(b->m, NULL);
    put_len(&pay, nm);
    if (pay.n + nm > pay.cap) {
        pay.cap = pay.n + nm;
        pay.b = ms_xrealloc(pay.b, pay.cap);
    }
    if (nm) fld_model_save_built(b->m, pay.b + pay.n);
    pay.n += nm;
    ms_cache_write(path, magic, key, ck, pay.b, pay.n);
    ms_free(pay.b);
}

/* the length of the part at *at of the npay bytes (its 8 zeros checked), *at past it; 0 if cut short */
static int get_len(const unsigned char *pay, size_t npay, size_t *at, uint64_t *n)
{
    uint64_t hd[2];
    if (npay - *at < sizeof hd) return 0;
    memcpy(hd, pay + *at, sizeof hd);
    *at += sizeof hd;
    *n = hd[0];
    return hd[1] == 0 && hd[0] <= npay - *at;
}

/* 0 the entry read into b (its Z and solutions, which use the entry's bytes in
 * place: b->entry keeps it mapped); -1 none; 1 damaged (why). */
static int cache_read(el_body *b, const ms_sweep *sw, const char *path, uint64_t key, const ms_bytes *ck,
                      int threads, const char **why)
{
    ms_cache_view v;
    size_t nz = sizeof *b->Z * (size_t)b->nf * (size_t)(b->n * b->n);
    int rc = ms_cache_open(path, magic, key, ck, &v, why);
    if (rc) return rc;
    const unsigned char *pay = v.pay;
    size_t npay = v.npay;
    int32_t hd[4] = {0, 0, 1, 1};
    if (npay >= sizeof hd) memcpy(hd, pay, sizeof hd);
    size_t at = sizeof hd + nz;
    if (hd[0] != b->n || hd[1] != b->nf || hd[2] || hd[3] || npay < at) rc = 1;
    else memcpy(b->Z, pay + sizeof hd, nz);
    char err[256];
    /* the model's built part first (after the solutions), so that loading them builds nothing */
    size_t sol0 = at;
    for (int k = 0; !rc && k < b->nf; k++) {
        uint64_t n;
        if (!get_len(pay, npay, &at, &n) || (n == 0) != !(sw->f[k] > 0)) { rc = 1; break; }
        at += (size_t)n;
        at += (16 - at % 16) % 16;
        if (at > npay) rc = 1;
    }
    uint64_t nm = 0;
    if (!rc && (!get_len(pay, npay, &at, &nm) || nm != npay - at ||
                fld_model_load_built(b->m, pay + at, (size_t)nm, threads, err, sizeof err)))
        rc = 1;
    size_t q = sol0;
    for (int k = 0; !rc && k < b->nf; k++) {
        uint64_t n = 0;
        get_len(pay, npay, &q, &n);   /* checked above */
        if (n && !(b->sol[k] = fld_sol_load(b->m, sw->f[k], pay + q, (size_t)n, 1, err, sizeof err))) rc = 1;
        q += (size_t)n;
        q += (16 - q % 16) % 16;
    }
    if (rc) {
        *why = "it holds another body's solutions";
        for (int k = 0; k < b->nf; k++) { fld_sol_free(b->sol[k]); b->sol[k] = NULL; }
        ms_cache_close(&v);
    } else b->entry = v;
    return rc;
}

/* Where a diaphragm's flat velocity field lies on the body (fld_vshape's
 * frame): its patch's centre and its face's axes; on a sphere the tangent
 * plane at the cap's pole; on a mesh its physical surface's centroid, mean
 * normal as the axis and the listening frame's x (y if the normal is near
 * x) turned into that plane as U. */
static void shape_frame(const card *c, const src *q, const fld_mesh *mesh, int group, fld_vshape *sh)
{
    double o[3] = {0}, U[3] = {1, 0, 0}, V[3] = {0, 1, 0};
    if (c->shape == S_BOX) fld_box_face_frame(c->w, c->h, c->d, q->face, o, U, V);
    else if (c->shape == S_CYLINDER || c->shape == S_SPHERE) {
        int back = c->shape == S_SPHERE ? q->ax[2] < 0 : q->face == FLD_BACK;
        o[2] = back ? (c->shape == S_SPHERE ? -2 * c->r : -c->l) : 0;
        U[0] = back ? -1 : 1;
    } else {
        double n[3] = {0}, area = 0;
        for (int e = 0; e < mesh->ne; e++) {
            if (mesh->group[e] != group) continue;
            fld_facet f;
            fld_mesh_facet(mesh, e, &f);
            for (int k = 0; k < 3; k++) o[k] += f.area * f.c[k], n[k] += f.area * f.n[k];
            area += f.area;
        }
        double ln = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int k = 0; k < 3; k++) o[k] /= area, n[k] /= ln;
        double x[3] = {fabs(n[0]) > 0.9 ? 0 : 1, fabs(n[0]) > 0.9 ? 1 : 0, 0}, d = x[0] * n[0] + x[1] * n[1];
        for (int k = 0; k < 3; k++) U[k] = x[k] - d * n[k];
        double lu = sqrt(U[0] * U[0] + U[1] * U[1] + U[2] * U[2]);
        for (int k = 0; k < 3; k++) U[k] /= lu;
        V[0] = n[1] * U[2] - n[2] * U[1];
        V[1] = n[2] * U[0] - n[0] * U[2];
        V[2] = n[0] * U[1] - n[1] * U[0];
    }
    if (c->shape == S_BOX || c->shape == S_CYLINDER)
        for (int k = 0; k < 3; k++) o[k] += q->x * U[k] + q->y * V[k];
    memcpy(sh->o, o, sizeof o);
    memcpy(sh->U, U, sizeof U);
    memcpy(sh->V, V, sizeof V);
    sh->group = group;
}

const el_body *el_body_solve(const ms_prep *pp, const char *model, const ms_loc *loc)
{
    const ms_modelval *m = ms_prep_model(pp, model);
    const ms_values *v = pp->v;
    const ms_sweep *sw = ms_prep_sweep(pp);
    card c;
    if (read_card(m, &c, pp->d)) return NULL;
    int ne = v->d->elems.n, n = 0;
    src s[EL_BODY_MAX];
    el_place pl[EL_BODY_MAX];
    int idx[EL_BODY_MAX], nfea = 0, fea_at[EL_BODY_MAX];
    fld_vshape sh[EL_BODY_MAX];   /* the diaphragms' velocity fields (zfeafield.h) */
    for (int i = 0; i < ne && n < EL_BODY_MAX; i++) {
        int rad = !el_radiator_place(&v->el[i], &pl[n]), fea = !rad && !el_zfea_place(&v->el[i], &pl[n]);
        if (!(rad || fea) || strcmp(pl[n].enclosure, model)) continue;
        if (fea && c.solver != V_BEM) {
            ms_error(pp->d, &pl[n].at, "%s '%s' on enclosure '%s': a diaphragm's own velocity field radiates "
                     "through the BEM only (the %s model has pistons of uniform velocity): give the enclosure "
                     "solver=bem", v->el[i].type->prefix, v->el[i].name, model, solvers[c.solver]);
            for (int q = 0; q < nfea; q++) fld_vshape_free(&sh[q]);
            return NULL;
        }
        if (fea) {
            double area;
            if (el_zfea_vshape(&v->el[i], pp, &sh[nfea], &area)) {
                for (int q = 0; q < nfea; q++) fld_vshape_free(&sh[q]);
                return NULL;
            }
            pl[n].a = sqrt(area / M_PI);   /* its piston: the radiating area's disc */
            fea_at[nfea++] = n;
        }
        s[n] = (src){.p = &pl[n], .kind = rad ? "radiator" : v->el[i].type->prefix, .name = v->el[i].name};
        idx[n++] = i;
    }
    fld_medium med = {v->med.rho, v->med.c};
    int N = n;   /* the sources: the pistons, then the diaphragms' shapes */
    for (int q = 0; q < nfea; q++) N += sh[q].nb;
#define SH_FREE() for (int q = 0; q < nfea; q++) fld_vshape_free(&sh[q])
    if (place(m, &c, s, n, pp->d)) { SH_FREE(); return NULL; }
    if (c.shape != S_MESH && check_points(v, m, &c, idx, n, NULL, pp->d)) { SH_FREE(); return NULL; }
    ms_bytes ck;
    body_key(m, &c, s, n, med, sw, &ck);
    for (int q = 0; q < nfea; q++) {   /* a diaphragm's field: its nodes, facets and shapes */
        ms_bytes_put(&ck, &fea_at[q], sizeof fea_at[q]);
        ms_bytes_put(&ck, &sh[q].nb, sizeof sh[q].nb);
        ms_bytes_put(&ck, sh[q].uv, sizeof(double) * 2 * (size_t)sh[q].nn);
        ms_bytes_put(&ck, sh[q].conn, sizeof(int) * 4 * (size_t)sh[q].ne);
        ms_bytes_put(&ck, sh[q].val, sizeof(double) * (size_t)sh[q].nb * (size_t)sh[q].nn);
    }
    uint64_t key = ms_hash(MS_HASH_INIT, ck.b, ck.n);
    /* in the run's store also the sources' elements: two equal cards with
     * equal radiators are two bodies, each knowing its own (the disk's
     * entry, of the solution alone, is shared) */
    uint64_t skey = ms_hash(key, idx, sizeof(int) * (size_t)n);
    el_body *b = ms_store_get(pp->store, MS_STORE_FIELD, skey);
    if (b) { SH_FREE(); ms_free(ck.b); return b; }
    b = ms_xcalloc(1, sizeof *b);
    b->n = N;
    b->nf = sw->n;
    b->elem = ms_xmalloc(sizeof(int) * (size_t)N);
    b->shape0 = ms_xmalloc(sizeof(int) * (size_t)N);
    for (int i = 0; i < N; i++) b->elem[i] = i < n ? idx[i] : -1, b->shape0[i] = -1;
    for (int q = 0, at = n; q < nfea; at += sh[q++].nb) b->shape0[fea_at[q]] = at;
    b->Z = ms_xcalloc((size_t)(sw->n ? sw->n : 1) * (size_t)(N * N), sizeof *b->Z);
    b->sol = ms_xcalloc((size_t)(sw->n ? sw->n : 1), sizeof *b->sol);
    b->near = ms_xcalloc((size_t)(sw->n ? sw->n : 1), sizeof *b->near);
    b->far = ms_xcalloc((size_t)(sw->n ? sw->n : 1), sizeof *b->far);
    b->memo_p = ms_xcalloc(2 * (size_t)(sw->n ? sw->n : 1) * (size_t)N, sizeof *b->memo_p);
    for (int k = 0; k < (sw->n ? sw->n : 1); k++) {
        b->near[k].p = b->memo_p + (size_t)(2 * k) * (size_t)N;
        b->far[k].p = b->memo_p + (size_t)(2 * k + 1) * (size_t)N;
    }
    pthread_mutex_init(&b->lock, NULL);
    if (c.solver == V_EDGE) b->W = ms_xcalloc((size_t)(sw->n ? sw->n : 1) * (size_t)(n * n), sizeof *b->W);
    char err[512];
    if (c.shape == S_MESH && read_mesh(m, &c, s, n, &b->mesh, pp->d)) { SH_FREE(); body_free(b); ms_free(ck.b); return NULL; }
    int threads = ms_common_threads(pp->cm);
    for (int q = 0; q < nfea; q++) shape_frame(&c, &s[fea_at[q]], &b->mesh, fea_at[q] + 1, &sh[q]);
    b->m = build(&c, s, n, sh, nfea, med, &b->mesh, err, sizeof err);
    if (!b->m) {
        SH_FREE();
        ms_error(pp->d, &m->loc, "enclosure '%s': %s", m->name, err);
        body_free(b);
        ms_free(ck.b);
        return NULL;
    }
    /* the disk cache: the BEM's solutions (util/diskcache.h), unless --no-cache */
    int cached = !pp->cm->no_cache && pp->cm->cache_dir && fld_can_save(b->m);
    char *path = cached ? ms_cache_path(pp->cm->cache_dir, key, "field") : NULL;
    const char *why = NULL;
    int cr = cached ? cache_read(b, sw, path, key, &ck, threads, &why) : -1;
    if (cr == 1) {
        ms_warning(pp->d, &m->loc, "enclosure '%s': the cache entry %s is damaged (%s): computed again and replaced",
                   m->name, path, why);
        fld_model_free(b->m);   /* and whatever the model took from it */
        if (!(b->m = build(&c, s, n, sh, nfea, med, &b->mesh, err, sizeof err))) {
            SH_FREE();
            ms_error(pp->d, &m->loc, "enclosure '%s': %s", m->name, err);
            body_free(b);
            ms_free(ck.b);
            ms_free(path);
            return NULL;
        }
    }
    SH_FREE();
#undef SH_FREE
    double fmax = 0;
    int np = 0, *at = ms_xmalloc(sizeof(int) * (size_t)(sw->n ? sw->n : 1));
    double *f = ms_xmalloc(sizeof(double) * (size_t)(sw->n ? sw->n : 1));
    for (int k = 0; k < sw->n; k++)
        if (sw->f[k] > 0) {   /* at 0 Hz nothing radiates: Z = 0, no field */
            at[np] = k;
            f[np++] = sw->f[k];
            fmax = fmax > sw->f[k] ? fmax : sw->f[k];
        }
    if (c.shape == S_MESH && fmax > 0 && fld_mesh_check_freq(&b->mesh, fmax, med.c, c.per_lambda, err, sizeof err))
        ms_warning(pp->d, &c.kv_mesh->vloc, "enclosure '%s': %s", m->name, err);
    int rc = 0;
    if (cr) {
        fld_sol **keep = ms_xcalloc((size_t)(np ? np : 1), sizeof *keep);
        sweepctx sc = {b, at};
        rc = fld_sweep_keep(b->m, f, np, threads, each, &sc, keep, err, sizeof err);
        for (int q = 0; q < np; q++) b->sol[at[q]] = keep[q];
        ms_free(keep);
        if (!rc) {
            pp->cm->st.field_solves++;
            if (cached) cache_write(b, path, key, &ck);
        }
    }
    ms_free(at);
    ms_free(f);
    ms_free(path);
    ms_free(ck.b);
    if (rc) {
        ms_error(pp->d, &m->loc, "enclosure '%s': %s", m->name, err);
        body_free(b);
        return NULL;
    }
    (void)loc;
    ms_store_put(pp->store, MS_STORE_FIELD, skey, b, body_free, 0);
    for (int k = 0; c.shape == S_MESH && k < b->nf; k++)
        if (b->sol[k]) return check_points(v, m, &c, idx, n, b->sol[k], pp->d) ? NULL : b;
    return b;
}

int el_body_index(const el_body *b, const ms_elem *e)
{
    for (int i = 0; i < b->n; i++)
        if (b->elem[i] == e->index) return i;
    return -1;
}

int el_body_count(const el_body *b) { return b->n; }

int el_body_elem(const el_body *b, int j) { return j >= 0 && j < b->n ? b->elem[j] : -1; }

const double complex *el_body_z(const el_body *b, int k) { return b->Z + (size_t)k * (size_t)(b->n * b->n); }

const double complex *el_body_w(const el_body *b, int k)
{
    return (b->W ? b->W : b->Z) + (size_t)k * (size_t)(b->n * b->n);
}

/* point k's field at x (far: along the direction x) of every source, from
 * the memo when x is the last asked for */
static int field_all(const el_body *bc, int k, int far, const double x[3], double complex *p)
{
    el_body *b = (el_body *)bc;
    struct memo *m = (far ? b->far : b->near) + k;
    size_t sz = sizeof *p * (size_t)b->n;
    int hit = 0, rc = 0;
    pthread_mutex_lock(&b->lock);
    if (m->have && m->at[0] == x[0] && m->at[1] == x[1] && m->at[2] == x[2]) {
        memcpy(p, m->p, sz);
        rc = m->rc;
        hit = 1;
    }
    pthread_mutex_unlock(&b->lock);
    if (hit) return rc;
    char err[256];
    if (far) fld_far(b->sol[k], 1, x, p);
    else rc = fld_pressure(b->sol[k], 1, x, p, err, sizeof err);
    pthread_mutex_lock(&b->lock);
    m->have = 1;
    m->rc = rc;
    for (int c = 0; c < 3; c++) m->at[c] = x[c];
    memcpy(m->p, p, sz);
    pthread_mutex_unlock(&b->lock);
    return rc;
}

int el_body_pressure_all(const el_body *b, int k, const double at[3], double complex *h)
{
    for (int j = 0; j < b->n; j++) h[j] = 0;
    if (!b->sol[k]) return 0;
    if (field_all(b, k, 0, at, h)) {
        for (int j = 0; j < b->n; j++) h[j] = NAN;
        return -1;
    }
    return 0;
}

void el_body_far_all(const el_body *b, int k, const double dir[3], double complex *h)
{
    for (int j = 0; j < b->n; j++) h[j] = 0;
    if (b->sol[k]) field_all(b, k, 1, dir, h);
}

int el_body_pressure(const el_body *b, int k, int j, const double at[3], double complex *h)
{
    double complex *p = ms_xmalloc(sizeof *p * (size_t)b->n);
    int rc = el_body_pressure_all(b, k, at, p);
    *h = p[j];
    ms_free(p);
    return rc;
}

void el_body_far(const el_body *b, int k, int j, const double dir[3], double complex *h)
{
    double complex *p = ms_xmalloc(sizeof *p * (size_t)b->n);
    el_body_far_all(b, k, dir, p);
    *h = p[j];
    ms_free(p);
}

int el_body_shape0(const el_body *b, int j) { return j >= 0 && j < b->n ? b->shape0[j] : -1; }

/* the shapes follow one another in the diaphragms' order: up to the next one's first, or the last source */
int el_body_nshape(const el_body *b, int j)
{
    int s0 = el_body_shape0(b, j), end = b->n;
    if (s0 < 0) return 0;
    for (int i = 0; i < b->n; i++)
        if (b->shape0[i] > s0 && b->shape0[i] < end) end = b->shape0[i];
    return end - s0;
}
