/* Studies of the sound-field solvers (field/), each printing a table for
 * docs/radiation.md: sh bench/field/run.sh [sphere|converge|box|speed|spin]
 *   sphere    the BEM on a sphere meshed per frequency against the exact series,
 *             kR = 0.5 .. 10, 6 and 8 facets per wavelength
 *   converge  the same at fixed element sizes, and the three formulations
 *             (CHIEF, Burton-Miller, the plain CBIE) at kR = 1 and the
 *             interior resonance kR = pi
 *   box       the on-axis response of a box with a small piston (BEM) from the
 *             full-space level to the baffle step, against the edge model
 *   speed     a 20 l box with a woofer, a tweeter and a port: 200 frequencies
 *             to 5 kHz on 2 threads, cold; 37 angles per frequency from each
 *             solution; the edge model on the same front; medians of RUNS runs
 *   spin      the CTA-2034-A curves of that box (BEM and edge model) */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "../../field/bem.h"
#include "../../field/edge.h"
#include "../../field/sphere.h"
#include "../../field/spin.h"

static const fld_medium AIR = {1.2041, 343.21};

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void die(const char *what, const char *err)
{
    fprintf(stderr, "fieldbench: %s: %s\n", what, err);
    exit(2);
}

/* the worst dB difference of the far field over 0..180 degrees (5 degree steps) where the
 * exact level is within 20 dB of its largest, and Z's relative error */
static void compare(fld_sol *s, fld_sol *x, double *zerr, double *db)
{
    double complex Z, Zx;
    fld_z(s, &Z);
    fld_z(x, &Zx);
    *zerr = cabs(Z / Zx - 1);
    double lv[37], lx[37], mx = -1e300;
    for (int t = 0; t <= 36; t++) {
        double th = 5 * t * M_PI / 180, d[3] = {sin(th), 0, cos(th)};
        double complex F, Fx;
        fld_far(s, 1, d, &F);
        fld_far(x, 1, d, &Fx);
        lv[t] = 20 * log10(cabs(F));
        lx[t] = 20 * log10(cabs(Fx));
        mx = fmax(mx, lx[t]);
    }
    *db = 0;
    for (int t = 0; t <= 36; t++)
        if (lx[t] > mx - 20) *db = fmax(*db, fabs(lv[t] - lx[t]));
}

static void sphere_study(void)
{
    const double R = 0.1;
    fld_cap caps[2] = {{{0, 0, 1}, M_PI}, {{0, 0, 1}, M_PI / 6}};
    const char *name[2] = {"pulsating sphere", "cap, rim radius R/2 (30 degrees)"};
    static const double kR[] = {0.5, 1, 2, 3, M_PI, 4, 4.4934, 5, 5.7635, 6, 7, 8, 9, 10};
    int nk = sizeof kR / sizeof kR[0];
    char err[512];
    printf("BEM (CHIEF, constant elements, meshed per frequency) against the sphere's series; Z: relative error of the\n"
           "(self) radiation impedance; far: worst |dB| difference of the far field over 0..180 degrees where the exact\n"
           "level is within 20 dB of its maximum\n\n");
    for (int c = 0; c < 2; c++) {
        printf("%s\n| kR | facets (6/lambda) | Z (6) | far dB (6) | facets (8) | Z (8) | far dB (8) | time (8) s |\n"
               "|---:|---:|---:|---:|---:|---:|---:|---:|\n", name[c]);
        fld_model *X = fld_sphere_new(R, &caps[c], 1, AIR, err, sizeof err);
        fld_model *M[2];
        for (int q = 0; q < 2; q++) {
            fld_body b = {FLD_BODY_SPHERE, {R, 0, 0}, NULL, 0, &caps[c], 1};
            fld_bem_opts o = {q == 0 ? 6 : 8, FLD_BEM_CHIEF, 0, 2};
            if (!(M[q] = fld_bem_body_new(&b, AIR, &o, err, sizeof err))) die("sphere", err);
        }
        for (int i = 0; i < nk; i++) {
            double f = kR[i] / R * AIR.c / (2 * M_PI);
            fld_sol *x = fld_solve(X, f, err, sizeof err);
            printf("| %.4g |", kR[i]);
            for (int q = 0; q < 2; q++) {
                double t0 = now();
                fld_sol *s = fld_solve(M[q], f, err, sizeof err);
                if (!s) die("sphere", err);
                double dt = now() - t0, ze, db;
                compare(s, x, &ze, &db);
                printf(" %d | %.2f %% | %.3f |", fld_bem_mesh(M[q], f, err, sizeof err)->ne, 100 * ze, db);
                if (q == 1) printf(" %.2f |", dt);
                fld_sol_free(s);
            }
            printf("\n");
            fflush(stdout);
            fld_sol_free(x);
        }
        for (int q = 0; q < 2; q++) fld_model_free(M[q]);
        fld_model_free(X);
        printf("\n");
    }
}

/* a box's woofer: Z at 300 Hz and 2 kHz on fixed meshes of decreasing h (no exact reference: the
 * finest mesh's value is shown) */
static void converge_box(void)
{
    char err[512];
    fld_patch p = {FLD_FRONT, 0, 0, 0.05};
    printf("A 0.2 x 0.3 x 0.25 m box with a piston of radius 5 cm at the front's centre (CHIEF, fixed meshes): its Z\n\n"
           "| h (mm) | facets | Z at 300 Hz (Pa s/m^3) | Z at 2 kHz (Pa s/m^3) |\n|---:|---:|---:|---:|\n");
    for (double h = 0.1; h > 0.006; h /= sqrt(2)) {
        fld_mesh m;
        if (fld_mesh_box(&m, 0.2, 0.3, 0.25, &p, 1, h, err, sizeof err)) die("mesh", err);
        fld_source src = {1, NULL};
        fld_bem_opts o = {-1, FLD_BEM_CHIEF, 0, 2};
        fld_model *M = fld_bem_new(&m, &src, 1, AIR, &o, err, sizeof err);
        printf("| %.1f | %d |", h * 1e3, m.ne);
        for (int i = 0; i < 2; i++) {
            double f = i ? 2000 : 300;
            if (AIR.c / f < 4 * fld_mesh_max_size(&m, NULL)) { printf(" (under 4 per wavelength) |"); continue; }
            fld_sol *s = fld_solve(M, f, err, sizeof err);
            if (!s) die("box", err);
            double complex Z;
            fld_z(s, &Z);
            printf(" %.1f %+.1fj |", creal(Z), cimag(Z));
            fld_sol_free(s);
        }
        printf("\n");
        fflush(stdout);
        fld_model_free(M);
        fld_mesh_free(&m);
    }
    printf("\n");
}

static void converge_study(void)
{
    const double R = 0.1;
    char err[512];
    fld_cap caps[2] = {{{0, 0, 1}, M_PI}, {{0, 0, 1}, M_PI / 6}};
    const char *name[2] = {"pulsating sphere", "cap of 30 degrees"};
    static const double kR[3] = {1, M_PI, 5};
    static const char *meth[3] = {"CHIEF", "Burton-Miller", "CBIE alone"};
    printf("Convergence with the element size h (fixed meshes): Z relative error and far-field worst dB, by formulation\n\n");
    for (int c = 0; c < 2; c++)
        for (int ik = 0; ik < 3; ik++) {
            printf("%s, kR = %.4g\n| h | facets | per wavelength |", name[c], kR[ik]);
            for (int m = 0; m < 3; m++) printf(" Z %s | far dB %s |", meth[m], meth[m]);
            printf("\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
            fld_model *X = fld_sphere_new(R, &caps[c], 1, AIR, err, sizeof err);
            double f = kR[ik] / R * AIR.c / (2 * M_PI);
            fld_sol *x = fld_solve(X, f, err, sizeof err);
            for (double h = R / 2; h > R / 17; h /= 2) {
                fld_mesh mesh;
                if (fld_mesh_sphere(&mesh, R, &caps[c], 1, h, err, sizeof err)) die("mesh", err);
                double lam = AIR.c / f;
                printf("| R/%g | %d | %.1f |", R / h, mesh.ne, lam / fld_mesh_max_size(&mesh, NULL));
                fld_source src = {1, NULL};
                for (int m = 0; m < 3; m++) {
                    fld_bem_opts o = {-1, m, 0, 2};
                    fld_model *M = fld_bem_new(&mesh, &src, 1, AIR, &o, err, sizeof err);
                    fld_sol *s = fld_solve(M, f, err, sizeof err);
                    if (!s) die("solve", err);
                    double ze, db;
                    compare(s, x, &ze, &db);
                    printf(" %.3f %% | %.3f |", 100 * ze, db);
                    fld_sol_free(s);
                    fld_model_free(M);
                }
                printf("\n");
                fflush(stdout);
                fld_mesh_free(&mesh);
            }
            fld_sol_free(x);
            fld_model_free(X);
            printf("\n");
        }
}

/* the frequencies of the box and speed studies: n log-spaced from f0 to f1 */
static double *logspace(double f0, double f1, int n)
{
    double *f = malloc(sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++) f[i] = f0 * pow(f1 / f0, (double)i / (n - 1));
    return f;
}

static void box_study(void)
{
    char err[512];
    /* a 0.2 x 0.3 m front on a box 0.25 m deep, a 15 mm piston 3 cm right of and 4 cm above the centre */
    fld_patch p = {FLD_FRONT, 0.03, 0.04, 0.015};
    fld_body b = {FLD_BODY_BOX, {0.2, 0.3, 0.25}, &p, 1, NULL, 0};
    fld_bem_opts o = {8, FLD_BEM_CHIEF, 0, 2};
    fld_model *M = fld_bem_body_new(&b, AIR, &o, err, sizeof err);
    fld_piston pp = {0.03, 0.04, 0.015};
    fld_baffle bf = {FLD_BAFFLE_RECT, 0.2, 0.3, 0, 1.5 * M_PI}, thin = {FLD_BAFFLE_RECT, 0.2, 0.3, 0, 2 * M_PI};
    fld_model *E = fld_edge_new(&bf, &pp, 1, AIR, err, sizeof err), *T = fld_edge_new(&thin, &pp, 1, AIR, err, sizeof err);
    if (!M || !E || !T) die("box", err);
    int n = 40;
    double *f = logspace(50, 5000, n), sum = 0, worst = 0, wlow = 0, wmid = 0;
    int nabove = 0;
    printf("On-axis far field (dB re the monopole of the same volume velocity in full space, both referred to 1 m),\n"
           "the box's BEM (8 facets per wavelength) against the edge model (the box's front edges, open angle 3 pi/2; and a\n"
           "thin plate of the same outline)\n\n"
           "| f (Hz) | facets | BEM | edge (box) | edge - BEM | edge (thin plate) |\n|---:|---:|---:|---:|---:|---:|\n");
    for (int i = 0; i < n; i++) {
        fld_sol *s = fld_solve(M, f[i], err, sizeof err), *e = fld_solve(E, f[i], err, sizeof err), *t = fld_solve(T, f[i], err, sizeof err);
        if (!s || !e || !t) die("box", err);
        double d[3] = {0, 0, 1};
        double complex pb, pe, pt;
        fld_far(s, 1, d, &pb);
        fld_far(e, 1, d, &pe);
        fld_far(t, 1, d, &pt);
        double p0 = 2 * M_PI * f[i] * AIR.rho / (4 * M_PI);
        double lb = 20 * log10(cabs(pb) / p0), le = 20 * log10(cabs(pe) / p0), lt = 20 * log10(cabs(pt) / p0);
        printf("| %.0f | %d | %+.2f | %+.2f | %+.2f | %+.2f |\n", f[i], fld_bem_mesh(M, f[i], err, sizeof err)->ne, lb, le, le - lb, lt);
        fflush(stdout);
        if (f[i] >= 1000) {
            sum += fabs(le - lb);
            worst = fmax(worst, fabs(le - lb));
            nabove++;
        } else if (f[i] >= 400) wmid = fmax(wmid, fabs(le - lb));
        else wlow = fmax(wlow, fabs(le - lb));
        fld_sol_free(s);
        fld_sol_free(e);
        fld_sol_free(t);
    }
    printf("\nedge model against the BEM: above 1 kHz worst %.2f dB, mean %.2f dB; 400 Hz .. 1 kHz worst %.2f dB; below 400 Hz worst %.2f dB\n",
           worst, sum / nabove, wmid, wlow);
    free(f);
    fld_model_free(M);
    fld_model_free(E);
    fld_model_free(T);
}

/* the 20 l box: 0.2 x 0.35 x 0.29 m; woofer, tweeter, port on the front */
static const fld_patch BOX_P[3] = {{FLD_FRONT, 0, -0.06, 0.08}, {FLD_FRONT, 0.03, 0.09, 0.013}, {FLD_FRONT, -0.06, 0.12, 0.025}};

typedef struct post {
    double complex *p;      /* nf x 37 x 3 */
    double complex *Z;      /* nf x 9 */
    double *tpost;
} post;

static void keep(const fld_sol *s, int k, void *ctx)
{
    post *q = ctx;
    double t0 = now(), pts[37][3];
    char err[256];
    for (int a = 0; a < 37; a++) fld_point(2, -180 + 10 * a, 0, pts[a]);
    fld_pressure(s, 37, &pts[0][0], q->p + (size_t)k * 37 * 3, err, sizeof err);
    q->tpost[k] = now() - t0;
    fld_z(s, q->Z + (size_t)k * 9);
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void speed_study(int runs)
{
    char err[512];
    int nf = 200;
    double *f = logspace(20, 5000, nf);
    double *tb = malloc(sizeof(double) * (size_t)runs), *te = malloc(sizeof(double) * (size_t)runs), *ts = malloc(sizeof(double) * (size_t)runs);
    post q = {malloc(sizeof(double complex) * (size_t)nf * 37 * 3), malloc(sizeof(double complex) * (size_t)nf * 9),
              malloc(sizeof(double) * (size_t)nf)};
    double tpost = 0, nfac = 0;
    for (int r = 0; r < runs; r++) {
        /* cold: a new model, so every mesh level is built within the timing */
        double t0 = now();
        fld_body b = {FLD_BODY_BOX, {0.2, 0.35, 0.29}, BOX_P, 3, NULL, 0};
        fld_model *M = fld_bem_body_new(&b, AIR, NULL, err, sizeof err);
        if (!M || fld_sweep(M, f, nf, 2, keep, &q, err, sizeof err)) die("speed", err);
        tb[r] = now() - t0;
        tpost = 0;
        for (int k = 0; k < nf; k++) tpost += q.tpost[k];
        nfac = fld_bem_mesh(M, f[nf - 1], err, sizeof err)->ne;
        fld_model_free(M);
        /* the edge model: the same pistons on the box's front, 200 frequencies, on the axis and the 70 orbit points */
        fld_piston pp[3];
        for (int i = 0; i < 3; i++) pp[i] = (fld_piston){BOX_P[i].x, BOX_P[i].y, BOX_P[i].a};
        fld_baffle bf = {FLD_BAFFLE_RECT, 0.2, 0.35, 0, 1.5 * M_PI};
        t0 = now();
        fld_model *E = fld_edge_new(&bf, pp, 3, AIR, err, sizeof err);
        for (int k = 0; k < nf; k++) {
            fld_sol *s = fld_solve(E, f[k], err, sizeof err);
            double x[3] = {0, 0, 2};
            double complex pe[3];
            fld_pressure(s, 1, x, pe, err, sizeof err);
            fld_sol_free(s);
        }
        te[r] = now() - t0;
        t0 = now();
        double hd[FLD_SPIN_N][3], vd[FLD_SPIN_N][3], pts[2 * FLD_SPIN_N][3];
        fld_spin_dirs(hd, vd);
        for (int a = 0; a < FLD_SPIN_N; a++)
            for (int c = 0; c < 3; c++) { pts[a][c] = 2 * hd[a][c]; pts[FLD_SPIN_N + a][c] = 2 * vd[a][c]; }
        for (int k = 0; k < nf; k++) {
            fld_sol *s = fld_solve(E, f[k], err, sizeof err);
            double complex pe[2 * FLD_SPIN_N * 3];
            fld_pressure(s, 2 * FLD_SPIN_N, &pts[0][0], pe, err, sizeof err);
            fld_sol_free(s);
        }
        ts[r] = now() - t0;
        fld_model_free(E);
        printf("run %d: BEM sweep %.1f s (of which the 37 angles %.2f s of thread time), edge model on axis %.3f s, edge model on the 70 orbit points %.2f s\n",
               r + 1, tb[r], tpost, te[r], ts[r]);
        fflush(stdout);
    }
    qsort(tb, (size_t)runs, sizeof(double), cmpd);
    qsort(te, (size_t)runs, sizeof(double), cmpd);
    qsort(ts, (size_t)runs, sizeof(double), cmpd);
    printf("\n20 l box (0.2 x 0.35 x 0.29 m), woofer a = 80 mm, tweeter 13 mm, port 25 mm on the front; 200 frequencies\n"
           "log-spaced 20 Hz .. 5 kHz, 6 facets per wavelength (%d facets at 5 kHz), 2 threads; medians of %d runs:\n"
           "  BEM, cold (every mesh built), 3 sources, Z and 37 angles per frequency: %.1f s\n"
           "  the 37 angles' post-processing (last run, summed over frequencies): %.2f s\n"
           "  edge model, on axis: %.3f s; on the 70 CTA-2034 orbit points: %.2f s\n",
           (int)nfac, runs, tb[runs / 2], tpost, te[runs / 2], ts[runs / 2]);
    free(tb);
    free(te);
    free(ts);
    free(q.p);
    free(q.Z);
    free(q.tpost);
    free(f);
}

static void spin_study(void)
{
    char err[512];
    fld_body b = {FLD_BODY_BOX, {0.2, 0.35, 0.29}, BOX_P, 3, NULL, 0};
    fld_model *M = fld_bem_body_new(&b, AIR, NULL, err, sizeof err);
    fld_piston pp[3];
    for (int i = 0; i < 3; i++) pp[i] = (fld_piston){BOX_P[i].x, BOX_P[i].y, BOX_P[i].a};
    fld_baffle bf = {FLD_BAFFLE_RECT, 0.2, 0.35, 0, 1.5 * M_PI};
    fld_model *E = fld_edge_new(&bf, pp, 3, AIR, err, sizeof err);
    if (!M || !E) die("spin", err);
    double hd[FLD_SPIN_N][3], vd[FLD_SPIN_N][3], dirs[2 * FLD_SPIN_N][3];
    fld_spin_dirs(hd, vd);
    memcpy(dirs, hd, sizeof hd);
    memcpy(dirs[FLD_SPIN_N], vd, sizeof vd);
    /* the woofer alone, 1e-3 m^3/s, far field referred to 1 m */
    printf("CTA-2034-A curves of the woofer of the 20 l box, volume velocity 1e-3 m^3/s, far field at 1 m, dB SPL:\n"
           "BEM (CHIEF, 6 facets per wavelength) and the edge model (front edges of open angle 3 pi/2)\n\n"
           "| f (Hz) | on | LW | ER | SP | PIR | SPDI | ERDI | edge: on | LW | ER | SP | SPDI |\n"
           "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    static const double f[8] = {100, 200, 400, 700, 1000, 1500, 2000, 3000};
    for (int i = 0; i < 8; i++) {
        fld_spin sp[2];
        for (int m = 0; m < 2; m++) {
            fld_sol *s = fld_solve(m ? E : M, f[i], err, sizeof err);
            if (!s) die("spin", err);
            double complex F[2 * FLD_SPIN_N * 3], h[FLD_SPIN_N], v[FLD_SPIN_N];
            fld_far(s, 2 * FLD_SPIN_N, &dirs[0][0], F);
            for (int a = 0; a < FLD_SPIN_N; a++) {
                h[a] = 1e-3 * F[3 * a];
                v[a] = 1e-3 * F[3 * (FLD_SPIN_N + a)];
            }
            fld_spin_eval(h, v, &sp[m]);
            fld_sol_free(s);
        }
        printf("| %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.1f | %.1f | %.1f | %.1f | %.2f |\n", f[i], sp[0].on,
               sp[0].lw, sp[0].er, sp[0].sp, sp[0].pir, sp[0].spdi, sp[0].erdi, sp[1].on, sp[1].lw, sp[1].er, sp[1].sp, sp[1].spdi);
        fflush(stdout);
    }
    fld_model_free(M);
    fld_model_free(E);
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "all";
    int runs = argc > 2 ? atoi(argv[2]) : 3, all = !strcmp(what, "all");
    if (runs < 1) runs = 1;
    if (all || !strcmp(what, "sphere")) sphere_study();
    if (all || !strcmp(what, "converge")) {
        converge_study();
        converge_box();
    }
    if (all || !strcmp(what, "box")) box_study();
    if (all || !strcmp(what, "speed")) speed_study(runs);
    if (all || !strcmp(what, "spin")) spin_study();
    return 0;
}
