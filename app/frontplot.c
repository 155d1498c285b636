/* msspice plot of a pareto history: the objectives of every feasible
 * evaluation in grey, the front (rank 1) over them. */
#include "frontplot.h"
#include <errno.h>
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../util/csv.h"
#include "../util/xalloc.h"
#include "cli.h"

static char *first_line(FILE *f)
{
    char *line = NULL;
    size_t cap = 0;
    if (getline(&line, &cap, f) < 0) { free(line); return NULL; }
    line[strcspn(line, "\r\n")] = 0;
    return line;
}

int ms_is_front_file(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    char *h = first_line(f);
    fclose(f);
    size_t n = h ? strlen(h) : 0;
    int yes = h && !strncmp(h, "eval,kind,", 10) && n > 5 && !strcmp(h + n - 5, ",rank");
    free(h);
    return yes;
}

ms_status ms_plot_front(const char *path, const char *const *cols, int ncols, const char *out, const char *title,
                  const char *script)
{
    const char *ext = strrchr(out, '.');
    const char *term = ext && !strcmp(ext, ".png") ? "pngcairo size %d,%d font 'sans,10'"
                     : ext && !strcmp(ext, ".svg") ? "svg size %d,%d dynamic font 'sans,10'" : NULL;
    if (!term) { fprintf(stderr, "msspice: error: output '%s' must end in .png or .svg\n", out); return MS_ERR_INPUT; }
    FILE *f = fopen(path, "r");
    if (!f) { fprintf(stderr, "msspice: error: cannot read '%s': %s\n", path, strerror(errno)); return MS_ERR_INPUT; }
    char *hline = first_line(f), **hdr = NULL;
    int nh = ms_csv_split(hline, &hdr), obj[16], nobj = 0, feas = nh - 2, rank = nh - 1;
    ms_status rc = MS_OK;
    /* the objectives: the columns named, else the two before c1 (the constraints) or feasible */
    int end = feas;
    for (int c = 2; c < nh; c++)
        if (!strcmp(hdr[c], "c1")) { end = c; break; }
    if (!ncols) {
        obj[0] = end - 2, obj[1] = end - 1, nobj = 2;
        if (obj[0] < 3) { fprintf(stderr, "%s: error: no objective columns in this history\n", path); rc = MS_ERR_INPUT; }
    }
    for (int q = 0; q < ncols && !rc; q++) {
        int any = 0;
        for (int c = 2; c < end; c++)
            if (!fnmatch(cols[q], hdr[c], FNM_CASEFOLD)) {
                if (nobj == 16) break;
                obj[nobj++] = c, any = 1;
            }
        if (!any) {
            fprintf(stderr, "msspice: error: --columns '%s' matches no column of the history '%s'\n", cols[q], path);
            rc = MS_ERR_INPUT;
        }
    }
    if (!rc && nobj < 2) {
        fprintf(stderr, "msspice: error: a front is drawn in two objectives or more; --columns names %d\n", nobj);
        rc = MS_ERR_INPUT;
    }
    char data[4200];
    FILE *d = NULL;
    if (!rc) {
        if (script) snprintf(data, sizeof data, "%s.front.dat", script);
        else snprintf(data, sizeof data, "%s/msspice-front-XXXXXX", ms_tmpdir());
        if (script) d = fopen(data, "w");
        else {
            int fd = mkstemp(data);
            d = fd >= 0 ? fdopen(fd, "w") : NULL;
        }
        if (!d) { fprintf(stderr, "msspice: error: cannot write '%s': %s\n", data, strerror(errno)); rc = MS_ERR_INPUT; }
    }
    /* the data: every feasible row, its objectives and its rank (block 0), then the front alone, in
     * the order of the first objective drawn (block 1) */
    int nfront = 0, lineno = 1;
    char *line = NULL;
    size_t cap = 0;
    char *front = NULL;
    size_t flen = 0;
    FILE *fr = rc ? NULL : open_memstream(&front, &flen);
    while (!rc && getline(&line, &cap, f) >= 0) {
        lineno++;
        line[strcspn(line, "\r\n")] = 0;
        char **v = NULL;
        int n = ms_csv_split(line, &v);
        if (n != nh) {
            fprintf(stderr, "%s:%d:1: error: %d fields where the header has %d\n", path, lineno, n, nh);
            rc = MS_ERR_INPUT;
        } else if (!strcmp(v[feas], "1")) {
            for (int k = 0; k < nobj; k++) fprintf(d, "%s ", v[obj[k]]);
            fprintf(d, "%s\n", v[rank]);
            if (!strcmp(v[rank], "1")) {
                for (int k = 0; k < nobj; k++) fprintf(fr, "%s ", v[obj[k]]);
                fprintf(fr, "1\n");
                nfront++;
            }
        }
        free(v);
    }
    free(line);
    fclose(f);
    if (fr) fclose(fr);
    if (d) {
        fprintf(d, "\n\n%s", front ? front : "");
        if (fclose(d)) rc = MS_ERR_INPUT;
    }
    free(front);
    if (!rc && !nfront) { fprintf(stderr, "%s: error: no point of the history is on the front (rank 1)\n", path); rc = MS_ERR_INPUT; }
    FILE *g = rc ? NULL : script ? fopen(script, "w") : popen("gnuplot", "w");
    if (!rc && !g) rc = MS_ERR_INPUT;
    if (g) {
        int np = nobj * (nobj - 1) / 2, ncol = np == 1 ? 1 : np <= 4 ? 2 : 3, nrow = (np + ncol - 1) / ncol;
        fprintf(g, "set terminal ");
        fprintf(g, term, 520 * ncol + (np == 1 ? 280 : 0), (np == 1 ? 560 : 420 * nrow));
        fprintf(g, "\nset output ");
        ms_gnuplot_quoted(g, out);
        fprintf(g, "\nset grid\nset key top right\nset multiplot layout %d,%d title ", nrow, ncol);
        ms_gnuplot_quoted(g, title ? title : "Pareto front");
        fputs(" noenhanced\n", g);
        for (int a = 0; a < nobj; a++)
            for (int b = a + 1; b < nobj; b++) {
                fprintf(g, "set xlabel ");
                ms_gnuplot_quoted(g, hdr[obj[a]]);
                fprintf(g, " noenhanced\nset ylabel ");
                ms_gnuplot_quoted(g, hdr[obj[b]]);
                fprintf(g, " noenhanced\nplot ");
                ms_gnuplot_quoted(g, data);
                fprintf(g, " index 0 using %d:%d with points pt 7 ps 0.3 lc rgb '#b0b0b0' title 'evaluations', ", a + 1, b + 1);
                ms_gnuplot_quoted(g, data);
                fprintf(g, " index 1 using %d:%d with points pt 7 ps 0.7 lc rgb '#c02020' title 'front (rank 1)'\n", a + 1,
                        b + 1);
            }
        fputs("unset multiplot\n", g);
        int st = script ? fclose(g) != 0 : pclose(g);
        if (st) { fprintf(stderr, "msspice: error: gnuplot failed (status %d)\n", st); rc = MS_ERR_IO; }
    }
    if (!script && d) unlink(data);
    free(hdr);
    free(hline);
    return rc;
}
