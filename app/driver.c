/* msspice driver import FILE: a driver file of another program (Hornresp,
 * WinISD, Klippel LPM, .sdrv: io/driverfile.h) as a .subckt holding a
 * YDRIVER, to .include and place with X. The same files are read by
 * YDRIVER's file= (elements/driver.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "../elements/registry.h"
#include "../io/driverfile.h"
#include "../util/sivalue.h"
#include "cli.h"

/* The YDRIVER card of the file's values (the order of the manual's synopsis). */
static void card(FILE *f, const ms_driverfile *df)
{
    static const int order[] = {MS_DF_RE, MS_DF_LE, MS_DF_BL, MS_DF_MMS, MS_DF_MMD, MS_DF_CMS, MS_DF_RMS, MS_DF_SD,
                                MS_DF_L2, MS_DF_R2, MS_DF_XMAX, MS_DF_PE};
    fprintf(f, "YDRIVER d ep em front rear");
    for (size_t i = 0; i < sizeof order / sizeof *order; i++) {
        int id = order[i];
        if (id == MS_DF_L2 && !isnan(df->v[id])) fprintf(f, " model=lr2");
        if (!isnan(df->v[id])) fprintf(f, " %s=%.10g", ms_df_name[id], df->v[id]);
    }
    fputc('\n', f);
}

ms_status ms_cmd_driver(int argc, char **argv)
{
    const char *path = NULL, *out = NULL, *name = "imported";
    if (argc < 1 || strcmp(argv[0], "import")) {
        fprintf(stderr, "msspice: error: driver takes 'import FILE' (a Hornresp, WinISD, Klippel LPM or .sdrv file)\n");
        return MS_ERR_INPUT;
    }
    for (int i = 1; i < argc; i++) {
        if ((!strcmp(argv[i], "-o") || !strcmp(argv[i], "--name")) && i + 1 >= argc) {
            fprintf(stderr, "msspice: error: %s needs a value\n", argv[i]);
            return MS_ERR_INPUT;
        }
        if (!strcmp(argv[i], "-o")) out = argv[++i];
        else if (!strcmp(argv[i], "--name")) name = argv[++i];
        else if (argv[i][0] == '-' && argv[i][1]) return ms_bad_option("driver", argv[i]);
        else if (!path) path = argv[i];
        else { fprintf(stderr, "msspice: error: driver import takes one file\n"); return MS_ERR_INPUT; }
    }
    if (!path) { fprintf(stderr, "msspice: error: driver import needs a file\n"); return MS_ERR_INPUT; }
    ms_diag d;
    ms_diag_init(&d);
    ms_driverfile df;
    int rc = ms_driverfile_read(&df, path, &d, NULL);
    /* each value against YDRIVER's plausible range, at its line: the warning the card would give when used */
    ms_srcfile src = {path, NULL, 0, 0};
    for (int i = 0; !rc && i < MS_DF_NYD; i++)
        for (const ms_param *q = el_driver.params; q->name && !isnan(df.v[i]); q++)
            if (!strcmp(q->name, ms_df_name[i])) {
                ms_loc at = {&src, df.line[i], 1};
                ms_si_plausible(&d, &at, q->name, "the imported driver", NULL, df.v[i], q->unit, q->lo, q->hi);
            }
    ms_diag_free(&d);
    if (rc) return MS_ERR_INPUT;
    FILE *f = ms_open_out(out);
    if (!f) return MS_ERR_INPUT;
    fprintf(f, "* %s: imported by msspice driver import from the %s %s\n", name, df.format, path);
    if (df.ignored[0]) fprintf(f, "* not imported (no YDRIVER value): %s\n", df.ignored);
    fprintf(f, ".subckt %s ep em front rear\n", name);
    card(f, &df);
    fprintf(f, ".ends %s\n", name);
    return ms_close_out(f, out) ? MS_ERR_IO : MS_OK;
}
