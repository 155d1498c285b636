/* Polar sets' file names (io/polar.c) in the measurement programs' naming,
 * the E series (util/eseries.c) and the minimum phase (util/minphase.c)
 * of closed forms. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../io/polar.h"
#include "../../util/eseries.h"
#include "../../util/minphase.h"
#include "unit.h"

static void name(const char *id, const char *file, double angle, int plane)
{
    double a = NAN;
    int p = -3;
    const char *why = "";
    int rc = ms_polar_name(file, &a, &p, &why);
    CHECK(id, rc == 0 && a == angle && p == plane, "'%s': rc %d, angle %g, plane %d (%s); want %g, %d", file, rc, a, p, why,
          angle, plane);
}

static void bad(const char *id, const char *file, const char *want)
{
    double a;
    int p;
    const char *why = "";
    int rc = ms_polar_name(file, &a, &p, &why);
    CHECK(id, rc < 0 && !strcmp(why, want), "'%s': rc %d, '%s'", file, rc, why);
}

int main(void)
{
    /* VituixCAD: "<name> hor|ver <angle>.<ext>" */
    name("polar.vituixcad.hor", "woofer hor 30.frd", 30, MS_PLANE_H);
    name("polar.vituixcad.neg", "woofer hor -30.frd", -30, MS_PLANE_H);
    name("polar.vituixcad.ver", "woofer ver 10.txt", 10, MS_PLANE_V);
    name("polar.vituixcad.rear", "W18E001 hor 180.frd", 180, MS_PLANE_H);
    name("polar.vituixcad.neg180", "woofer hor -180.frd", 180, MS_PLANE_H);
    name("polar.vituixcad.case", "Mid HOR 20.FRD", 20, MS_PLANE_H);
    name("polar.words", "tweeter_Vertical_+40.txt", 40, MS_PLANE_V);
    /* REW: the measurement's name as the user gave it, an angle in degrees */
    name("polar.rew.deg", "woofer_+30deg.txt", 30, -1);
    name("polar.rew.degsign", "woofer 15 deg.txt", 15, -1);
    name("polar.rew.degree-sign", "woofer 45\xc2\xb0.txt", 45, -1);
    name("polar.rew.minus-deg", "woofer -15deg.txt", -15, -1);
    /* ARTA: three digits, 0 .. 350 (the far side as 360 less the angle) */
    name("polar.arta.000", "woof_000.frd", 0, -1);
    name("polar.arta.030", "woof_030.frd", 30, -1);
    name("polar.arta.330", "woof_330.frd", -30, -1);
    name("polar.arta.h", "woof_H030.frd", 30, MS_PLANE_H);
    name("polar.arta.v", "woof_V-10.frd", -10, MS_PLANE_V);
    /* minus as m, decimals with a point or a comma */
    name("polar.m", "W18_H_m30.txt", -30, MS_PLANE_H);
    name("polar.decimal", "woofer hor 7.5.frd", 7.5, MS_PLANE_H);
    name("polar.decimal-comma", "woofer hor 7,5.frd", 7.5, MS_PLANE_H);
    name("polar.last-number", "W18E001-08 2.83V hor 60.frd", 60, MS_PLANE_H);
    bad("polar.no-number", "woofer hor.frd", "has no number for the angle in its name");
    bad("polar.both", "woofer hor ver 10.frd", "names both the horizontal and the vertical plane");

    /* a set: -180 and 180 one direction, a plane word on some names only */
    char dir[] = "/tmp/msspice-polar-XXXXXX", path[256];
    if (mkdtemp(dir)) {
        const char *names[] = {"w hor -180.frd", "w hor 180.frd", "w hor 0.frd", "w ver 10.frd", "w 20.frd"};
        for (int i = 0; i < 5; i++) {
            snprintf(path, sizeof path, "%s/%s", dir, names[i]);
            FILE *f = fopen(path, "w");
            if (f) fclose(f);
        }
        snprintf(path, sizeof path, "%s/w*.frd", dir);
        ms_polar_set set = {0};
        ms_diag d;
        ms_diag_init(&d);
        int rc = ms_polar_find(&set, path, MS_PLANE_H, "frd 'w'", &d, NULL);
        CHECK("polar.set", rc == 0 && set.n == 4 && set.file[0].angle == 0 && set.file[1].angle == 20 &&
              set.file[2].angle == 180 && strstr(set.file[2].path, "w hor -180.frd") && set.file[3].plane == MS_PLANE_V &&
              set.file[3].angle == 10, "rc %d, %d files", rc, set.n);
        ms_polar_free(&set);
        ms_diag_free(&d);
        for (int i = 0; i < 5; i++) {
            snprintf(path, sizeof path, "%s/%s", dir, names[i]);
            remove(path);
        }
        remove(dir);
    }

    CHECK_CLOSE("eseries.e12", ms_eseries_nearest(12, 0.64e-3), 0.68e-3, 1e-15);
    CHECK_CLOSE("eseries.e12.decade", ms_eseries_nearest(12, 9.5e-6), 10e-6, 1e-15);
    CHECK_CLOSE("eseries.e24", ms_eseries_nearest(24, 4.5), 4.7, 1e-15);
    CHECK_CLOSE("eseries.e24.exception", ms_eseries_nearest(24, 2.68), 2.7, 1e-15);
    CHECK_CLOSE("eseries.e6", ms_eseries_nearest(6, 2.6), 2.2, 1e-15);
    CHECK_CLOSE("eseries.e48", ms_eseries_nearest(48, 1.02), 1.00, 1e-15);
    CHECK_CLOSE("eseries.e96", ms_eseries_nearest(96, 1.015e3), 1.02e3, 1e-15);
    CHECK("eseries.parse", ms_eseries_parse("e12") == 12 && ms_eseries_parse("E96") == 96 && !ms_eseries_parse("E10"),
          "E12, E96, E10");

    /* a first-order low-pass over 2 Hz - 200 kHz: -45 degrees at its 1 kHz corner; the tails continue
     * its end slopes, 0 and -1, which are its asymptotes */
    int n = 0;
    double f[2000], lm[2000], ph[2000];
    for (double x = 2; x <= 2e5; x *= pow(2, 1.0 / 12)) {
        f[n] = x;
        lm[n] = log(cabs(1 / (1 + I * x / 1000)));
        n++;
    }
    ms_tails used;
    ms_minphase(f, lm, n, NULL, ph, &used);
    double worst = 0;
    for (int i = 0; i < n; i++)
        if (f[i] >= 20 && f[i] <= 2e4) worst = fmax(worst, fabs(ph[i] - carg(1 / (1 + I * f[i] / 1000))));
    CHECK("minphase.lp1", worst * 180 / M_PI < 0.02, "worst %g degrees", worst * 180 / M_PI);
    CHECK("minphase.lp1.slopes", fabs(used.lo) < 1e-4 && fabs(used.hi + 1) < 1e-4, "slopes %g %g", used.lo, used.hi);
    /* a pure slope: its tails alone, -90 degrees everywhere */
    for (int i = 0; i < n; i++) lm[i] = -log(f[i]);
    ms_minphase(f, lm, n, NULL, ph, NULL);
    worst = 0;
    for (int i = 0; i < n; i++) worst = fmax(worst, fabs(ph[i] + M_PI / 2));
    CHECK("minphase.slope", worst < 1e-9, "worst %g rad", worst);
    return unit_failures != 0;
}
