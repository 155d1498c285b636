#include "shape.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../fea/picture.h"
#include "cli.h"

static void quoted(FILE *g, const char *s) { ms_gnuplot_quoted(g, s); }

int ms_shape_png(const fea_model *fm, const double *u, const char *path, const char *title)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/msspice-shape-XXXXXX", ms_tmpdir());
    if (!mkdtemp(dir)) { fprintf(stderr, "msspice: error: cannot make a temporary directory: %s\n", strerror(errno)); return 1; }
    char top[4200], sec[4200];
    snprintf(top, sizeof top, "%s/top.dat", dir);
    snprintf(sec, sizeof sec, "%s/sec.dat", dir);
    FILE *ft = fopen(top, "w"), *fs = fopen(sec, "w");
    if (ft && fs) fea_picture_data(&fm->mesh, u, ft, fs);
    int bad = !ft || !fs;
    if (ft && fclose(ft)) bad = 1;
    if (fs && fclose(fs)) bad = 1;
    int rc = 0;
    if (bad) { fprintf(stderr, "msspice: error: cannot write the picture's data in %s\n", dir); rc = 1; }
    FILE *g = rc ? NULL : popen("gnuplot", "w");
    if (!rc && !g) { fprintf(stderr, "msspice: error: cannot run gnuplot\n"); rc = 1; }
    if (g) {
        fputs("set terminal pngcairo size 1200,520 font 'sans,10' noenhanced\nset output ", g);
        quoted(g, path);
        fputs("\nset multiplot layout 1,2 title ", g);
        quoted(g, title);
        fputs("\nset palette defined (-1 '#2040c0', 0 '#f4f4f4', 1 '#c02020')\nset cbrange [-1:1]\n"
              "set pm3d map corners2color mean\nset size ratio -1\nunset key\n"
              "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset cblabel 'normal displacement / its largest'\n"
              "set title 'top view'\nsplot ", g);
        quoted(g, top);
        fputs(" using 1:2:3:4 with pm3d\nunset pm3d\nunset colorbox\nset size noratio\nset xlabel 'x (mm)'\n"
              "set ylabel 'z (mm)'\n", g);
        fputs("set title 'section y = middle: as meshed (grey), deformed (red)'\nplot ", g);
        quoted(g, sec);
        fputs(" index 0 with lines lc rgb '#a0a0a0' lw 1, ", g);
        quoted(g, sec);
        fputs(" index 1 with lines lc rgb '#c02020' lw 2\nunset multiplot\n", g);
        int st = pclose(g);
        if (st) { fprintf(stderr, "msspice: error: gnuplot failed drawing '%s' (status %d)\n", path, st); rc = 1; }
    }
    remove(top);
    remove(sec);
    rmdir(dir);
    return rc;
}
