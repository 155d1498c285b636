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
#include "cli.h"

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
    else snprintf(data, sizeof data, "%s/msspice-polar-XXXXXX", ms_tmpdir());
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
    /* The levels re the reference, then gnuplot's pm3d grid of the cells'
     * edges: each cell centred on its angle and its frequency (edges half
     * way between neighbours, in log frequency), so that every variant and
     * every point is drawn and a symmetric pattern is a symmetric map; with
     * corners2color c1 a cell takes the value of its first corner, the edge
     * point (v, k) below and before it whichever way the steps run. */
    double lo = 0, *z = ms_xmalloc(sizeof *z * (size_t)nvar * npts);
    for (int v = 0; v < nvar; v++)
        for (int k = 0; k < npts; k++) {
            double y = t->v[(size_t)(first[v] + k) * nc + col], r = -INFINITY;
            if (ref >= 0) r = t->v[(size_t)(first[ref] + k) * nc + col];
            else
                for (int w = 0; w < nvar; w++) r = fmax(r, t->v[(size_t)(first[w] + k) * nc + col]);
            double d = y - r;
            if (isfinite(d) && d < lo) lo = d;
            z[(size_t)v * npts + k] = isfinite(d) ? d : -200.0;
        }
    double *ae = ms_xmalloc(sizeof *ae * (size_t)(nvar + 1)), *fe = ms_xmalloc(sizeof *fe * (size_t)(npts + 1));
    for (int v = 0; v <= nvar; v++) {
        double a0 = t->v[(size_t)first[v < nvar ? v : nvar - 1] * nc];
        if (nvar == 1) ae[v] = a0 + (v ? 5 : -5);
        else if (v == 0) ae[v] = a0 - (t->v[(size_t)first[1] * nc] - a0) / 2;
        else if (v == nvar) ae[v] = a0 + (a0 - t->v[(size_t)first[nvar - 2] * nc]) / 2;
        else ae[v] = (t->v[(size_t)first[v - 1] * nc] + a0) / 2;
    }
    for (int k = 0; k <= npts; k++) {
        double f0 = t->v[(size_t)(first[0] + (k < npts ? k : npts - 1)) * nc + 1];
        double fp = npts > 1 ? t->v[(size_t)(first[0] + (k == 0 ? 1 : k < npts ? k - 1 : npts - 2)) * nc + 1] : f0;
        if (npts == 1) fe[k] = f0 * (k ? 1.1 : 1 / 1.1);
        else if (k == 0 || k == npts) fe[k] = f0 * sqrt(f0 / fp);   /* half a step beyond the end */
        else fe[k] = sqrt(fp * f0);
    }
    for (int v = 0; v <= nvar; v++) {
        for (int k = 0; k <= npts; k++)
            fprintf(f, "%.10g %.10g %.10g\n", fe[k], ae[v],
                    z[(size_t)(v < nvar ? v : nvar - 1) * npts + (k < npts ? k : npts - 1)]);
        fputc('\n', f);
    }
    double xlo = fmin(fe[0], fe[npts]), xhi = fmax(fe[0], fe[npts]);
    double ylo = fmin(ae[0], ae[nvar]), yhi = fmax(ae[0], ae[nvar]);
    free(z);
    free(ae);
    free(fe);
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
    fprintf(g, "\nset cbrange [%g:3]\nset yrange [%.10g:%.10g]\nset xrange [%.10g:%.10g]\nset ytics 30\nset palette rgbformulae 33,13,10\n"
            "set view map\nset pm3d map corners2color c1\nunset key\nsplot ", fmax(floor(lo / 3) * 3, -40), ylo, yhi, xlo,
            xhi);
    quote(g, data);
    fprintf(g, " using 1:2:3 with pm3d\n");
    int st = script ? fclose(g) != 0 : pclose(g);
    if (!script) unlink(data);
    if (st) fprintf(stderr, "msspice: error: gnuplot failed (status %d)\n", st);
    return st ? MS_ERR_IO : MS_OK;
}
