#include "optimize.h"
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../core/batch.h"
#include "../util/csv.h"
#include "../util/eseries.h"
#include "../util/mpi.h"
#include "../util/xalloc.h"
#include "pagmo.h"
#include "dots.h"
#include "meas.h"
#include "step.h"

#define MAXVARS 15               /* the variants' columns: design and the variables */
#define MAXCONS 32
#define MAXOBJ 8                 /* the objectives of a pareto search */

enum { C_LE, C_EQ };

/* A constraint: its measure (lhs - rhs, or rhs - lhs for >=), its sides (whose
 * size scales the roundoff allowance), its kind and its tol= (0: none). */
typedef struct optcons { int meas; int kind; double tol; ms_loc loc; const ms_expr *lhs, *rhs; } optcons;

struct ms_optplan {
    int method, maximize, nv, objmeas;
    int nobj, objm[MAXOBJ], omax[MAXOBJ];   /* the objectives (nobj 1: objm[0] is objmeas), and their senses */
    const char *oname[MAXOBJ];
    int pop, gen;                /* a population method's size and generations */
    const char *name[MAXVARS];
    int slot[MAXVARS];
    const ms_expr *start[MAXVARS], *lo[MAXVARS], *hi[MAXVARS];
    int series[MAXVARS];         /* the variable's E series for the post-step (0: none) */
    double xtol, ftol, maxtime, step;
    int maxeval;
    unsigned long seed;
    int nc;
    optcons c[MAXCONS];
    ms_loc loc;
};

/* pg: pagmo's population method (0: NLopt's alg); multi: several objectives; pop, gen: the defaults */
static const struct { const char *name; nlopt_algorithm alg; int grad, cons, global, pg, multi, pop, gen; } methods[] = {
    {"sqp", NLOPT_LD_SLSQP, 1, 1, 0},        {"cobyla", NLOPT_LN_COBYLA, 0, 1, 0},
    {"bobyqa", NLOPT_LN_BOBYQA, 0, 0, 0},    {"neldermead", NLOPT_LN_NELDERMEAD, 0, 0, 0},
    {"direct", NLOPT_GN_DIRECT_L, 0, 0, 1},  {"crs", NLOPT_GN_CRS2_LM, 0, 0, 1},
    {"isres", NLOPT_GN_ISRES, 0, 1, 1},      {"mlsl", NLOPT_G_MLSL_LDS, 1, 0, 1},
    {"de", 0, 0, 1, 1, MS_PG_DE, 0, 20, 100},          {"sade", 0, 0, 1, 1, MS_PG_SADE, 0, 20, 100},
    {"cmaes", 0, 0, 1, 1, MS_PG_CMAES, 0, 20, 100},    {"pso", 0, 0, 1, 1, MS_PG_PSO, 0, 20, 100},
    {"pareto", 0, 0, 1, 1, MS_PG_NSGA2, 1, 40, 100},   {"nsga2", 0, 0, 1, 1, MS_PG_NSGA2, 1, 40, 100},
};
#define NMETHODS (int)(sizeof methods / sizeof methods[0])

int ms_optimize_given(const ms_design *dsn) { return dsn->opt != NULL; }

static int number(const nl_item *it, double *v, ms_diag *dg)
{
    char *end;
    *v = it->text ? strtod(it->text, &end) : 0;
    if (!it->text || end == it->text || *end) {
        ms_error(dg, &it->loc, "expected a number, found '%s'", nl_item_text(it));
        return -1;
    }
    return 0;
}

static void read_optimize(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (dsn->opt) { ms_error(dg, &c->loc, "one .optimize line a deck"); return; }
    if (dsn->steps || dsn->doe) { ms_error(dg, &c->loc, ".optimize does not go with .step or .doe: its evaluations are the variants"); return; }
    struct ms_optplan *p = ms_alloc(A, sizeof *p);
    p->loc = c->loc;
    p->xtol = 1e-6, p->ftol = 1e-10, p->step = 1e-5, p->maxeval = 500, p->seed = 1, p->method = -1;
    int i = 0, series_all = 0;
    if (i < c->nit && nl_is_word(c->it[i]))
        for (int m = 0; m < NMETHODS; m++)
            if (!strcasecmp(c->it[i]->text, methods[m].name)) p->method = (int)m;
    if (p->method < 0) {
        ms_error(dg, i < c->nit ? &c->it[i]->loc : &c->loc,
                 ".optimize needs a method: sqp, cobyla, bobyqa, neldermead, direct, crs, isres, mlsl; de, sade, "
                 "cmaes, pso; or pareto (nsga2) with several objectives");
        return;
    }
    i++;
    const int pg = methods[p->method].pg;
    p->pop = methods[p->method].pop, p->gen = methods[p->method].gen;
    const ms_expr *obj = NULL;
    ms_loc objloc = c->loc;
    if (methods[p->method].multi) {
        /* the objectives, each after its sense (min where none is given; a sense holds for those after it) */
        int mx = 0;
        while (i < c->nit && !nl_is_key(c, i)) {
            const nl_item *it = c->it[i];
            if (nl_is_word(it) && (!strcasecmp(it->text, "max") || !strcasecmp(it->text, "min"))) {
                mx = !strcasecmp(it->text, "max");
                i++;
                continue;
            }
            if (p->nobj == MAXOBJ) { ms_error(dg, &it->loc, "a pareto search takes at most %d objectives", MAXOBJ); return; }
            const ms_expr *e = nl_item_expr(it, A, dg);
            if (!e) return;
            char nm[32];
            snprintf(nm, sizeof nm, "opt_o%d", p->nobj + 1);
            int m = ms_meas_add_param(dsn, ms_strdup(A, nm), e, it->loc, dg);
            if (m < 0) return;
            p->oname[p->nobj] = nl_is_word(it) ? ms_strlower(A, it->text) : ms_strdup(A, nm);
            p->omax[p->nobj] = mx;
            p->objm[p->nobj++] = m;
            i++;
        }
        if (p->nobj < 2) {
            ms_error(dg, p->nobj ? &c->it[i - 1]->loc : &c->loc,
                     ".optimize %s needs two objectives or more (measures or {expressions}, each after min or max); "
                     "one objective is searched by de, sade, cmaes or pso", methods[p->method].name);
            return;
        }
        p->objmeas = p->objm[0];
        goto options;
    }
    if (i >= c->nit || !nl_is_word(c->it[i]) || (strcasecmp(c->it[i]->text, "max") && strcasecmp(c->it[i]->text, "min"))) {
        ms_error(dg, i < c->nit ? &c->it[i]->loc : &c->loc, ".optimize %s needs max or min, then the objective",
                 methods[p->method].name);
        return;
    }
    p->maximize = !strcasecmp(c->it[i++]->text, "max");
    if (i >= c->nit || nl_is_key(c, i)) { ms_error(dg, &c->loc, ".optimize needs an objective: a measure or {expression}"); return; }
    obj = nl_item_expr(c->it[i], A, dg);
    objloc = c->it[i++]->loc;
    if (!obj) return;
    if (i < c->nit && !nl_is_key(c, i)) {
        ms_error(dg, &c->it[i]->loc, ".optimize %s takes one objective; .optimize pareto searches several", methods[p->method].name);
        return;
    }
options:
    while (i < c->nit) {
        if (!nl_is_key(c, i) || i + 2 >= c->nit) {
            ms_error(dg, &c->it[i]->loc, ".optimize variables are NAME=START,LO,HI, options KEY=VALUE; found '%s'",
                     nl_item_text(c->it[i]));
            return;
        }
        const nl_item *key = c->it[i];
        const char *name = ms_strlower(A, key->text);
        i += 2;
        double v;
        if (!strcmp(name, "series")) {   /* every variable's series, unless its own says otherwise */
            int sr = nl_is_word(c->it[i]) ? ms_eseries_parse(c->it[i]->text) : 0;
            if (!sr) { ms_error(dg, &c->it[i]->loc, "series= is E6, E12, E24, E48 or E96, found '%s'", nl_item_text(c->it[i])); return; }
            series_all = sr;
            i++;
            continue;
        }
        if (!strcmp(name, "method")) {   /* pareto's method: NSGA-II is the one for several objectives */
            const nl_item *v = c->it[i];
            int m = -1;
            for (int k = 0; nl_is_word(v) && k < NMETHODS; k++)
                if (!strcasecmp(v->text, methods[k].name)) m = k;
            if (!methods[p->method].multi) {
                ms_error(dg, &key->loc, "method= chooses a pareto search's method; .optimize %s searches one objective",
                         methods[p->method].name);
                return;
            }
            if (m < 0 || !methods[m].multi || !strcmp(methods[m].name, "pareto")) {
                ms_error(dg, &v->loc, "a pareto search's method is nsga2; '%s' is %s", nl_item_text(v),
                         m >= 0 ? "a single-objective method" : "no method");
                return;
            }
            i++;
            continue;
        }
        int nlopt_only = !strcmp(name, "xtol") || !strcmp(name, "ftol") || !strcmp(name, "maxtime") ||
                         !strcmp(name, "step") || !strcmp(name, "maxeval");
        int pg_only = !strcmp(name, "pop") || !strcmp(name, "gen");
        if ((nlopt_only && pg) || (pg_only && !pg)) {
            ms_error(dg, &key->loc, "%s= is no option of .optimize %s (%s)", name, methods[p->method].name,
                     pg ? "a population method takes pop=, gen= and seed=" : "pop= and gen= are the population methods'");
            return;
        }
        if (pg_only) {
            if (number(c->it[i], &v, dg)) return;
            int ispop = !strcmp(name, "pop"), multi = methods[p->method].multi;
            if (v != floor(v) || (ispop ? v < 8 || v > 100000 || (multi && fmod(v, 4) != 0) : v < 1 || v > 100000)) {
                ms_error(dg, &c->it[i]->loc, "%s=%g is out of its range (%s)", name, v,
                         !ispop ? "a whole number from 1 to 100000" : multi ? "a multiple of 4 from 8 to 100000"
                                                                        : "a whole number from 8 to 100000");
                return;
            }
            if (ispop) p->pop = (int)v;
            else p->gen = (int)v;
            i++;
            continue;
        }
        if (nlopt_only || !strcmp(name, "seed")) {
            if (number(c->it[i], &v, dg)) return;
            if (pg && !strcmp(name, "seed") && v > 4294967295.0) {   /* pagmo's seeds are unsigned 32-bit */
                ms_error(dg, &c->it[i]->loc, "seed=%g is out of its range (below 2^32 for a population method)", v);
                return;
            }
            if (!(v >= 0) || (!strcmp(name, "step") && !(v > 0 && v < 0.1)) ||
                ((!strcmp(name, "maxeval") || !strcmp(name, "seed")) && v != floor(v))) {
                ms_error(dg, &c->it[i]->loc, "%s=%g is out of its range (%s)", name, v,
                         !strcmp(name, "step") ? "0 < step < 0.1" : !strcmp(name, "maxeval") || !strcmp(name, "seed")
                                                                      ? "a whole number, not negative" : "not negative");
                return;
            }
            if (!strcmp(name, "xtol")) p->xtol = v;
            else if (!strcmp(name, "ftol")) p->ftol = v;
            else if (!strcmp(name, "maxtime")) p->maxtime = v;
            else if (!strcmp(name, "step")) p->step = v;
            else if (!strcmp(name, "maxeval")) p->maxeval = (int)v;
            else p->seed = (unsigned long)v;
            i++;
            continue;
        }
        if (p->nv == MAXVARS - 1) { ms_error(dg, &key->loc, "at most %d variables", MAXVARS - 1); return; }
        const ms_expr *e[3];
        int n = 0, sr = -1;
        while (i < c->nit && !nl_is_key(c, i) && n < 4) {
            if (c->it[i]->k == NL_I_COMMA) { i++; continue; }
            if (!nl_is_value(c->it[i])) break;
            if (n == 3 && sr < 0 && nl_is_word(c->it[i]) && (sr = ms_eseries_parse(c->it[i]->text))) { i++; continue; }
            if (n == 3) { n = 4; break; }
            if (!(e[n++] = nl_item_expr(c->it[i], A, dg))) return;
            i++;
        }
        if (n != 3) { ms_error(dg, &key->loc, "variable '%s' needs START,LO,HI (and optionally its series, E12)", name); return; }
        int slot = ms_scope_find_local(dsn->global, name);
        if (slot < 0) slot = ms_scope_param(dsn->global, name, e[0], dsn->global, key->loc);
        int k = p->nv++;
        p->name[k] = name, p->slot[k] = slot, p->start[k] = e[0], p->lo[k] = e[1], p->hi[k] = e[2];
        p->series[k] = sr > 0 ? sr : -1;
    }
    for (int k = 0; k < p->nv; k++)
        if (p->series[k] < 0) p->series[k] = series_all;
    if (!p->nv) { ms_error(dg, &c->loc, ".optimize needs at least one variable NAME=START,LO,HI"); return; }
    for (int k = 0; k < p->nv && methods[p->method].multi; k++)
        if (p->series[k]) {
            ms_error(dg, &c->loc, ".optimize %s: a series post-step rounds one optimum, and a front has many (round the "
                     "design chosen from it with -D)", methods[p->method].name);
            return;
        }
    if (!p->nobj) {
        if ((p->objmeas = ms_meas_add_param(dsn, "opt_objective", obj, objloc, dg)) < 0) return;
        p->nobj = 1, p->objm[0] = p->objmeas, p->omax[0] = p->maximize, p->oname[0] = "objective";
    }
    dsn->opt = p;
}

/* .constraint {EXPR} <= {EXPR} | >= | == [tol=T] */
static void read_constraint(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    struct ms_optplan *p = dsn->opt;
    if (!p) { ms_error(dg, &c->loc, ".constraint needs an .optimize line before it"); return; }
    if (p->nc == MAXCONS) { ms_error(dg, &c->loc, "at most %d constraints", MAXCONS); return; }
    /* the relation: a word "<", ">" or "=" followed by '=' */
    int i = 1, rel = -1;
    if (c->nit >= 4 && nl_is_word(c->it[1]) && c->it[2]->k == NL_I_EQ) {
        const char *w = c->it[1]->text;
        rel = !strcmp(w, "<") ? 0 : !strcmp(w, ">") ? 1 : !strcmp(w, "=") ? 2 : -1;
        i = 3;
    } else if (c->nit >= 4 && c->it[1]->k == NL_I_EQ && c->it[2]->k == NL_I_EQ) { rel = 2; i = 3; }
    if (c->nit < 3 || rel < 0) {
        ms_error(dg, &c->loc, ".constraint is written {EXPR} <= {EXPR}, >= or ==");
        return;
    }
    const ms_expr *lhs = nl_item_expr(c->it[0], A, dg), *rhs = i < c->nit ? nl_item_expr(c->it[i], A, dg) : NULL;
    if (!lhs || !rhs) { if (i >= c->nit) ms_error(dg, &c->loc, ".constraint needs a right-hand side"); return; }
    double tol = 0;
    if (i + 3 < c->nit + 0 && nl_is_key(c, i + 1) && !strcasecmp(c->it[i + 1]->text, "tol")) {
        if (number(c->it[i + 3], &tol, dg)) return;
    }
    /* g = lhs - rhs <= 0, rhs - lhs for >=, h = lhs - rhs = 0 */
    const ms_expr *g = rel == 1 ? ms_expr_bin(A, MB_SUB, rhs, lhs, c->loc) : ms_expr_bin(A, MB_SUB, lhs, rhs, c->loc);
    char name[32];
    snprintf(name, sizeof name, "opt_c%d", p->nc + 1);
    int m = ms_meas_add_param(dsn, name, g, c->loc, dg);
    if (m < 0) return;
    p->c[p->nc++] = (optcons){m, rel == 2 ? C_EQ : C_LE, tol, c->loc, lhs, rhs};
}

static void finish_optimize(ms_design *dsn, ms_diag *dg)
{
    const struct ms_optplan *p = dsn->opt;
    if (p && p->nc && !methods[p->method].cons)
        ms_error(dg, &p->loc, "method %s takes no constraints (sqp, cobyla, isres and the population methods do)",
                 methods[p->method].name);
}

/* .optimize ... NAME=START,LO,HI: each variable NAME that no .param defines */
static void define_optimize(ms_design *dsn, const nl_card *c)
{
    static const char *const skip[] = {"xtol", "ftol", "maxeval", "maxtime", "seed", "step", "series", "pop", "gen", "method", NULL};
    ms_define_keys(dsn, c, skip);
}

const ms_dot ms_dot_optimize = {".optimize", MS_DOT_AFTER_ELEMENTS, 4, 0, read_optimize, finish_optimize, define_optimize};
const ms_dot ms_dot_constraint = {".constraint", MS_DOT_AFTER_ELEMENTS, 5, 0, read_constraint, NULL};

/* ---- the run ---------------------------------------------------------- */

typedef struct optrun {
    const ms_design *d;
    const struct ms_optplan *p;
    ms_common *cm;
    const ms_override *base;
    int nbase, nm;
    const double *ref;
    double lo[MAXVARS], hi[MAXVARS];
    FILE *hist;
    int digits, neval, failed, oom;   /* oom: the batch ran out of memory inside pagmo (pg_batch) */
    /* the last point asked for, with its values and (SLSQP) gradients */
    double x[MAXVARS], f, g[MAXCONS], df[MAXVARS], dg[MAXCONS][MAXVARS];
    int have, have_grad, neval_points;
    double *mv;                  /* a batch's measures, run-major */
    unsigned char *mok;
    double *sz;                  /* and each run's constraint sizes, max(|lhs|, |rhs|) */
    double size0[MAXCONS];       /* the constraints' sizes at the start: NLopt's tolerances */
    double best_f, best_x[MAXVARS];
    int have_best;
    double last_x[MAXVARS];      /* the last point the method asked for (not a gradient's), and whether */
    int last_feasible;           /* it satisfies the constraints, and its objective */
    double last_f;
    int qoff;                    /* MPI: the batch's runs from this one are this rank's */
    int in_series;               /* the series post-step's point */
    double series_f;
    int series_feasible;
    /* a population search's record of every point: variables, objectives, constraints (NAN: no
     * value), feasibility and total relative violation; the worst objectives so far (minimised) */
    int na, cap;
    double *ax, *aobj, *acon, *aviol;
    unsigned char *afeas;
    double worst[MAXOBJ];
} optrun;

static ms_status collect(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    optrun *o = ctx;
    i += o->qoff;
    double *mv = o->mv + (size_t)i * o->nm;
    unsigned char *mok = o->mok + (size_t)i * o->nm;
    ms_meas_eval(o->d, v, r, mv, mok, "an optimisation step", o->ref, o->cm->d);
    for (int k = 0; k < o->p->nc; k++) {
        double a, b;
        const optcons *c = &o->p->c[k];
        o->sz[(size_t)i * MAXCONS + k] = ms_meas_expr(o->d, v, mv, mok, o->ref, c->lhs, &a, o->cm->d) ||
                                         ms_meas_expr(o->d, v, mv, mok, o->ref, c->rhs, &b, o->cm->d)
                                             ? NAN : fmax(fabs(a), fabs(b));
    }
    return MS_OK;
}

/* A constraint's allowance: its tol=, else the search's own precision, xtol
 * of its size (the larger of its sides' magnitudes): a point on the
 * constraint to the accuracy the search converges to is feasible, whatever
 * the constraint's value at the start. */
static double allowance(const optcons *c, double xtol, double size) { return c->tol > 0 ? c->tol : xtol * size; }

/* The runs of the point x and, with grad, its central-difference stencil
 * (steps in h); the same on every rank for the same x. */
typedef struct stencil { int npts; ms_override *ovs; ms_run *runs; double *pts, h[MAXVARS]; } stencil;

/* The runs of the npts points pts (npts x nv), or with pts NULL of x and its stencil. */
static void make_runs_of(const optrun *o, const double *x, int grad, const double *pts, int npts, stencil *s)
{
    const struct ms_optplan *p = o->p;
    int nv = p->nv, nov = o->nbase + nv;
    s->npts = pts ? npts : grad ? 1 + 2 * nv : 1;
    s->ovs = ms_xcalloc((size_t)s->npts * (size_t)nov, sizeof *s->ovs);
    s->runs = ms_xcalloc((size_t)s->npts, sizeof *s->runs);
    s->pts = ms_xcalloc((size_t)s->npts * (size_t)nv, sizeof *s->pts);
    for (int q = 0; q < s->npts; q++) {
        double *xq = s->pts + (size_t)q * nv;
        memcpy(xq, pts ? pts + (size_t)q * nv : x, sizeof(double) * (size_t)nv);
        if (q > 0 && !pts) {
            int j = (q - 1) / 2;
            /* the step: relative to the variable (to its range near zero) */
            s->h[j] = p->step * fmax(fabs(x[j]), 1e-3 * (o->hi[j] - o->lo[j]));
            xq[j] += (q % 2 ? 1 : -1) * s->h[j];
        }
        ms_override *ov = s->ovs + (size_t)q * nov;
        memcpy(ov, o->base, sizeof *ov * (size_t)o->nbase);
        for (int j = 0; j < nv; j++) ov[o->nbase + j] = (ms_override){p->slot[j], NULL, xq[j]};
        s->runs[q] = (ms_run){ov, nov, NULL};
    }
}

static void make_stencil(const optrun *o, const double *x, int grad, stencil *s) { make_runs_of(o, x, grad, NULL, 0, s); }

static void free_stencil(stencil *s) { ms_free(s->ovs); ms_free(s->runs); ms_free(s->pts); }

/* The stencil's runs into o->mv, o->mok: with MPI ranks, each solves a
 * contiguous share and rank 0 gathers them (the same numbers as one process
 * makes: each run is computed alone). The status, on rank 0. */
static int solve_stencil_as(optrun *o, const stencil *s);

/* The points of a search are solved quietly: their warnings (a validity
 * limit, a size that does not fit, at an extreme the search tries) are the
 * reported variants' to give, the start's and the optimum's, when they are
 * run; a batch that fails is run again aloud to report why. */
static int solve_stencil(optrun *o, const stencil *s)
{
    ms_diag q, *real = o->cm->d;
    ms_diag_init(&q);
    q.quiet = 1;
    o->cm->d = &q;
    int rc = solve_stencil_as(o, s);
    o->cm->d = real;
    ms_diag_free(&q);
    if (rc) {
        ms_free(o->mv), ms_free(o->mok), ms_free(o->sz);
        rc = solve_stencil_as(o, s);
    }
    return rc;
}

static int solve_stencil_as(optrun *o, const stencil *s)
{
    int size = ms_mpi_size(), rank = ms_mpi_rank(), n = s->npts, nm = o->nm;
    o->mv = ms_xcalloc((size_t)n * (size_t)nm + 1, sizeof *o->mv);
    o->mok = ms_xcalloc((size_t)n * (size_t)nm + 1, 1);
    o->sz = ms_xcalloc((size_t)n * MAXCONS, sizeof *o->sz);
    if (size == 1) return ms_batch(o->d, s->runs, n, 0, NULL, collect, o, o->cm);
    int q0 = (int)((long)n * rank / size), q1 = (int)((long)n * (rank + 1) / size), most = (n + size - 1) / size;
    o->qoff = q0;
    int rc = q1 > q0 ? ms_batch(o->d, s->runs + q0, q1 - q0, 0, NULL, collect, o, o->cm) : 0;
    o->qoff = 0;
    /* each rank's block: its status, then room for `most` runs' values, sizes and flags */
    size_t vals = (size_t)most * (size_t)nm, sizes = (size_t)most * MAXCONS;
    size_t len = sizeof(int) + vals * (sizeof(double) + 1) + sizes * sizeof(double);
    char *mine = ms_xcalloc(len, 1), *all = rank ? NULL : ms_xmalloc(len * (size_t)size);
    size_t at_sz = sizeof(int) + vals * (sizeof(double) + 1);
    memcpy(mine, &rc, sizeof rc);
    memcpy(mine + sizeof(int), o->mv + (size_t)q0 * nm, (size_t)(q1 - q0) * nm * sizeof(double));
    memcpy(mine + sizeof(int) + vals * sizeof(double), o->mok + (size_t)q0 * nm, (size_t)(q1 - q0) * nm);
    memcpy(mine + at_sz, o->sz + (size_t)q0 * MAXCONS, (size_t)(q1 - q0) * MAXCONS * sizeof(double));
    ms_mpi_gather(mine, len, all);
    for (int r = 0; r < size && !rank; r++) {
        const char *b = all + len * (size_t)r;
        int a0 = (int)((long)n * r / size), a1 = (int)((long)n * (r + 1) / size), rrc;
        memcpy(&rrc, b, sizeof rrc);
        if (rrc && !rc) rc = rrc;
        memcpy(o->mv + (size_t)a0 * nm, b + sizeof(int), (size_t)(a1 - a0) * nm * sizeof(double));
        memcpy(o->mok + (size_t)a0 * nm, b + sizeof(int) + vals * sizeof(double), (size_t)(a1 - a0) * nm);
        memcpy(o->sz + (size_t)a0 * MAXCONS, b + at_sz, (size_t)(a1 - a0) * MAXCONS * sizeof(double));
    }
    ms_free(mine);
    ms_free(all);
    return rc;
}

/* What rank 0 tells the others before each batch: a point to solve (with
 * its stencil or not; go 1), a population (go 2: its size in grad, its
 * points in a broadcast of their own), or that the search is over (go 0). */
typedef struct order { int go, grad; double x[MAXVARS]; } order;

/* MPI ranks but 0: solve their shares of rank 0's batches until it stops. */
static void serve(optrun *o)
{
    for (;;) {
        order w;
        ms_mpi_bcast(&w, sizeof w);
        if (!w.go) return;
        stencil s;
        double *pts = NULL;
        if (w.go == 2) {
            pts = ms_xmalloc((size_t)w.grad * (size_t)o->p->nv * sizeof *pts);
            ms_mpi_bcast(pts, (size_t)w.grad * (size_t)o->p->nv * sizeof *pts);
        }
        make_runs_of(o, w.x, w.go == 1 && w.grad, pts, w.grad, &s);
        ms_free(pts);
        solve_stencil(o, &s);
        ms_free(o->mv), ms_free(o->mok), ms_free(o->sz);
        o->mv = NULL, o->mok = NULL, o->sz = NULL;
        free_stencil(&s);
    }
}

/* One row of the history: obj (nobj values), con (nc values; NAN: none), rank (< 0: no column). */
static void write_row(const optrun *o, int eval, const char *kind, const double *x, const double *obj, const double *con,
                      int feasible, int rank)
{
    const struct ms_optplan *p = o->p;
    fprintf(o->hist, "%d,%s", eval, kind);
    for (int j = 0; j < p->nv; j++) { fputc(',', o->hist); ms_csv_put_number(o->hist, x[j], o->digits); }
    for (int k = 0; k < p->nobj; k++) {
        fputc(',', o->hist);
        if (!isnan(obj[k])) ms_csv_put_number(o->hist, obj[k], o->digits);
    }
    for (int k = 0; k < p->nc; k++) {
        fputc(',', o->hist);
        if (!isnan(con[k])) ms_csv_put_number(o->hist, con[k], o->digits);
    }
    fprintf(o->hist, ",%d", feasible);
    if (rank > 0) fprintf(o->hist, ",%d", rank);
    else if (rank == 0) fputc(',', o->hist);
    fputc('\n', o->hist);
}

/* A constraint's violation relative to its size: 0 where feasible. */
static double violation(const optcons *c, double g, double tol, double size)
{
    double v = c->kind == C_LE ? g - tol : fabs(g) - tol;
    return isnan(g) ? INFINITY : v > 0 ? v / (size > 0 && isfinite(size) ? size : 1) : 0;
}

static void history(optrun *o, const double *x, const double *mv, const unsigned char *mok, const double *sz,
                    const char *kind)
{
    const struct ms_optplan *p = o->p;
    double f = mok[p->objmeas] ? mv[p->objmeas] : NAN;
    int feasible = mok[p->objmeas];
    double obj[MAXOBJ], con[MAXCONS], viol = 0;
    for (int k = 0; k < p->nobj; k++) {
        obj[k] = mok[p->objm[k]] ? mv[p->objm[k]] : NAN;
        feasible &= mok[p->objm[k]];
    }
    for (int k = 0; k < p->nc; k++) {
        double g = mok[p->c[k].meas] ? mv[p->c[k].meas] : NAN, tol = allowance(&p->c[k], p->xtol, sz[k]);
        con[k] = g;
        if (!(p->c[k].kind == C_LE ? g <= tol : fabs(g) <= tol)) feasible = 0;
        viol += violation(&p->c[k], g, tol, sz[k]);
    }
    if (methods[p->method].pg) {   /* the population's record */
        if (o->na == o->cap) {
            o->cap = o->cap ? 2 * o->cap : 256;
            o->ax = ms_xrealloc(o->ax, (size_t)o->cap * (size_t)p->nv * sizeof *o->ax);
            o->aobj = ms_xrealloc(o->aobj, (size_t)o->cap * (size_t)p->nobj * sizeof *o->aobj);
            o->acon = ms_xrealloc(o->acon, ((size_t)o->cap * (size_t)p->nc + 1) * sizeof *o->acon);
            o->aviol = ms_xrealloc(o->aviol, (size_t)o->cap * sizeof *o->aviol);
            o->afeas = ms_xrealloc(o->afeas, (size_t)o->cap);
        }
        memcpy(o->ax + (size_t)o->na * p->nv, x, sizeof(double) * (size_t)p->nv);
        memcpy(o->aobj + (size_t)o->na * p->nobj, obj, sizeof(double) * (size_t)p->nobj);
        if (p->nc) memcpy(o->acon + (size_t)o->na * p->nc, con, sizeof(double) * (size_t)p->nc);
        o->aviol[o->na] = viol;
        o->afeas[o->na++] = (unsigned char)feasible;
    }
    if (o->in_series) {
        kind = "series";
        o->series_f = f;
        o->series_feasible = feasible;
    } else if (!strcmp(kind, "point")) {
        memcpy(o->last_x, x, sizeof(double) * (size_t)p->nv);
        o->last_feasible = feasible;
        o->last_f = f;
    }
    if (!strcmp(kind, "point") && feasible && (!o->have_best || (p->maximize ? f > o->best_f : f < o->best_f))) {
        o->best_f = f;
        memcpy(o->best_x, x, sizeof(double) * (size_t)p->nv);
        o->have_best = 1;
    }
    o->neval++;
    /* a pareto search's rows wait for their ranks */
    if (o->hist && !methods[p->method].multi) write_row(o, o->neval, kind, x, obj, con, feasible, -1);
}

/* The point x, and with grad its central-difference stencil, in one batch. */
static int evaluate(optrun *o, const double *x, int grad)
{
    const struct ms_optplan *p = o->p;
    int nv = p->nv;
    if (ms_mpi_size() > 1) {
        order w = {1, grad, {0}};
        memcpy(w.x, x, sizeof(double) * (size_t)nv);
        ms_mpi_bcast(&w, sizeof w);
    }
    stencil s;
    make_stencil(o, x, grad, &s);
    int npts = s.npts;
    const double *h = s.h, *pts = s.pts;
    int rc = solve_stencil(o, &s);
    if (!rc)
        for (int q = 0; q < npts; q++)
            history(o, pts + (size_t)q * nv, o->mv + (size_t)q * o->nm, o->mok + (size_t)q * o->nm,
                    o->sz + (size_t)q * MAXCONS, q ? "gradient" : "point");
    if (!rc) {
        const double *m0 = o->mv;
        const unsigned char *k0 = o->mok;
        int ok = k0[p->objmeas];
        for (int k = 0; k < p->nc; k++) ok &= k0[p->c[k].meas];
        if (!ok) {
            ms_error(o->cm->d, &p->loc, ".optimize: the objective or a constraint has no value at a point of the search");
            rc = -1;
        } else {
            memcpy(o->x, x, sizeof(double) * (size_t)nv);
            o->f = m0[p->objmeas];
            for (int k = 0; k < p->nc; k++) o->g[k] = m0[p->c[k].meas];
            if (!o->neval_points++) memcpy(o->size0, o->sz, sizeof o->size0);   /* the start's */
            o->have = 1;
            o->have_grad = grad;
            for (int j = 0; grad && j < nv; j++) {
                const double *mp = o->mv + (size_t)(1 + 2 * j) * o->nm, *mm = o->mv + (size_t)(2 + 2 * j) * o->nm;
                o->df[j] = (mp[p->objmeas] - mm[p->objmeas]) / (2 * h[j]);
                for (int k = 0; k < p->nc; k++) o->dg[k][j] = (mp[p->c[k].meas] - mm[p->c[k].meas]) / (2 * h[j]);
            }
        }
    }
    ms_free(o->mv); ms_free(o->mok); ms_free(o->sz);
    o->mv = NULL, o->mok = NULL, o->sz = NULL;
    free_stencil(&s);
    return rc;
}

static int at(optrun *o, const double *x, int grad)
{
    if (o->failed) return -1;
    if (o->have && !memcmp(o->x, x, sizeof(double) * (size_t)o->p->nv) && (o->have_grad || !grad)) return 0;
    if (evaluate(o, x, grad)) { o->failed = 1; return -1; }
    return 0;
}

/* NLopt works on u in [0, 1]^n, x = lo + u (hi - lo): variables of very
 * different sizes (a volume in m^3 beside a length in m) are then equally
 * scaled for its steps and tolerances. */
static void to_x(const optrun *o, const double *u, double *x)
{
    for (int j = 0; j < o->p->nv; j++) x[j] = o->lo[j] + u[j] * (o->hi[j] - o->lo[j]);
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    optrun *o = data;
    double x[MAXVARS];
    to_x(o, u, x);
    if (at(o, x, grad != NULL)) return NAN;
    for (unsigned j = 0; grad && j < n; j++) grad[j] = o->df[j] * (o->hi[j] - o->lo[j]);
    return o->f;
}

typedef struct consref { optrun *o; int k; } consref;

static double constraint(unsigned n, const double *u, double *grad, void *data)
{
    consref *c = data;
    double x[MAXVARS];
    to_x(c->o, u, x);
    if (at(c->o, x, grad != NULL)) return NAN;
    for (unsigned j = 0; grad && j < n; j++) grad[j] = c->o->dg[c->k][j] * (c->o->hi[j] - c->o->lo[j]);
    return c->o->g[c->k];
}

/* The output's variants: designs 0 .. n-1, the variables' values pts (n x nv). */
static void designs(const struct ms_optplan *p, int n, const double *pts, ms_variants *out)
{
    memset(out, 0, sizeof *out);
    out->n = n;
    out->nstep = p->nv + 1;
    out->name[0] = "design";
    out->slot[0] = -1;
    for (int j = 0; j < p->nv; j++) { out->name[j + 1] = p->name[j]; out->slot[j + 1] = p->slot[j]; }
    out->val = ms_xmalloc((size_t)n * (size_t)out->nstep * sizeof *out->val);
    for (int v = 0; v < n; v++) {
        out->val[(size_t)v * out->nstep] = v;
        memcpy(out->val + (size_t)v * out->nstep + 1, pts + (size_t)v * p->nv, sizeof(double) * (size_t)p->nv);
    }
}

/* ---- the population methods (pagmo) ---------------------------------- */

/* A generation's points (u in [0, 1]^nv) as one batch; each objective to
 * be minimised. An infeasible point scores, in each objective, the worst
 * value of that objective among the points evaluated so far (its own batch
 * included) plus its total relative violation times (1 + |that worst|):
 * worse than every feasible point evaluated before it, and the less it
 * violates the better (the feasibility-first rule of Deb's penalty-free
 * constraint handling, as a fitness pagmo's methods can rank). */
static int pg_batch_of(optrun *o, int n, const double *u, double *f)
{
    const struct ms_optplan *p = o->p;
    int nv = p->nv, no = p->nobj;
    double *pts = ms_xmalloc((size_t)n * (size_t)nv * sizeof *pts);
    for (int q = 0; q < n; q++) to_x(o, u + (size_t)q * nv, pts + (size_t)q * nv);
    if (ms_mpi_size() > 1) {
        order w = {2, n, {0}};
        ms_mpi_bcast(&w, sizeof w);
        ms_mpi_bcast(pts, (size_t)n * (size_t)nv * sizeof *pts);
    }
    stencil s;
    make_runs_of(o, NULL, 0, pts, n, &s);
    int rc = solve_stencil(o, &s), a0 = o->na;
    for (int q = 0; q < n && !rc; q++)
        history(o, pts + (size_t)q * nv, o->mv + (size_t)q * o->nm, o->mok + (size_t)q * o->nm, o->sz + (size_t)q * MAXCONS,
                "point");
    for (int a = a0; a < o->na && !rc; a++) {
        int ok = 1;
        for (int k = 0; k < no; k++) ok &= !isnan(o->aobj[(size_t)a * no + k]);
        for (int k = 0; k < p->nc; k++) ok &= !isnan(o->acon[(size_t)a * p->nc + k]);
        if (!ok) {
            ms_error(o->cm->d, &p->loc, ".optimize: the objective or a constraint has no value at a point of the search");
            rc = -1;
        }
        for (int k = 0; k < no && ok; k++) {
            double v = o->aobj[(size_t)a * no + k];
            o->worst[k] = fmax(o->worst[k], p->omax[k] ? -v : v);
        }
    }
    for (int a = a0; a < o->na && !rc; a++)
        for (int k = 0; k < no; k++) {
            double v = o->aobj[(size_t)a * no + k];
            f[(size_t)(a - a0) * no + k] = o->afeas[a] ? (p->omax[k] ? -v : v)
                                                       : o->worst[k] + o->aviol[a] * (1 + fabs(o->worst[k]));
        }
    ms_free(o->mv); ms_free(o->mok); ms_free(o->sz);
    o->mv = NULL, o->mok = NULL, o->sz = NULL;
    free_stencil(&s);
    ms_free(pts);
    if (rc) o->failed = 1;
    return rc ? -1 : 0;
}

/* The batch, called from inside pagmo's C++ frames. In a guarded library
 * call an out-of-memory unwinding must not cross those frames: it stops
 * here (the same guard, a jump target of this frame), the search is
 * stopped through pagmo's own way out, and pg_search goes on unwinding. */
static int pg_batch(void *ctx, int n, const double *u, double *f)
{
    optrun *o = ctx;
    ms_guard_frame cur = ms_guard_push(NULL, NULL);
    ms_guard_pop(cur);
    if (!cur.g) return pg_batch_of(o, n, u, f);   /* the command: out of memory ends the process */
    jmp_buf jb;
    ms_guard_frame saved = ms_guard_push(cur.g, &jb);
    if (setjmp(jb)) {
        ms_guard_pop(saved);
        o->oom = 1;
        return -1;
    }
    int rc = pg_batch_of(o, n, u, f);
    ms_guard_pop(saved);
    return rc;
}

/* The search; the last population's points (pop x nv) into last, if not NULL. */
static int pg_search(optrun *o, const double *x0, double *last)
{
    const struct ms_optplan *p = o->p;
    double u0[MAXVARS], ulo[MAXVARS], uhi[MAXVARS];
    for (int j = 0; j < p->nv; j++) {
        u0[j] = (x0[j] - o->lo[j]) / (o->hi[j] - o->lo[j]);
        ulo[j] = 0, uhi[j] = 1;
    }
    for (int k = 0; k < p->nobj; k++) o->worst[k] = -INFINITY;
    char err[512] = "";
    int rc = ms_pagmo_run(methods[p->method].pg, p->nv, ulo, uhi, u0, p->nobj, p->pop, p->gen, (unsigned)p->seed, pg_batch,
                          o, last, err, sizeof err);
    for (int q = 0; last && !rc && q < p->pop; q++) to_x(o, last + (size_t)q * p->nv, last + (size_t)q * p->nv);
    if (rc == -3 || o->oom) ms_oom();   /* on to the guard's own target, past pagmo's frames */
    if (rc == -2) ms_error(o->cm->d, &p->loc, ".optimize %s: pagmo: %s", methods[p->method].name, err);
    return rc;
}

static int by_first(const void *a, const void *b, void *ctx)
{
    const optrun *o = ctx;
    int i = *(const int *)a, j = *(const int *)b, no = o->p->nobj;
    for (int k = 0; k < no; k++) {
        double x = o->aobj[(size_t)i * no + k] * (o->p->omax[k] ? -1 : 1), y = o->aobj[(size_t)j * no + k] * (o->p->omax[k] ? -1 : 1);
        if (x != y) return x < y ? -1 : 1;
    }
    return i - j;
}

/* The pareto search's end: each feasible point's non-domination rank among
 * the feasible points, the history with the ranks, and the output: the
 * start (design 0), then the front's distinct points in order of the first
 * objective (designs 1, 2, ...): those of the last population (NSGA-II's
 * answer: converged and spread by its crowding rule) that no evaluation
 * dominates. */
static int pareto_result(optrun *o, const double *x0, const double *last, ms_variants *out)
{
    const struct ms_optplan *p = o->p;
    int no = p->nobj, nf = 0;
    int *idx = ms_xmalloc(((size_t)o->na + 1) * sizeof *idx), *rank = ms_xcalloc((size_t)o->na + 1, sizeof *rank);
    double *fm = ms_xmalloc(((size_t)o->na * no + 1) * sizeof *fm);
    int *fr = ms_xmalloc(((size_t)o->na + 1) * sizeof *fr);
    for (int a = 0; a < o->na; a++)
        if (o->afeas[a]) {
            for (int k = 0; k < no; k++) fm[(size_t)nf * no + k] = o->aobj[(size_t)a * no + k] * (p->omax[k] ? -1 : 1);
            idx[nf++] = a;
        }
    int rc = nf ? ms_pagmo_ranks(nf, no, fm, fr) : 0;
    for (int q = 0; q < nf && !rc; q++) rank[idx[q]] = fr[q];
    if (rc) ms_error(o->cm->d, &p->loc, ".optimize %s: the non-dominated sorting failed", methods[p->method].name);
    for (int a = 0; a < o->na && o->hist && !rc; a++)
        write_row(o, a + 1, "point", o->ax + (size_t)a * p->nv, o->aobj + (size_t)a * no, o->acon + (size_t)a * p->nc,
                  o->afeas[a], rank[a]);
    /* the front: rank 1 of the last population, one of each set of equal objectives */
    int n1 = 0, nfront = 0;
    for (int a = 0; a < o->na; a++) {
        nfront += rank[a] == 1;
        int in_last = 0;
        for (int q = 0; q < p->pop && !in_last && rank[a] == 1; q++)
            in_last = !memcmp(o->ax + (size_t)a * p->nv, last + (size_t)q * p->nv, sizeof(double) * (size_t)p->nv);
        if (in_last) idx[n1++] = a;
    }
    qsort_r(idx, (size_t)n1, sizeof *idx, by_first, o);
    int nd = 0;
    for (int q = 0; q < n1; q++)
        if (!nd || memcmp(o->aobj + (size_t)idx[q] * no, o->aobj + (size_t)idx[nd - 1] * no, sizeof(double) * (size_t)no))
            idx[nd++] = idx[q];

    if (!rc && !nf) {
        ms_error(o->cm->d, &p->loc, ".optimize %s: no evaluated point satisfies every constraint: there is no front",
                 methods[p->method].name);
        rc = -1;
    }
    if (!rc) {
        ms_note(o->cm->d, &p->loc, ".optimize %s: %d evaluations (%d generations of %d), %d of them non-dominated; "
                "the front: %d points of the last population", methods[p->method].name, o->neval, p->gen, p->pop, nfront, nd);
        double *pts = ms_xmalloc((size_t)(1 + nd) * (size_t)p->nv * sizeof *pts);
        memcpy(pts, x0, sizeof(double) * (size_t)p->nv);
        for (int v = 0; v < nd; v++) memcpy(pts + (size_t)(v + 1) * p->nv, o->ax + (size_t)idx[v] * p->nv, sizeof(double) * (size_t)p->nv);
        designs(p, 1 + nd, pts, out);
        ms_free(pts);
    }
    ms_free(idx), ms_free(rank), ms_free(fm), ms_free(fr);
    return rc ? -1 : 0;
}

static void free_record(optrun *o) { ms_free(o->ax), ms_free(o->aobj), ms_free(o->acon), ms_free(o->aviol), ms_free(o->afeas); }

int ms_optimize_run(const ms_design *dsn, const ms_override *base, int nbase, const double *ref, FILE *hist,
                    ms_variants *out, ms_common *cm)
{
    const struct ms_optplan *p = dsn->opt;
    optrun o = {dsn, p, cm, base, nbase, ms_meas_count(dsn), ref};
    o.hist = hist;
    o.digits = 17;               /* the history is a record: 17 digits read back as the same double */
    double x0[MAXVARS];
    ms_values *bv = ms_design_eval(dsn, base, nbase, cm);
    if (bv->nerr) { ms_values_free(&bv); return -1; }
    ms_eval ev;
    ms_values_evaluator(bv, &ev, cm->d);
    int rc = 0;
    for (int j = 0; j < p->nv && !rc; j++)
        if (ms_expr_eval(p->start[j], dsn->global, &ev, &x0[j]) || ms_expr_eval(p->lo[j], dsn->global, &ev, &o.lo[j]) ||
            ms_expr_eval(p->hi[j], dsn->global, &ev, &o.hi[j]))
            rc = -1;
        else if (!(o.lo[j] < o.hi[j]) || x0[j] < o.lo[j] || x0[j] > o.hi[j]) {
            ms_error(cm->d, &p->loc, ".optimize: variable '%s' needs LO < HI and its start between them (%g, %g, %g)",
                     p->name[j], x0[j], o.lo[j], o.hi[j]);
            rc = -1;
        }
    ms_values_free(&bv);
    if (rc) return -1;
    if (hist) {
        fputs("eval,kind", hist);
        for (int j = 0; j < p->nv; j++) { fputc(',', hist); ms_csv_put_field(hist, p->name[j]); }
        for (int k = 0; k < p->nobj; k++) { fputc(',', hist); ms_csv_put_field(hist, p->oname[k]); }
        for (int k = 0; k < p->nc; k++) fprintf(hist, ",c%d", k + 1);
        fputs(methods[p->method].multi ? ",feasible,rank\n" : ",feasible\n", hist);
    }
    if (ms_mpi_rank()) {   /* MPI: the search is rank 0's; the others solve its batches */
        serve(&o);
        return 1;
    }
    if (methods[p->method].multi) {
        double *last = ms_xcalloc((size_t)p->pop * (size_t)p->nv, sizeof *last);
        int prc = pg_search(&o, x0, last);
        if (ms_mpi_size() > 1) { order stop = {0, 0, {0}}; ms_mpi_bcast(&stop, sizeof stop); }
        if (!prc) prc = pareto_result(&o, x0, last, out);
        ms_free(last);
        free_record(&o);
        return prc ? -1 : 0;
    }
    double x[MAXVARS], u[MAXVARS], f = 0;
    nlopt_opt opt = NULL, local = NULL;
    nlopt_result r = NLOPT_SUCCESS;
    if (methods[p->method].pg) {   /* a population method: the best feasible point of its generations */
        if (pg_search(&o, x0, NULL)) o.failed = 1;
        free_record(&o);
        memcpy(x, o.last_x, sizeof x);
        goto optimum;
    }
    nlopt_srand(p->seed);
    opt = nlopt_create(methods[p->method].alg, (unsigned)p->nv);
    nlopt_set_lower_bounds1(opt, 0);
    nlopt_set_upper_bounds1(opt, 1);
    if (p->maximize) nlopt_set_max_objective(opt, objective, &o);
    else nlopt_set_min_objective(opt, objective, &o);
    for (int j = 0; j < p->nv; j++) u[j] = (x0[j] - o.lo[j]) / (o.hi[j] - o.lo[j]);
    /* the start first (with its gradient where the method takes one, as its first call asks): its
     * constraints' sizes give NLopt the same allowance that judges the points feasible */
    to_x(&o, u, x);
    if (p->nc && at(&o, x, methods[p->method].grad)) {
        nlopt_destroy(opt);
        if (ms_mpi_size() > 1) { order stop = {0, 0, {0}}; ms_mpi_bcast(&stop, sizeof stop); }
        return -1;
    }
    consref cr[MAXCONS];
    for (int k = 0; k < p->nc; k++) {
        cr[k] = (consref){&o, k};
        double tol = allowance(&p->c[k], p->xtol, isfinite(o.size0[k]) ? o.size0[k] : 0);
        if (p->c[k].kind == C_LE) nlopt_add_inequality_constraint(opt, constraint, &cr[k], tol);
        else nlopt_add_equality_constraint(opt, constraint, &cr[k], tol);
    }
    nlopt_set_xtol_rel(opt, p->xtol);
    nlopt_set_ftol_rel(opt, p->ftol);
    nlopt_set_maxeval(opt, p->maxeval);
    if (p->maxtime > 0) nlopt_set_maxtime(opt, p->maxtime);
    if (methods[p->method].alg == NLOPT_G_MLSL_LDS) {
        local = nlopt_create(NLOPT_LD_SLSQP, (unsigned)p->nv);
        nlopt_set_xtol_rel(local, p->xtol);
        nlopt_set_ftol_rel(local, p->ftol);
        nlopt_set_local_optimizer(opt, local);
    }
    r = nlopt_optimize(opt, u, &f);
    to_x(&o, u, x);
optimum:;
    /* the optimum: for a local method the point it converged to (its last
     * iterate) where that satisfies the constraints, else (and for a global
     * method, which ends where its search ends) the best feasible point
     * evaluated */
    double fbest = f, xs[MAXVARS];
    int have_opt = 1;
    if (!methods[p->method].global && o.neval_points && o.last_feasible) {
        memcpy(x, o.last_x, sizeof(double) * (size_t)p->nv);
        fbest = o.last_f;
    } else if (o.have_best) {
        memcpy(x, o.best_x, sizeof(double) * (size_t)p->nv);
        fbest = o.best_f;
    } else have_opt = 0;
    int nseries = 0;
    for (int j = 0; j < p->nv; j++) {
        xs[j] = p->series[j] ? ms_eseries_nearest(p->series[j], x[j]) : x[j];
        nseries += p->series[j] != 0;
    }
    int sfeasible = 1;
    if (nseries && !o.failed && (r >= 0 || r == NLOPT_ROUNDOFF_LIMITED)) {
        /* the post-step: the nearest series values, evaluated as a point of their own */
        o.in_series = 1;
        if (evaluate(&o, xs, 0)) o.failed = 1;
        sfeasible = o.series_feasible;
    }
    if (ms_mpi_size() > 1) { order stop = {0, 0, {0}}; ms_mpi_bcast(&stop, sizeof stop); }
    if (opt) nlopt_destroy(opt);
    if (local) nlopt_destroy(local);
    if (o.failed) return -1;
    if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED) {
        ms_error(cm->d, &p->loc, ".optimize %s stopped without a result (NLopt status %d)", methods[p->method].name, (int)r);
        return -1;
    }
    if (!have_opt) ms_warning(cm->d, &p->loc, ".optimize: no evaluated point satisfies every constraint; the last one is reported");
    char gens[64];
    snprintf(gens, sizeof gens, "%d generations of %d", p->gen, p->pop);
    const char *why = methods[p->method].pg ? gens : r == NLOPT_FTOL_REACHED ? "ftol reached" : r == NLOPT_XTOL_REACHED ? "xtol reached"
                    : r == NLOPT_MAXEVAL_REACHED ? "maxeval reached" : r == NLOPT_MAXTIME_REACHED ? "maxtime reached"
                    : r == NLOPT_ROUNDOFF_LIMITED ? "limited by roundoff" : "converged";
    ms_note(cm->d, &p->loc, ".optimize %s: %d evaluations, %s", methods[p->method].name, o.neval, why);
    if (nseries) {
        char *msg = NULL;
        size_t len = 0;
        FILE *m = open_memstream(&msg, &len);
        if (!m) ms_oom();
        for (int j = 0, first = 1; j < p->nv; j++) {
            if (!p->series[j]) continue;
            fprintf(m, "%s%s = %g (E%d; optimum %.6g%s)", first ? "" : ", ", p->name[j], xs[j], p->series[j], x[j],
                    xs[j] < o.lo[j] || xs[j] > o.hi[j] ? ", outside its range" : "");
            first = 0;
        }
        fclose(m);
        ms_note(cm->d, &p->loc, ".optimize: the nearest series values, design 2: %s; objective %.6g (optimum %.6g)%s", msg,
                o.series_f, fbest, sfeasible ? "" : "; they violate a constraint");
        ms_free(msg);
    }
    double pts[3 * MAXVARS];
    memcpy(pts, x0, sizeof(double) * (size_t)p->nv);
    memcpy(pts + p->nv, x, sizeof(double) * (size_t)p->nv);
    memcpy(pts + 2 * p->nv, xs, sizeof(double) * (size_t)p->nv);
    designs(p, nseries ? 3 : 2, pts, out);
    return 0;
}
