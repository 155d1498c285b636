/* The shell FEA against analytic and published values (mesh densities as
 * stated; convergence study in docs/fea-validation.md). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../../fea/harmonic.h"
#include "unit.h"

static cholmod_common cm;

/* DOF digits as a mask: "126" -> bits 0, 1, 5 */
static unsigned dofs(const char *s) { unsigned m = 0; for (; *s; s++) m |= 1u << (*s - '1'); return m; }

/* Uniform pressure p (along each element's normal) as a free-DOF vector. */
static void pressure_vector(const fea_mesh *m, const fea_system *s, double p, double *f)
{
    memset(f, 0, sizeof(double) * (size_t)s->n);
    for (int e = 0; e < m->ne; e++) {
        double x[4][3], fv[24];
        int nn = m->conn[4 * e + 3] < 0 ? 3 : 4;
        for (int i = 0; i < nn; i++) memcpy(x[i], m->xyz + 3 * m->conn[4 * e + i], sizeof x[i]);
        fea_shell_pressure((const double (*)[3])x, nn, p, fv);
        for (int i = 0; i < nn; i++)
            for (int d = 0; d < 6; d++) {
                int q = s->map[6 * m->conn[4 * e + i] + d];
                if (q >= 0) f[q] += fv[6 * i + d];
            }
    }
}

/* ---- clamped circular plate: Bessel functions for the analytic response */
static double bessel_i(int nu, double x)   /* I0, I1 by their series */
{
    double t = nu ? x / 2 : 1, s = 0;
    for (int k = 0; k < 200; k++) {
        s += t;
        t *= (x / 2) * (x / 2) / ((k + 1.0) * (k + 1.0 + nu));
        if (t < 1e-18 * s) break;
    }
    return s;
}
static double clamped_char(double l) { return j0(l) * bessel_i(1, l) + bessel_i(0, l) * j1(l); }

int main(void)
{
    cholmod_start(&cm);
    cm.print = 0;
    const double a = 0.1, t = 0.001, E = 70e9, nu = 0.3, rho = 2700;
    const double D = E * t * t * t / (12 * (1 - nu * nu));
    fea_material mat[2] = {{E, nu, rho, t}, {E, nu, rho, t}};
    char err[256];

    /* 1. clamped circular plate, O-grid 32 x 24: Leissa's lambda^2 for the first six modes */
    {
        fea_mesh m = {0};
        fea_build_disc(&m, a, 32, 24, 0);
        fea_fix fx[2] = {{fea_mesh_find_set(&m, "edge"), 077}, {fea_mesh_find_set(&m, "all"), dofs("126")}};
        fea_system s;
        int bad;
        CHECK("fea.disc.assemble", !fea_assemble(&m, mat, 1, fx, 2, NULL, 0, NULL, &cm, &s, &bad), "assembly failed");
        fea_modes md;
        int r = fea_eigen(&s, 8, -1.0, &md, err, sizeof err);
        CHECK("fea.disc.eigen", r == 0 && md.n >= 6, "%s", err);
        static const double lam2[6] = {10.2158, 21.2604, 21.2604, 34.8770, 34.8770, 39.7711};
        for (int i = 0; r == 0 && i < 6; i++) {
            char id[32];
            snprintf(id, sizeof id, "fea.leissa.%d", i + 1);
            double want = lam2[i] / (2 * M_PI * a * a) * sqrt(D / (rho * t));
            CHECK_CLOSE(id, sqrt(md.lambda[i]) / (2 * M_PI), want, 0.005);
        }
        fea_modes_free(&md);

        /* 2. static uniform pressure: centre deflection q a^4 / (64 D) */
        double *f = malloc(sizeof(double) * (size_t)s.n), *x = malloc(sizeof(double) * (size_t)s.n);
        pressure_vector(&m, &s, 1000.0, f);
        CHECK("fea.static.solve", !fea_static(&s, f, x), "static solve failed");
        int centre = -1;
        for (int i = 0; i < m.nn; i++) if (hypot(m.xyz[3 * i], m.xyz[3 * i + 1]) < 1e-9) centre = i;
        CHECK("fea.static.centre", centre >= 0, "no node at the centre");
        if (centre >= 0) CHECK_CLOSE("fea.static.w0", x[s.map[6 * centre + 2]], 1000.0 * pow(a, 4) / (64 * D), 0.005);

        /* 3. damped harmonic response to uniform pressure (hysteretic, eta = 0.05):
         *    mean deflection against the analytic sum over axisymmetric modes
         *    W_n = J0(l r/a) - J0(l)/I0(l) I0(l r/a) */
        fea_set *all = (fea_set *)fea_mesh_find_set(&m, "all");
        fea_system s2;
        CHECK("fea.disc.assemble_radiate", !fea_assemble(&m, mat, 1, fx, 2, NULL, 0, all, &cm, &s2, &bad), "assembly failed");
        pressure_vector(&m, &s2, 1.0, s2.f);
        {   /* a force driving a surface is that of a uniform pressure F/A: the consistent nodal
             * shares int N_i dA, not A_e/4 per corner (they differ on the O-grid's skewed quads) */
            fea_system s3;
            double F = 0.13, A = fea_set_area(&m, all), worst = 0, big = 0;
            CHECK("fea.disc.assemble_drive", !fea_assemble(&m, mat, 1, fx, 2, all, F, all, &cm, &s3, &bad), "assembly failed");
            double *fp = calloc((size_t)s3.n, sizeof(double));
            pressure_vector(&m, &s3, F / A, fp);
            for (int i = 0; i < s3.n; i++) {
                worst = fmax(worst, fabs(s3.f[i] - fp[i]));
                big = fmax(big, fabs(fp[i]));
            }
            CHECK("fea.disc.drive_consistent", worst <= 1e-12 * big, "drive differs from the pressure's loads by %g of %g", worst, big);
            free(fp);
            fea_system_free(&s3);
        }
        fea_damping dmp = {.kind = FEA_DAMP_HYST, .eta = 0.05};
        double lam[10], guess[10] = {3.196, 6.306, 9.439, 12.577, 15.716, 18.857, 21.997, 25.138, 28.279, 31.420};
        for (int k = 0; k < 10; k++) {   /* bisection on the characteristic equation */
            double lo = guess[k] - 0.2, hi = guess[k] + 0.2;
            for (int it = 0; it < 200; it++) {
                double mid = 0.5 * (lo + hi);
                if ((clamped_char(lo) < 0) == (clamped_char(mid) < 0)) lo = mid; else hi = mid;
            }
            lam[k] = 0.5 * (lo + hi);
        }
        CHECK_CLOSE("fea.bessel.root1", lam[0] * lam[0], 10.2158, 1e-4);
        double fr[5], w1 = lam[0] * lam[0] / (a * a) * sqrt(D / (rho * t)), w2 = lam[1] * lam[1] / (a * a) * sqrt(D / (rho * t));
        fr[0] = 0.5 * w1 / (2 * M_PI); fr[1] = w1 / (2 * M_PI); fr[2] = 2 * w1 / (2 * M_PI);
        fr[3] = w2 / (2 * M_PI); fr[4] = 1.3 * w2 / (2 * M_PI);
        double complex um[5];
        r = fea_harmonic_direct(&s2, &dmp, fr, 5, 2, um, err, sizeof err);
        CHECK("fea.harmonic.direct", r == 0, "%s", err);
        for (int q = 0; r == 0 && q < 5; q++) {
            double w = 2 * M_PI * fr[q];
            double complex ana = 0;
            for (int k = 0; k < 10; k++) {
                const int N = 4000;
                double intW = 0, intW2 = 0, c = j0(lam[k]) / bessel_i(0, lam[k]);
                for (int i = 0; i <= N; i++) {   /* Simpson in r */
                    double rr = a * i / N, wgt = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
                    double W = j0(lam[k] * rr / a) - c * bessel_i(0, lam[k] * rr / a);
                    intW += wgt * W * 2 * M_PI * rr;
                    intW2 += wgt * W * W * 2 * M_PI * rr;
                }
                intW *= a / N / 3;
                intW2 *= a / N / 3;
                double wk = lam[k] * lam[k] / (a * a) * sqrt(D / (rho * t));
                ana += intW * intW / (M_PI * a * a) / (rho * t * intW2 * (wk * wk * (1 + I * 0.05) - w * w));
            }
            char id[40];
            snprintf(id, sizeof id, "fea.harmonic.%d.mag", q + 1);
            CHECK_CLOSE(id, cabs(um[q]), cabs(ana), 0.01);
            /* At a resonance (points 2 and 4) the phase turns by ~2/eta per unit
             * of relative frequency, so the mesh's 0.03-0.13 % eigenfrequency
             * error shows as 0.01-0.05 rad there; the phase is checked off
             * resonance, the magnitude everywhere. */
            if (q == 1 || q == 3) continue;
            snprintf(id, sizeof id, "fea.harmonic.%d.phase", q + 1);
            CHECK(id, fabs(carg(um[q] / ana)) < 0.01, "phase difference %g rad", carg(um[q] / ana));
        }
        fea_system_free(&s2);
        free(f); free(x);
        fea_system_free(&s);
        fea_mesh_free(&m);
    }

    /* 4. simply supported square plate 48 x 48: w_mn = pi^2 (m^2 + n^2)/a^2 sqrt(D/(rho t)) */
    {
        fea_mesh m = {0};
        double L = 0.2;
        fea_build_rect(&m, L, L, 48, 48);
        fea_fix fx[2] = {{fea_mesh_find_set(&m, "edge"), dofs("3")}, {fea_mesh_find_set(&m, "all"), dofs("126")}};
        fea_system s;
        int bad;
        CHECK("fea.rect.assemble", !fea_assemble(&m, mat, 1, fx, 2, NULL, 0, NULL, &cm, &s, &bad), "assembly failed");
        fea_modes md;
        int r = fea_eigen(&s, 8, -1.0, &md, err, sizeof err);
        CHECK("fea.ss.eigen", r == 0 && md.n >= 6, "%s", err);
        static const int mn2[6] = {2, 5, 5, 8, 10, 10};
        for (int i = 0; r == 0 && i < 6; i++) {
            char id[32];
            snprintf(id, sizeof id, "fea.ss.%d", i + 1);
            double want = M_PI * M_PI * mn2[i] / (L * L) * sqrt(D / (rho * t)) / (2 * M_PI);
            CHECK_CLOSE(id, sqrt(md.lambda[i]) / (2 * M_PI), want, 0.005);
        }
        fea_modes_free(&md);
        fea_system_free(&s);
        fea_mesh_free(&m);
    }

    /* 4b. free structure: a free square plate has six rigid-body modes at
     *     ~0 Hz (the negative shift keeps K - sigma M positive definite), then
     *     its first flexural mode, Leissa: lambda^2 = 13.468 (nu = 0.3) */
    {
        fea_mesh m = {0};
        double L = 0.2;
        fea_build_rect(&m, L, L, 24, 24);
        fea_system s;
        int bad;
        CHECK("fea.free.assemble", !fea_assemble(&m, mat, 1, NULL, 0, NULL, 0, NULL, &cm, &s, &bad), "assembly failed");
        fea_modes md;
        int r = fea_eigen(&s, 8, -pow(2 * M_PI * 1.0, 2), &md, err, sizeof err);
        CHECK("fea.free.eigen", r == 0 && md.n >= 7, "%s", err);
        double f7 = r == 0 ? sqrt(fabs(md.lambda[6])) / (2 * M_PI) : 0;
        for (int i = 0; r == 0 && i < 6; i++) {
            char id[32];
            snprintf(id, sizeof id, "fea.free.rigid.%d", i + 1);
            CHECK(id, sqrt(fabs(md.lambda[i])) / (2 * M_PI) < 1e-3 * f7, "mode %d at %g Hz", i + 1,
                  sqrt(fabs(md.lambda[i])) / (2 * M_PI));
        }
        if (r == 0) CHECK_CLOSE("fea.free.first", f7, 13.468 / (2 * M_PI * L * L) * sqrt(D / (rho * t)), 0.01);
        fea_modes_free(&md);
        fea_system_free(&s);
        fea_mesh_free(&m);
    }

    /* 5. curved shell: the Scordelis-Lo roof (R 25, L 50, 80 degrees, t 0.25,
     *    E 4.32e8, nu 0, self weight 90 per area, rigid diaphragms at the
     *    ends): vertical deflection at the middle of the free edge 0.3024
     *    (MacNeal & Harder 1985). Full roof, 24 x 24 flat facets. */
    {
        fea_mesh m = {0};
        const double R = 25, Lr = 50, th = 40 * M_PI / 180;
        const int nx = 24, ny = 24;
        for (int j = 0; j <= ny; j++)
            for (int i = 0; i <= nx; i++) {
                double phi = -th + 2 * th * j / ny;
                fea_mesh_add_node(&m, Lr * i / nx, R * sin(phi), R * cos(phi));
            }
        fea_set *all = fea_mesh_add_set(&m, "all", FEA_SET_ELEMS), *ends = fea_mesh_add_set(&m, "ends", FEA_SET_NODES),
                *pin = fea_mesh_add_set(&m, "pin", FEA_SET_NODES);
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++) {
                int n0 = j * (nx + 1) + i;
                fea_set_push(all, fea_mesh_add_elem(&m, n0, n0 + 1, n0 + nx + 2, n0 + nx + 1, 0));
            }
        for (int j = 0; j <= ny; j++) { fea_set_push(ends, j * (nx + 1)); fea_set_push(ends, j * (nx + 1) + nx); }
        fea_set_push(pin, (ny / 2) * (nx + 1) + nx / 2);
        fea_material sl[1] = {{4.32e8, 0.0, 1.0, 0.25}};
        fea_fix fx[2] = {{ends, dofs("23")}, {pin, dofs("1")}};
        fea_system s;
        int bad;
        CHECK("fea.slab.assemble", !fea_assemble(&m, sl, 1, fx, 2, NULL, 0, NULL, &cm, &s, &bad), "assembly failed");
        double *f = calloc((size_t)s.n, sizeof(double)), *x = malloc(sizeof(double) * (size_t)s.n);
        for (int e = 0; e < m.ne; e++) {
            double xe[4][3], fv[24];
            for (int i = 0; i < 4; i++) memcpy(xe[i], m.xyz + 3 * m.conn[4 * e + i], sizeof xe[i]);
            fea_shell_pressure((const double (*)[3])xe, 4, 1.0, fv);
            for (int i = 0; i < 4; i++) {
                int q = s.map[6 * m.conn[4 * e + i] + 2];
                double w = sqrt(fv[6 * i] * fv[6 * i] + fv[6 * i + 1] * fv[6 * i + 1] + fv[6 * i + 2] * fv[6 * i + 2]);
                if (q >= 0) f[q] -= 90.0 * w;
            }
        }
        CHECK("fea.scordelis.solve", !fea_static(&s, f, x), "static solve failed");
        int node = 0 * (nx + 1) + nx / 2;   /* free edge (phi = -40 deg), mid-span */
        CHECK_CLOSE("fea.scordelis.w", -x[s.map[6 * node + 2]], 0.3024, 0.01);
        printf("# Scordelis-Lo roof, 24 x 24: w = %.5f (reference 0.3024)\n", -x[s.map[6 * node + 2]]);
        free(f); free(x);
        fea_system_free(&s);
        fea_mesh_free(&m);
    }

    /* 6. direct and modal methods agree (microspeaker, hysteretic eta = 0.1,
     *    modes up to 2x the top frequency plus the static residual) */
    {
        fea_mesh m = {0};
        fea_microspeaker g = {7.8e-3, 29e-6, 0.5e-3, 0.4e-3, 3e-3, 0, 1e-3, 0, 0, 8, 4, 8, 4, 0};
        fea_build_microspeaker(&m, &g);
        fea_material mm[2] = {{3.35e9, 0.36, 1270, 29e-6}, {40e9, 0.3, 6000, 0.15e-3}};
        fea_fix fx[2] = {{fea_mesh_find_set(&m, "rim"), 077}, {fea_mesh_find_set(&m, "coil"), dofs("12")}};
        fea_system s;
        int bad;
        CHECK("fea.micro.assemble", !fea_assemble(&m, mm, 2, fx, 2, fea_mesh_find_set(&m, "drive"), 0.13, fea_mesh_find_set(&m, "diaphragm"), &cm, &s, &bad), "assembly failed");
        fea_modes md;
        int r = fea_eigen(&s, 120, -1.0, &md, err, sizeof err);
        CHECK("fea.micro.eigen", r == 0 && sqrt(md.lambda[md.n - 1]) / (2 * M_PI) > 30000, "%s", err);
        /* the inertia count of K - lambda M against the modes ARPACK found below lambda */
        double fc[5] = {1000, 5000, 12000, 20000, 30000};
        for (int q = 0; q < 5 && r == 0; q++) {
            double lam = pow(2 * M_PI * fc[q], 2);
            int below = 0;
            for (int k = 0; k < md.n; k++) below += md.lambda[k] < lam;
            char id[40];
            snprintf(id, sizeof id, "fea.micro.count.%g", fc[q]);
            int got = fea_count_below(&s, lam);
            CHECK(id, got == below, "inertia gives %d modes below %g Hz, ARPACK %d", got, fc[q], below);
        }
        double fr[5] = {200, 800, 5000, 12000, 15000};
        double complex ud[5], um[5];
        fea_damping dmp = {.kind = FEA_DAMP_HYST, .eta = 0.1};
        CHECK("fea.micro.direct", !fea_harmonic_direct(&s, &dmp, fr, 5, 2, ud, err, sizeof err), "%s", err);
        CHECK("fea.micro.modal", !fea_harmonic_modal(&s, &md, &dmp, fr, 5, 1, um, err, sizeof err), "%s", err);
        for (int q = 0; q < 5; q++) {
            char id[40];
            snprintf(id, sizeof id, "fea.direct-modal.%g", fr[q]);
            CHECK(id, cabs(um[q] - ud[q]) <= 0.01 * cabs(ud[q]), "modal %g%+gi direct %g%+gi", creal(um[q]), cimag(um[q]),
                  creal(ud[q]), cimag(ud[q]));
        }
        fea_modes_free(&md);
        fea_system_free(&s);
        fea_mesh_free(&m);
    }
    /* 7. rings that double the points around (ncirc): the same diaphragm as
     *    a uniform mesh with as many points around, its piston mode within
     *    1e-4, with fewer nodes; every normal +z-consistent */
    {
        double f1[2];
        int nn[2];
        for (int k = 0; k < 2; k++) {
            fea_mesh m = {0};
            fea_microspeaker g = {7.8e-3, 29e-6, 0.75e-3, 0.2e-3, 4e-3, 0, 1e-3, 0, 0, k ? 4 : 16, 4, 8, 4, k ? 64 : 0};
            fea_build_microspeaker(&m, &g);
            int bad = -1;
            CHECK(k ? "fea.ncirc.orientation" : "fea.uniform.orientation", !fea_mesh_check_orientation(&m, &bad),
                  "element %d flipped", bad);
            fea_material mm[2] = {{3.35e9, 0.36, 1270, 29e-6}, {40e9, 0.3, 6000, 0.15e-3}};
            fea_fix fx[2] = {{fea_mesh_find_set(&m, "rim"), 077}, {fea_mesh_find_set(&m, "coil"), dofs("12")}};
            fea_system s;
            CHECK("fea.ncirc.assemble", !fea_assemble(&m, mm, 2, fx, 2, fea_mesh_find_set(&m, "drive"), 0.13, fea_mesh_find_set(&m, "diaphragm"), &cm, &s, &bad), "assembly failed");
            fea_modes md;
            int r = fea_eigen(&s, 1, -1.0, &md, err, sizeof err);
            f1[k] = r == 0 ? sqrt(md.lambda[0]) / (2 * M_PI) : NAN;
            nn[k] = m.nn;
            if (r == 0) fea_modes_free(&md);
            fea_system_free(&s);
            fea_mesh_free(&m);
        }
        CHECK_CLOSE("fea.ncirc.mode", f1[1], f1[0], 1e-4);
        CHECK("fea.ncirc.smaller", nn[1] < nn[0], "%d nodes against %d", nn[1], nn[0]);
        printf("# 64 points around: uniform (nsec 16) %.4f Hz, %d nodes; doubling rings (nsec 4) %.4f Hz, %d nodes\n",
               f1[0], nn[0], f1[1], nn[1]);
    }
    /* 12. classical laminate theory (fea/laminate.c): a symmetric laminate of
     * isotropic plies, 0.3 mm aluminium / 0.4 mm PEI / 0.3 mm aluminium:
     * D11 = sum E_k (z_k^3 - z_{k-1}^3) / (3 (1 - nu_k^2)), D12 = nu_k times
     * that, D66 = sum G_k (z^3 - z^3)/3, A11 = sum E_k t_k / (1 - nu_k^2), B = 0,
     * the same at any angle; a two-ply one's B11 = sum Q11 (z_k^2 - z_{k-1}^2)/2;
     * a ply turned by 90 degrees exchanges D11 and D22 */
    {
        fea_material lam = {0};
        lam.nlayer = 3;
        lam.layer[0] = (fea_layer){0.3e-3, 70e9, 70e9, 0.33, 70e9 / 2.66, 2700, 0};
        lam.layer[1] = (fea_layer){0.4e-3, 3.35e9, 3.35e9, 0.36, 3.35e9 / 2.72, 1270, 0};
        lam.layer[2] = lam.layer[0];
        double z[4] = {-0.5e-3, -0.2e-3, 0.2e-3, 0.5e-3}, d11 = 0, d12 = 0, d66 = 0, a11 = 0, i0 = 0;
        for (int k = 0; k < 3; k++) {
            const fea_layer *L = &lam.layer[k];
            double c3 = (pow(z[k + 1], 3) - pow(z[k], 3)) / 3;
            d11 += L->e1 * c3 / (1 - L->nu12 * L->nu12);
            d12 += L->nu12 * L->e1 * c3 / (1 - L->nu12 * L->nu12);
            d66 += L->g12 * c3;
            a11 += L->e1 * L->t / (1 - L->nu12 * L->nu12);
            i0 += L->rho * L->t;
        }
        fea_section sc, sr;
        fea_section_of(&lam, 0, &sc);
        fea_section_of(&lam, 0.7, &sr);
        CHECK_CLOSE("fea.clt.d11", sc.D[0][0], d11, 1e-12);
        CHECK_CLOSE("fea.clt.d12", sc.D[0][1], d12, 1e-12);
        CHECK_CLOSE("fea.clt.d66", sc.D[2][2], d66, 1e-12);
        CHECK_CLOSE("fea.clt.a11", sc.A[0][0], a11, 1e-12);
        CHECK_CLOSE("fea.clt.i0", sc.I0, i0, 1e-12);
        CHECK("fea.clt.b0", fabs(sc.B[0][0]) + fabs(sc.B[0][1]) < 1e-12 * a11 * 1e-3 && fabs(sc.I1) < 1e-15, "B11 %g", sc.B[0][0]);
        CHECK_CLOSE("fea.clt.isotropic-angle", sr.D[0][0], d11, 1e-12);
        CHECK("fea.clt.isotropic-d16", fabs(sr.D[0][2]) < 1e-12 * d11, "D16 %g", sr.D[0][2]);
        fea_material two = lam;
        two.nlayer = 2;
        two.layer[0].t = two.layer[1].t = 0.5e-3;
        fea_section_of(&two, 0, &sc);
        double q1 = 70e9 / (1 - 0.33 * 0.33), q2 = 3.35e9 / (1 - 0.36 * 0.36);
        CHECK_CLOSE("fea.clt.b11", sc.B[0][0], (q1 * (0.0 - 0.25e-6) + q2 * (0.25e-6 - 0.0)) / 2, 1e-12);
        fea_material ply = {0};
        ply.nlayer = 1;
        ply.layer[0] = (fea_layer){1e-3, 20e9, 5e9, 0.25, 3e9, 1500, 0};
        fea_section_of(&ply, 0, &sc);
        ply.layer[0].theta = 90;
        fea_section_of(&ply, 0, &sr);
        CHECK_CLOSE("fea.clt.ply90", sr.D[0][0], sc.D[1][1], 1e-12);
        CHECK_CLOSE("fea.clt.ply90-d12", sr.D[0][1], sc.D[0][1], 1e-12);
    }
    cholmod_finish(&cm);
    return unit_failures != 0;
}
