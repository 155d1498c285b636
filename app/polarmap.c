/* msspice plot --polar: a sweep stepped over one parameter (an angle:
 * .step param ang -180 180 10 and spl(..., angle={ang})) drawn as a polar
 * map, the way directivity is read: frequency (log) across, the angle up,
 * the level in colour, normalised to the on-axis response (the variant
 * whose angle is 0; without one, each frequency's loudest angle). */
#include "polarmap.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../util/xalloc.h"

static void quote(FILE *g, const char *s)
{
    fputc('\'', g);
    for (; *s; s++) fputs(*s == '\'' ? "''" : (char[]){*s, 0}, g);
    fputc('\'', g);
}

ms_status ms_plot_polar(const ms_table *t, const int *first, int nvar, int col, const char *out, const char *title,
                  const char *script)
{
    int nc = t->ncols, npts = first[1] - first[0];
    for (int v = 0; v < nvar; v++)
        if (first[v + 1] - first[v] != npts) {
            fprintf(stderr, "%s: error: --polar: the variants' sweeps differ in length (%d and %d points)\n", t->path,
                    npts, first[v + 1] - first[v]);
            return MS_ERR_INPUT;
        }
    const char *ext = strrchr(out, '.');
    const char *term = ext && !strcmp(ext, ".png") ? "pngcairo size 1000,620 font 'sans,10'"
                     : ext && !strcmp(ext, ".svg") ? "svg size 1000,620 dynamic font 'sans,10'" : NULL;
    if (!term) {
        fprintf(stderr, "msspice: error: output '%s' must end in .png or .svg\n", out);
        return MS_ERR_INPUT;
    }
    int ref = -1;   /* the on-axis variant */
    for (int v = 0; v < nvar && ref < 0; v++)
        if (t->v[(size_t)first[v] * nc] == 0) ref = v;
    char data[4200];
    if (script) snprintf(data, sizeof data, "%s.polar.dat", script);
    else snprintf(data, sizeof data, "%s/msspice-polar-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    FILE *f = NULL;
    if (script) f = fopen(data, "w");
    else {
        int fd = mkstemp(data);
        f = fd >= 0 ? fdopen(fd, "w") : NULL;
    }
    if (!f) {
        fprintf(stderr, "msspice: error: cannot write '%s': %s\n", data, strerror(errno));
        return MS_ERR_INPUT;
    }
    double lo = 0;
    for (int v = 0; v < nvar; v++) {   /* one block a variant: gnuplot's pm3d grid */
        for (int k = 0; k < npts; k++) {
            double y = t->v[(size_t)(first[v] + k) * nc + col], r = -INFINITY;
            if (ref >= 0) r = t->v[(size_t)(first[ref] + k) * nc + col];
            else
                for (int w = 0; w < nvar; w++) r = fmax(r, t->v[(size_t)(first[w] + k) * nc + col]);
            double z = y - r;
            if (isfinite(z) && z < lo) lo = z;
            fprintf(f, "%.10g %.10g %.10g\n", t->v[(size_t)(first[v] + k) * nc + 1], t->v[(size_t)first[v] * nc],
                    isfinite(z) ? z : -200.0);
        }
        fputc('\n', f);
    }
    if (fclose(f)) { if (!script) unlink(data); return MS_ERR_INPUT; }
    FILE *g = script ? fopen(script, "w") : popen("gnuplot", "w");
    if (!g) { if (!script) unlink(data); return MS_ERR_INPUT; }
    fprintf(g, "set terminal %s\nset output ", term);
    quote(g, out);
    fprintf(g, "\nset logscale x\nset xlabel 'frequency (Hz)'\nset ylabel ");
    char yl[256];
    snprintf(yl, sizeof yl, "%s (degrees)", t->hdr[0]);
    quote(g, yl);
    fputs(" noenhanced", g);
    fprintf(g, "\nset cblabel ");
    quote(g, ref >= 0 ? "level re the on-axis response (dB)" : "level re the loudest angle (dB)");
    fprintf(g, "\nset title ");
    quote(g, title ? title : t->hdr[col]);
    fputs(" noenhanced", g);
    /* 3 dB above the axis at most, the floor where the map has it or 40 dB down */
    fprintf(g, "\nset cbrange [%g:3]\nset yrange [*:*]\nset xrange [*:*]\nset ytics 30\nset palette rgbformulae 33,13,10\n"
            "set view map\nset pm3d map corners2color c1\nunset key\nsplot ", fmax(floor(lo / 3) * 3, -40));
    quote(g, data);
    fprintf(g, " using 1:2:3 with pm3d\n");
    int st = script ? fclose(g) != 0 : pclose(g);
    if (!script) unlink(data);
    if (st) fprintf(stderr, "msspice: error: gnuplot failed (status %d)\n", st);
    return st ? MS_ERR_IO : MS_OK;
}
