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

ms_status ms_bad_option(const char *opt)
{
    fprintf(stderr, "msspice: error: unknown option '%s'\n", opt);
    return MS_ERR_INPUT;
}

/* -D NAME=VALUE: an override of a top-level .param; the value is an
 * expression of the deck's parameters. */
int ms_parse_define(const char *arg, const ms_design *d, ms_arena *a, ms_diag *dg, ms_override *ov)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg || !eq[1]) {
        fprintf(stderr, "msspice: error: -D expects NAME=VALUE, got '%s'\n", arg);
        return -1;
    }
    char *name = ms_strlower(a, ms_strndup(a, arg, (size_t)(eq - arg)));
    ov->slot = ms_scope_find_local(d->global, name);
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
