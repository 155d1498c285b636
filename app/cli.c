#include "cli.h"
#include "../util/sivalue.h"
#include "../util/units.h"
#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* Each command's usage lines, in the order of the summary. */
static const struct { const char *cmd, *text; } usage[] = {
    {"run", "usage: msspice run DECK.cir [-o FILE] [--format csv|raw|frd|zma] [--meas FILE|-] [--doe FILE|-] [--opt FILE|-]\n"
            "                   [--impulse FILE|-] [-D NAME=VALUE ...] [--digits N] [-j THREADS] [--no-cache] [--stats]\n"
            "                   [--shard K/N]\n"},
    {"merge", "       msspice merge PART.csv ... [-o FILE]\n"},
    {"diff", "       msspice diff A.csv B.csv [--rtol R] [--atol A] [--tol 'COLUMNS=VALUE[%]' ...]\n"
             "       msspice diff A.csv MEASURED --mag COLUMN [--phase COLUMN] [tolerances]\n"},
    {"ts", "       msspice ts DECK.cir [-o FILE]\n"},
    {"spin", "       msspice spin DECK.cir [-o FILE] [-r DIST] [-j THREADS]\n"},
    {"align", "       msspice align DRIVER [--sealed [qtc=Q] | --vented QB3|B4|SBB4|C4|SC4|BE4] [--ql Q]\n"
              "                     [--port r=R [endcorr=K]] [--driver NAME] [--drive V] [-o FILE] [--deck FILE]\n"},
    {"fit", "       msspice fit FREE.zma [--mass KG LOADED.zma | --box M3 BOXED.zma] [--sd M2 | --a M]\n"
            "                   [--coil le|rle|lr2|semi] [--range LO:HI] [--temp C] [--pressure PA] [--rho R] [--c C]\n"
            "                   [-o REPORT.csv] [--subckt FILE] [--name NAME] [--curves FILE.csv] [--plot FILE.png]\n"},
    {"driver", "       msspice driver import HORNRESP.txt [--name NAME] [-o FILE]\n"},
    {"modes", "       msspice modes DECK.cir [--model NAME] [-n N] [-D NAME=VALUE ...] [--lumped] [--png PREFIX]\n"
              "                     [--ods F1,F2,...] [--vtk FILE.vtu] [--inp FILE.inp] [-o FILE]\n"},
    {"plot", "       msspice plot A.csv [B.csv ...] [-o OUT.png|OUT.svg] [--title T] [--yrange PANEL=LO:HI ...]\n"
             "                    [--columns GLOB ...] [--diff] [--polar] [--deck DECK] [--script FILE]\n"},
    {"elements", "       msspice elements\n"},
};

ms_status ms_usage(FILE *f, ms_status rc)
{
    for (size_t i = 0; i < sizeof usage / sizeof usage[0]; i++) fputs(usage[i].text, f);
    fputs("       msspice --version | --help\n"
          "Numbers are SI, with SPICE's scale suffixes (10m, 2.2k, 1meg), on the command line as in decks.\n"
          "See msspice(1) and msspice-netlist(5).\n", f);
    return rc;
}

ms_status ms_cmd_usage(FILE *f, const char *cmd)
{
    for (size_t i = 0; i < sizeof usage / sizeof usage[0]; i++)
        if (!strcmp(usage[i].cmd, cmd)) {
            const char *t = usage[i].text;
            if (strncmp(t, "usage:", 6)) fprintf(f, "usage:%s", t + 6);   /* its first line starts the usage */
            else fputs(t, f);
            fprintf(f, "Numbers are SI, with SPICE's scale suffixes (10m, 2.2k, 1meg). See msspice(1), COMMANDS.\n");
            return MS_OK;
        }
    return ms_usage(f, MS_OK);
}

int ms_parse_si(const char *opt, const char *s, const char *unit, double *v)
{
    ms_diag d;
    ms_diag_init(&d);
    int bad = ms_si_text(&d, NULL, opt, s, unit) < 0;   /* "20L", "10mg": the SI spelling */
    ms_diag_free(&d);
    if (bad) return -1;
    const char *trap = NULL;
    int r = ms_parse_number_range(s, v, &trap);
    if (r != 1) {
        fprintf(stderr, "msspice: error: %s expects a number, got '%s' (SI, with the SPICE scale suffixes f p n u m k "
                "meg g t)\n", opt, s);
        return -1;
    }
    if (trap) fprintf(stderr, "msspice: warning: %s '%s': %s\n", opt, s, trap);
    return 0;
}

int ms_parse_num(const char *opt, const char *s, double *v) { return ms_parse_si(opt, s, "", v); }

const char *ms_tmpdir(void)
{
    const char *d = getenv("TMPDIR");
    return d && *d ? d : "/tmp";
}

const char *ms_opt_threads(int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    if (strncmp(a, "-j", 2)) return NULL;
    if (a[2]) return a + 2;
    return *i + 1 < argc ? argv[++*i] : NULL;
}

int ms_parse_threads(const char *s, int *threads)
{
    double v;
    if (ms_parse_num("-j", s, &v)) return -1;
    if (v != (int)v || v < 1) { fprintf(stderr, "msspice: error: -j must be a positive integer\n"); return -1; }
    *threads = (int)v;
    return 0;
}

int ms_parse_range_end(const char *s, const char *end, const char *unit, char *buf, double *v)
{
    memcpy(buf, s, (size_t)(end - s));
    buf[end - s] = 0;
    return ms_parse_si("--range", buf, unit, v);
}

FILE *ms_open_out(const char *path)
{
    if (!path || !strcmp(path, "-")) return stdout;
    FILE *f = fopen(path, "w");
    if (!f) fprintf(stderr, "msspice: error: cannot write '%s': %s\n", path, strerror(errno));
    return f;
}

int ms_close_out(FILE *f, const char *path)
{
    if (!f) return 0;
    int bad = fflush(f) || ferror(f);
    if (f != stdout && fclose(f)) bad = 1;
    if (bad) fprintf(stderr, "msspice: error: write failed%s%s\n", path ? ": " : "", path ? path : "");
    return bad;
}

/* Each command's options (msspice(1), COMMANDS): their did-you-mean. */
#define O(k, t, u, h) {.name = k, .type = MS_P_##t, .unit = u, .pos = -1, .help = h}
#define OUT O("-o", FILE, "", "output file (- : standard output)")
static const char *const formats[] = {"csv", "raw", "frd", "zma", NULL};
static const char *const alignments[] = {"QB3", "B4", "SBB4", "C4", "SC4", "BE4", NULL};
static const char *const coils[] = {"le", "rle", "lr2", "semi", NULL};
static const ms_ptable opt_run[] = {
    OUT, {.name = "--format", .type = MS_P_WORD, .unit = "", .pos = -1, .words = formats, .help = "output format"},
    O("--meas", FILE, "", "measure results"), O("--doe", FILE, "", "design-of-experiments table"),
    O("--opt", FILE, "", "optimizer's report"), O("--impulse", FILE, "", "impulse and step responses"),
    O("-D", EXPR, "", "NAME=VALUE: a top-level .param overridden"), O("--digits", INT, "", "significant digits, 1 to 17"),
    O("-j", INT, "", "threads"), O("--no-cache", FLAG, "", "no FEA disk cache"), O("--stats", FLAG, "", "statistics on stderr"),
    O("--shard", WORD, "", "K/N: the K-th of N parts of the variants"), {NULL}};
static const ms_ptable opt_out[] = {OUT, {NULL}};
static const ms_ptable opt_diff[] = {
    O("--rtol", REAL, "", "relative tolerance"), O("--atol", REAL, "", "absolute tolerance"),
    O("--tol", WORD, "", "COLUMNS=VALUE[%]: a tolerance of some columns"), O("--mag", WORD, "", "measured magnitude column"),
    O("--phase", WORD, "", "measured phase column"), {NULL}};
static const ms_ptable opt_spin[] = {OUT, O("-r", REAL, "m", "listening distance"), O("-j", INT, "", "threads"), {NULL}};
static const ms_ptable opt_align[] = {
    O("--sealed", FLAG, "", "a sealed box"), {.name = "--vented", .type = MS_P_WORD, .unit = "", .pos = -1, .words = alignments,
    .help = "a vented box's alignment"}, O("--ql", REAL, "", "the box's leakage Q"), O("--port", WORD, "", "r=R [endcorr=K]: the port"),
    O("--driver", WORD, "", "the driver's name in the file"), O("--drive", REAL, "V", "drive voltage"), OUT,
    O("--deck", FILE, "", "a deck of the design"), {NULL}};
static const ms_ptable opt_fit[] = {
    O("--mass", REAL, "kg", "added mass of the loaded measurement"), O("--box", REAL, "m^3", "box volume of the boxed measurement"),
    O("--sd", REAL, "m^2", "radiating area"), O("--a", REAL, "m", "radiating radius"),
    {.name = "--coil", .type = MS_P_WORD, .unit = "", .pos = -1, .words = coils, .help = "the coil's model"},
    O("--range", WORD, "Hz", "LO:HI: the band fitted"), O("--temp", REAL, "C", "air temperature"),
    O("--pressure", REAL, "Pa", "static pressure"), O("--rho", REAL, "kg/m^3", "air density"), O("--c", REAL, "m/s", "speed of sound"),
    OUT, O("--subckt", FILE, "", "a subcircuit of the fitted driver"), O("--name", WORD, "", "the driver's name"),
    O("--curves", FILE, "", "measured and fitted curves"), O("--plot", FILE, "", "a picture of the curves"),
    O("--title", WORD, "", "the picture's title"), {NULL}};
static const ms_ptable opt_driver[] = {O("--name", WORD, "", "the driver's name"), OUT, {NULL}};
static const ms_ptable opt_modes[] = {
    O("--model", WORD, "", "the shell63 model"), O("-n", INT, "", "modes"), O("-D", EXPR, "", "NAME=VALUE: a .param overridden"),
    O("--lumped", FLAG, "", "the lumped equivalent"), O("--png", FILE, "", "pictures of the modes"),
    O("--ods", WORD, "Hz", "F1,F2,...: operating deflection shapes"), O("--vtk", FILE, "", "the modes for ParaView"),
    O("--inp", FILE, "", "a CalculiX deck"), OUT, {NULL}};
static const ms_ptable opt_plot[] = {
    OUT, O("--title", WORD, "", "title"), O("--yrange", WORD, "", "PANEL=LO:HI"), O("--columns", WORD, "", "GLOB: columns plotted"),
    O("--diff", FLAG, "", "differences to the first file"), O("--polar", FLAG, "", "a polar plot"),
    O("--deck", FILE, "", "the deck of the results"), O("--script", FILE, "", "the gnuplot script"), {NULL}};
static const struct { const char *cmd; const ms_ptable *opts; } cmd_opts[] = {
    {"run", opt_run}, {"merge", opt_out}, {"diff", opt_diff}, {"ts", opt_out}, {"spin", opt_spin}, {"align", opt_align},
    {"fit", opt_fit}, {"driver", opt_driver}, {"modes", opt_modes}, {"plot", opt_plot},
};

const ms_ptable *ms_cli_options(const char *cmd)
{
    for (size_t i = 0; i < sizeof cmd_opts / sizeof cmd_opts[0]; i++)
        if (!strcmp(cmd_opts[i].cmd, cmd)) return cmd_opts[i].opts;
    return NULL;
}

ms_status ms_bad_option(const char *cmd, const char *opt)
{
    const ms_ptable *t = ms_cli_options(cmd);
    char hint[80] = "";
    if (t && strlen(opt) > 2) ms_ptable_hint(&t, 1, opt, hint, sizeof hint);   /* not -x: every letter is one from -o */
    fprintf(stderr, "msspice: error: unknown option '%s'%s\n", opt, hint);
    return MS_ERR_INPUT;
}

/* -D NAME=VALUE: an override of a top-level .param; the value is an
 * expression of the deck's parameters. */
int ms_parse_define(const char *arg, const ms_design *dsn, ms_arena *a, ms_diag *dg, ms_override *ov)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg || !eq[1]) {
        fprintf(stderr, "msspice: error: -D expects NAME=VALUE, got '%s'\n", arg);
        return -1;
    }
    char *name = ms_strlower(a, ms_strndup(a, arg, (size_t)(eq - arg)));
    ov->slot = ms_scope_find_local(dsn->global, name);
    if (ov->slot < 0) {
        fprintf(stderr, "msspice: error: -D %s: the deck has no top-level .param '%s'\n", arg, name);
        return -1;
    }
    ms_srcfile *sf = ms_alloc(a, sizeof *sf);
    sf->path = "<command-line>";
    /* as in a netlist, the value may be written in braces or quotes */
    const char *v = eq + 1;
    size_t n = strlen(v);
    int wrapped = n >= 2 && ((v[0] == '{' && v[n - 1] == '}') || (v[0] == '\'' && v[n - 1] == '\''));
    ms_loc loc = {sf, 1, (int)(v - arg) + 1 + wrapped};
    ov->e = nl_parse_expr_string(a, dg, wrapped ? ms_strndup(a, v + 1, n - 2) : v, loc);
    return ov->e ? 0 : -1;
}

void ms_gnuplot_quoted(FILE *g, const char *s)
{
    fputc('\'', g);
    for (; *s; s++) {
        if (*s == '\'') fputc('\'', g);
        fputc(*s, g);
    }
    fputc('\'', g);
}
