#include "output.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../core/quantity.h"
#include "../io/curvefile.h"
#include "../util/csv.h"
#include "../util/numfmt.h"
#include "../util/xalloc.h"
#include "cli.h"

void ms_format_csv_header(ms_buf *b, const ms_design *dsn, const ms_variants *V)
{
    for (int j = 0; j < V->nstep; j++) {
        ms_buf_field(b, V->name[j]);
        ms_buf_putc(b, ',');
    }
    ms_buf_put(b, "freq", 4);
    int ncols = 0;
    for (int i = 0; i < dsn->nprint; i++) ncols += ms_print_width(dsn->prints.v[i]);
    for (int j = 0; j < ncols; j++) {
        ms_buf_putc(b, ',');
        ms_buf_field(b, ms_print_header(dsn, j));
    }
    ms_buf_putc(b, '\n');
}

void ms_format_csv_rows(ms_buf *b, const ms_design *dsn, const ms_variants *V, int i, const ms_values *v,
                        const ms_result *r, int digits)
{
    int nprinted = 0;
    for (int p = 0; p < dsn->nprint; p++) nprinted += ms_print_width(dsn->prints.v[p]);
    const double *sv = V->nstep ? V->val + (size_t)i * V->nstep : NULL;
    /* the rows' room at once (a number takes at most digits + 7 bytes and
     * its separator, the last one's in-place formatting MS_FMT_MAX) */
    ms_buf_reserve(b, (size_t)r->npts * (size_t)(V->nstep + 1 + nprinted) * (size_t)(digits + 8) + MS_FMT_MAX);
    if (ms_fmt_printf()) {   /* one number at a time, each through the buffer's own checks */
        for (int k = 0; k < r->npts; k++) {
            for (int j = 0; j < V->nstep; j++) {
                ms_buf_number(b, sv[j], digits);
                ms_buf_putc(b, ',');
            }
            ms_buf_number(b, v->sweep.f[k], digits);
            const double *row = r->val + (size_t)k * (size_t)r->ncols;
            for (int j = 0; j < nprinted; j++) {
                ms_buf_putc(b, ',');
                ms_buf_number(b, row[j], digits);
            }
            ms_buf_putc(b, '\n');
        }
        return;
    }
    /* the step values, the same on every row of the variant, once; then
     * each row written straight into the room reserved above */
    char stepbuf[256], *steps = stepbuf, *q;
    size_t room = (size_t)V->nstep * (size_t)(digits + 8) + MS_FMT_MAX;
    if (room > sizeof stepbuf) steps = ms_xmalloc(room);
    q = steps;
    for (int j = 0; j < V->nstep; j++) {
        q = ms_put_number(q, sv[j], digits);
        *q++ = ',';
    }
    size_t nsteps = (size_t)(q - steps);
    char *p = b->s + b->n;
    for (int k = 0; k < r->npts; k++) {
        memcpy(p, steps, nsteps);
        p = ms_put_number(p + nsteps, v->sweep.f[k], digits);
        const double *row = r->val + (size_t)k * (size_t)r->ncols;
        for (int j = 0; j < nprinted; j++) {
            *p++ = ',';
            p = ms_put_number(p, row[j], digits);
        }
        *p++ = '\n';
    }
    b->n = (size_t)(p - b->s);
    if (steps != stepbuf) ms_free(steps);
}

void ms_write_raw(FILE *f, const ms_design *dsn, const ms_values *v, const ms_result *r, const char *label)
{
    int nb = 0;
    for (int i = 0; i < dsn->elems.n; i++) nb += v->el[i].type->nbr;
    int n = dsn->nnodes - 1 + nb, nvar = 1 + n;
    if (label) fprintf(f, "Title: %s (%s)\n", dsn->title, label);
    else fprintf(f, "Title: %s\n", dsn->title);
    fprintf(f, "Date: \n");
    fprintf(f, "Plotname: AC Analysis\nFlags: complex\n");
    fprintf(f, "No. Variables: %d\nNo. Points: %d\n", nvar, v->sweep.n);
    fprintf(f, "Variables:\n\t0\tfrequency\tfrequency\tgrid=3\n");
    int k = 1;
    for (int q = 1; q < dsn->nnodes; q++) fprintf(f, "\t%d\tv(%s)\tvoltage\n", k++, (const char *)dsn->nodes.v[q]);
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        for (int b = 0; b < e->type->nbr; b++) {
            if (e->type->nbr == 1) fprintf(f, "\t%d\ti(%s)\tcurrent\n", k++, e->name);
            else fprintf(f, "\t%d\ti(%s#%d)\tcurrent\n", k++, e->name, b + 1);
        }
    }
    fputs("Values:\n", f);
    for (int p = 0; p < v->sweep.n; p++) {
        const double complex *x = r->x + (size_t)p * (size_t)n;
        fprintf(f, "%d\t\t%.15e,%.15e\n", p, v->sweep.f[p], 0.0);
        for (int j = 0; j < dsn->nnodes - 1; j++) fprintf(f, "\t%.15e,%.15e\n", creal(x[j]), cimag(x[j]));
        for (int i = 0; i < dsn->elems.n; i++) {
            const ms_elem *e = &v->el[i];
            for (int b = 0; b < e->type->nbr; b++) fprintf(f, "\t%.15e,%.15e\n", creal(x[e->br[b]]), cimag(x[e->br[b]]));
        }
    }
}

ms_status ms_write_curves(const ms_design *dsn, const ms_values *v, const ms_result *r, int zma, const char *path, int digits,
                    ms_diag *dg)
{
    const char *want = zma ? "z(" : "spl(";
    const ms_print **q = ms_xcalloc((size_t)dsn->nprint + 1, sizeof *q);
    const char **names = ms_xcalloc((size_t)dsn->nprint + 1, sizeof *names);
    int nq = 0;
    ms_status rc = MS_OK;
    for (int i = 0; i < dsn->nprint; i++) {
        const ms_print *p = dsn->prints.v[i];
        const char *name = ms_print_cplx_name(dsn, p);
        if (!name || p->ox || strncmp(name, want, strlen(want))) continue;
        int seen = 0;
        for (int j = 0; j < nq && !seen; j++) seen = !strcmp(names[j], name);
        if (!seen) names[nq] = name, q[nq++] = p;
    }
    if (!nq) {
        ms_error(dg, NULL, "--format %s: the deck prints no %s", zma ? "zma" : "frd",
                 zma ? "impedance (zm, zp, zr or zi of a voltage source)" : "pressure (spl or splp)");
        rc = MS_ERR_INPUT;
    } else if (nq > 1 && zma) {
        ms_error(dg, NULL, "--format zma: the deck prints %d impedances (%s, %s%s); a .zma holds one", nq, names[0],
                 names[1], nq > 2 ? ", ..." : "");
        rc = MS_ERR_INPUT;
    } else if (nq > 1 && (!path || !strchr(path, '*'))) {
        ms_error(dg, NULL, "--format frd: the deck prints %d pressures (%s, %s%s): name the files with a '*' in -o, "
                 "which each one's angle replaces (-o \"woofer hor *.frd\")", nq, names[0], names[1], nq > 2 ? ", ..." : "");
        rc = MS_ERR_INPUT;
    }
    for (int i = 0; !rc && i < nq; i++)
        for (int j = 0; j < i && !rc; j++)
            if (q[i]->angle == q[j]->angle) {
                ms_error(dg, NULL, "--format frd: %s and %s are at the same angle, and would go to one file", names[j],
                         names[i]);
                rc = MS_ERR_INPUT;
            }
    int n = dsn->nnodes - 1;
    for (int i = 0; i < dsn->elems.n; i++) n += v->el[i].type->nbr;
    double *mag = ms_xmalloc(((size_t)r->npts + 1) * sizeof *mag), *ph = ms_xmalloc(((size_t)r->npts + 1) * sizeof *ph);
    for (int j = 0; !rc && j < nq; j++) {
        for (int k = 0; k < r->npts; k++) {
            ms_sol s = {v, r->x + (size_t)k * (size_t)n, 2 * M_PI * v->sweep.f[k], k};
            double complex x = ms_print_cplx(q[j], &s);
            mag[k] = zma ? cabs(x) : 20 * log10(cabs(x) / 20e-6);
            ph[k] = carg(x) * 180 / M_PI;
        }
        char *file = NULL;
        if (nq > 1) {   /* the '*' of the pattern: the angle in degrees */
            const char *star = strchr(path, '*');
            char ang[32];
            snprintf(ang, sizeof ang, "%.6g", q[j]->angle * 180 / M_PI + 0.0);
            file = ms_xmalloc(strlen(path) + sizeof ang);
            sprintf(file, "%.*s%s%s", (int)(star - path), path, ang, star + 1);
        }
        FILE *f = ms_open_out(file ? file : path);
        if (!f) { free(file); rc = MS_ERR_INPUT; break; }
        char what[512];
        snprintf(what, sizeof what, "msspice: %s of %s", names[j], dsn->title);
        ms_curve_write(f, zma ? MS_CURVE_ZMA : MS_CURVE_FRD, what, v->sweep.f, mag, ph, r->npts, digits);
        if (ms_close_out(f, file ? file : path && strcmp(path, "-") ? path : NULL)) rc = MS_ERR_IO;
        free(file);
    }
    free(mag), free(ph), free(q), free(names);
    return rc;
}
