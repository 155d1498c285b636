/* An msspice(3) client: runs a deck with NAME=VALUE overrides and writes
 * every variant as `msspice run --digits 17 --meas MEAS.csv` does: the
 * sweep (stepped parameters, freq, the printed columns) on standard output
 * and the measures (stepped parameters, then each .meas value; an empty
 * cell where one failed) to MEAS.csv.
 *
 *   cc -o example docs/example.c $(pkg-config --cflags --libs msspice)
 *   ./example deck.cir meas.csv vb=2e-6
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <msspice.h>

/* A CSV field: quoted where it holds a comma or a quote, as msspice writes it. */
static void put_name(const char *s, FILE *f)
{
    if (!strpbrk(s, ",\"")) { fputs(s, f); return; }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void row_start(const msspice_result *r, int v, FILE *f)
{
    for (int j = 0; j < msspice_result_params(r); j++) fprintf(f, "%.17g,", msspice_result_param(r, v, j));
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s DECK.cir MEAS.csv [NAME=VALUE ...]\n", argv[0]);
        return 2;
    }
    int status;
    msspice_deck *deck = msspice_deck_open(argv[1], &status);
    if (!deck) { fprintf(stderr, "%s\n", msspice_status_string(status)); return 3; }
    fputs(msspice_deck_diagnostics(deck), stderr);
    int n = argc - 3;
    const char **names = calloc((size_t)n + 1, sizeof *names);
    double *values = calloc((size_t)n + 1, sizeof *values);
    for (int i = 0; i < n; i++) {
        char *eq = strchr(argv[3 + i], '=');
        if (!eq) { fprintf(stderr, "expected NAME=VALUE, got %s\n", argv[3 + i]); return 2; }
        *eq = 0;
        names[i] = argv[3 + i];
        values[i] = strtod(eq + 1, NULL);
    }
    msspice_result *r = msspice_run(deck, n, names, values, &status);
    if (!r) { fprintf(stderr, "%s\n", msspice_status_string(status)); return 3; }
    fputs(msspice_result_diagnostics(r), stderr);
    FILE *m = NULL;
    if (status != MSSPICE_OK && status != MSSPICE_ERR_SOLVE)
        fprintf(stderr, "msspice_run: %s\n", msspice_status_string(status));
    else if (!(m = fopen(argv[2], "w"))) perror(argv[2]);
    if (!m) {
        msspice_result_free(r);
        msspice_deck_free(deck);
        free(names);
        free(values);
        return 1;
    }
    int np = msspice_result_params(r), nc = msspice_result_columns(r), nm = msspice_result_measures(r);
    for (int j = 0; j < np; j++) {
        put_name(msspice_result_param_name(r, j), stdout);
        putchar(',');
        put_name(msspice_result_param_name(r, j), m);
        fputs(j + 1 < np || nm ? "," : "\n", m);
    }
    printf("freq");
    for (int c = 0; c < nc; c++) {
        putchar(',');
        put_name(msspice_result_column_name(r, c), stdout);
    }
    printf("\n");
    for (int k = 0; k < nm; k++) {
        put_name(msspice_result_measure_name(r, k), m);
        fputs(k + 1 < nm ? "," : "\n", m);
    }
    for (int v = 0; v < msspice_result_variants(r); v++) {
        const double *f = msspice_result_freq(r, v);
        for (int k = 0; k < msspice_result_points(r, v); k++) {
            row_start(r, v, stdout);
            printf("%.17g", f[k]);
            for (int c = 0; c < nc; c++) printf(",%.17g", msspice_result_column(r, v, c)[k]);
            printf("\n");
        }
        for (int j = 0; j < np; j++) fprintf(m, "%.17g%s", msspice_result_param(r, v, j), j + 1 < np || nm ? "," : "\n");
        for (int k = 0; k < nm; k++) {
            double y = msspice_result_measure(r, v, k);
            if (!isnan(y)) fprintf(m, "%.17g", y);
            fputs(k + 1 < nm ? "," : "\n", m);
        }
    }
    fclose(m);
    msspice_result_free(r);
    msspice_deck_free(deck);
    free(names);
    free(values);
    return status == MSSPICE_OK ? 0 : 1;
}
