/* .options: numerics and the medium. numdgt, temp and pressure (from which
 * density, speed of sound and viscosity follow), rho and c (given instead),
 * space=half|full; ngspice's rshunt, cshunt, rseries and scale, which change
 * the circuit; ngspice options without effect in AC are accepted. Options
 * of other simulators (LTspice, HSPICE, gnucap, Xyce) are ignored with a
 * warning that names the simulator; a name near one of msspice's own is an
 * error with a did-you-mean; any other name is ignored with a warning, as
 * ngspice ignores it. The values are expressions, evaluated per variant
 * (core/design.c). */
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include "dots.h"
#include "../util/sivalue.h"
#include "../util/units.h"

static void set(ms_design *dsn, ms_optvalue *o, const char *key, const char *unit, const nl_card *c, int i, ms_diag *dg)
{
    const nl_item *it = c->it[i];
    if (it->k == NL_I_WORD && ms_si_text(dg, &it->loc, key, it->text, unit) < 0) return;
    const ms_expr *e = nl_item_expr(it, dsn->arena, dg);
    if (!e) return;
    o->v = (ms_pvalue){e, dsn->global, it->k == NL_I_WORD ? ms_strdup(dsn->arena, it->text) : NULL};
    o->loc = c->it[i]->loc;
}

/* msspice's own options: those read as expressions per variant (id: the
 * ms_optvalue's place in the design), and space, validity and vport (id -1),
 * read here. In the order of their did-you-mean. */
#define OPT(k, f, u, h) {.name = k, .id = (int)offsetof(ms_design, f), .type = MS_P_REAL, .unit = u, .pos = -1, .help = h}
static const char *const spaces[] = {"half", "full", NULL};
static const char *const validities[] = {"warn", "note", "off", NULL};
static const char *const acsolvers[] = {"auto", "klu", "mor", "mumps", NULL};   /* MS_ACSOLVER_* */
const ms_ptable ms_options[] = {
    OPT("numdgt", opt_numdgt, "", "significant digits of the CSV output, 1 to 17 (10)"),
    OPT("temp", opt_temp, "C", "temperature of the medium (20)"),
    OPT("tnom", opt_tnom, "C", "nominal temperature of R, C and L models (27)"),
    OPT("pressure", opt_pressure, "Pa", "static pressure of the medium (101325)"),
    OPT("rho", opt_rho, "kg/m^3", "density of the medium (dry air at temp and pressure)"),
    OPT("c", opt_c, "m/s", "speed of sound (of dry air at temp)"),
    {.name = "space", .id = -1, .type = MS_P_WORD, .unit = "", .pos = -1, .words = spaces,
     .help = "where spl() radiates: half space (a baffle) or full space"},
    {.name = "validity", .id = -1, .type = MS_P_WORD, .unit = "", .pos = -1, .words = validities,
     .help = "what to say where an acoustic element's model stops holding"},
    {.name = "acsolver", .id = -1, .type = MS_P_WORD, .unit = "", .pos = -1, .words = acsolvers,
     .help = "how the AC sweep solves: auto, klu (a sparse LU per point), mor (a reduced basis, every point certified) or mumps (a multifrontal LU or L D L^T per point)"},
    {.name = "vport", .id = -1, .type = MS_P_REAL, .unit = "m/s", .pos = -1, .flags = MS_PF_GE0,
     .help = "air speed in a YPORT above which a warning is given (17; 0: none)"},
    OPT("rshunt", opt_rshunt, "ohm", "a resistor from every node to ground (ngspice)"),
    OPT("cshunt", opt_cshunt, "F", "a capacitor from every node to ground (ngspice)"),
    OPT("rseries", opt_rseries, "ohm", "a resistor in series with every inductor (ngspice)"),
    OPT("scale", opt_scale, "", "factor on the l= and w= of R and C with a model (ngspice)"),
    {NULL},
};

/* ngspice's options that change nothing in a linear AC analysis: accepted
 * silently, as ngspice reads them (their values, if given, are still evaluated). */
static const char *const ngspice_ignored[] = {
    "reltol", "abstol", "vntol", "chgtol", "gmin", "gminsteps", "gshunt", "srcsteps", "itl1", "itl2", "itl3", "itl4",
    "itl5", "itl6", "method", "maxord", "trtol", "xmu", "pivrel", "pivtol", "noopiter", "noopac", "defad", "defas",
    "defl", "defw", "badmos3", "trytocompact", "interp", "autostop", "seed", "klu", "sparse", "noinit", "noacct",
    "acct", "nopage", "nomod", "list", "node", "opts", "keepopinfo", "savecurrents", "warn", "maxwarns", "ramptime",
    "bypass", NULL};

/* Other simulators' options: the simulator, and what the option is for.
 * gnucap takes a name from its shortest form up to the whole ("tr" to
 * "transits": "trans" is transits), and "no" before a switch. */
typedef struct foreign_opt { const char *min, *full, *sim, *what; } foreign_opt;
static const foreign_opt foreign[] = {
    {"out", "outwidth", "gnucap", "the output width"}, {"ydiv", "ydivisions", "gnucap", "plot divisions"},
    {"phase", "phase", "gnucap", "the unit of printed phases"}, {"order", "order", "gnucap", "the equation ordering"},
    {"mode", "mode", "gnucap", "the analog, digital or mixed mode"}, {"tr", "transits", "gnucap", "digital transitions"},
    {"dup", "dupcheck", "gnucap", "a check for duplicate elements"}, {"inc", "incmode", "gnucap", "incremental matrix updates"},
    {"lcb", "lcbypass", "gnucap", "a solver bypass"}, {"lub", "lubypass", "gnucap", "a solver bypass"},
    {"fbb", "fbbypass", "gnucap", "a solver bypass"}, {"tracel", "traceload", "gnucap", "a solver bypass"},
    {"bypasstol", "bypasstol", "gnucap", "a solver bypass"}, {"loadtol", "loadtol", "gnucap", "a solver bypass"},
    {"pred", "predictor", "gnucap", "the transient predictor"}, {"itermin", "itermin", "gnucap", "the iteration minimum"},
    {"vmax", "vmax", "gnucap", "a convergence limit"}, {"vmin", "vmin", "gnucap", "a convergence limit"},
    {"mrt", "mrt", "gnucap", "the minimum time step"}, {"dtmin", "dtmin", "gnucap", "the minimum time step"},
    {"dtr", "dtratio", "gnucap", "the time-step ratio"}, {"dampmax", "dampmax", "gnucap", "Newton damping"},
    {"dampmin", "dampmin", "gnucap", "Newton damping"}, {"damps", "dampstrategy", "gnucap", "Newton damping"},
    {"limpts", "limpts", "gnucap", "the points of a plot"}, {"limtim", "limtim", "gnucap", "a time limit"},
    {"cptime", "cptime", "gnucap", "a time limit"}, {"lvlcod", "lvlcod", "gnucap", "code generation"},
    {"lvltim", "lvltim", "gnucap and HSPICE", "the time-step control"},
    {"trsteporder", "trsteporder", "gnucap", "the time-step control"},
    {"trstepcoef1", "trstepcoef1", "gnucap", "the time-step control"},
    {"trstepcoef2", "trstepcoef2", "gnucap", "the time-step control"},
    {"trstepcoef3", "trstepcoef3", "gnucap", "the time-step control"},
    {"trstepgrow", "trstepgrow", "gnucap", "the time-step control"},
    {"trstephold", "trstephold", "gnucap", "the time-step control"},
    {"trstepshrink", "trstepshrink", "gnucap", "the time-step control"},
    {"trreject", "trreject", "gnucap", "the time-step control"}, {"floor", "floor", "gnucap", "the printed noise floor"},
    {"vfloor", "vfloor", "gnucap", "the printed voltage floor"}, {"roundofftol", "roundofftol", "gnucap", "round-off"},
    {"rstray", "rstray", "gnucap", "stray resistances of its own models"},
    {"cstray", "cstray", "gnucap", "stray capacitances of its own models"},
    {"harmonics", "harmonics", "gnucap", "Fourier harmonics"}, {"showall", "showall", "gnucap", "printing every probe"},
    {"quitconv", "quitconvfail", "gnucap", "stopping on non-convergence"}, {"edit", "edit", "gnucap", "the command-line editor"},
    {"recur", "recursion", "gnucap", "the depth of subcircuit recursion"}, {"clobber", "clobber", "gnucap", "overwriting files"},
    {"lang", "language", "gnucap", "its netlist language"}, {"insensitive", "insensitive", "gnucap", "the case of names"},
    {"units", "units", "gnucap", "its units"}, {"diode", "diodeflags", "gnucap", "its diode model"},
    {"mos", "mosflags", "gnucap", "its MOS models"}, {"short", "short", "gnucap", "the resistance of a short"},
    {"rndseed", "rndseed", "gnucap", "random numbers"}, {"foooo", "foooo", "gnucap", "a test switch"},
    {"page", "page", "gnucap", "the listing"}, {"mod", "mod", "gnucap", "the listing"},
    {"itl7", "itl7", "gnucap", "an iteration limit"}, {"itl8", "itl8", "gnucap", "an iteration limit"},
    {"nag", "nag", "gnucap", "its messages"}, {"trace", "trace", "gnucap", "its messages"}, {"log", "log", "gnucap", "its messages"},
    {"debug", "debug", "gnucap", "its messages"}, {"picky", "picky", "gnucap", "its messages"},
    {"plotwinsize", "plotwinsize", "LTspice", "the compression of its waveform file"},
    {"plotreltol", "plotreltol", "LTspice", "the compression of its waveform file"},
    {"plotvntol", "plotvntol", "LTspice", "the compression of its waveform file"},
    {"plotabstol", "plotabstol", "LTspice", "the compression of its waveform file"},
    {"measdgt", "measdgt", "LTspice and HSPICE", "the digits of measure results"},
    {"meascplxfmt", "meascplxfmt", "LTspice", "the format of complex measure results"},
    {"maxstep", "maxstep", "LTspice", "the time step"}, {"baudrate", "baudrate", "LTspice", "eye diagrams"},
    {"fastaccess", "fastaccess", "LTspice", "the layout of its waveform file"},
    {"flagloads", "flagloads", "LTspice", "marking current sources as loads"},
    {"ptrantau", "ptrantau", "LTspice", "pseudo-transient start"}, {"ptranmax", "ptranmax", "LTspice", "pseudo-transient start"},
    {"sstol", "sstol", "LTspice", "steady-state detection"}, {"topologycheck", "topologycheck", "LTspice", "its topology check"},
    {"nomarch", "nomarch", "LTspice", "marching waveforms"}, {"solver", "solver", "LTspice", "the choice of its matrix solver"},
    {"thev_induc", "thev_induc", "LTspice", "its inductor model in transients"},
    {"oldlimit", "oldlimit", "LTspice", "a convergence limit"}, {"sdlimit", "sdlimit", "LTspice", "a convergence limit"},
    {"startuptime", "startuptime", "LTspice", "start-up detection"},
    {"post", "post", "HSPICE", "its output files"}, {"probe", "probe", "HSPICE", "its output files"},
    {"ingold", "ingold", "HSPICE", "the number format of printed output"}, {"brief", "brief", "HSPICE", "the listing"},
    {"captab", "captab", "HSPICE", "node capacitance tables"}, {"measout", "measout", "HSPICE", "its measure file"},
    {"accurate", "accurate", "HSPICE", "its time-step accuracy"}, {"runlvl", "runlvl", "HSPICE", "its speed and accuracy level"},
    {"dccap", "dccap", "HSPICE", "capacitances in DC sweeps"}, {"dcstep", "dcstep", "HSPICE", "DC convergence aids"},
    {"co", "co", "HSPICE", "the output width"}, {"symb", "symb", "HSPICE", "its operating-point guess"},
    {"dcon", "dcon", "HSPICE", "DC convergence aids"}, {"converge", "converge", "HSPICE", "DC convergence aids"},
    {"statfl", "statfl", "HSPICE", "its status file"}, {"search", "search", "HSPICE", "its library search path"},
    {"absv", "absv", "HSPICE", "a convergence tolerance"}, {"relv", "relv", "HSPICE", "a convergence tolerance"},
    {"absi", "absi", "HSPICE", "a convergence tolerance"}, {"reli", "reli", "HSPICE", "a convergence tolerance"},
    {"delmax", "delmax", "HSPICE", "the time step"}, {"gmindc", "gmindc", "HSPICE", "DC convergence"},
    {"acout", "acout", "HSPICE", "the form of printed AC differences"}, {"nopiv", "nopiv", "HSPICE", "pivoting"},
    {"parhier", "parhier", "HSPICE", "the scope of parameters"}, {"sim_accuracy", "sim_accuracy", "HSPICE", "its accuracy level"},
    {"nowarn", "nowarn", "HSPICE and gnucap", "its warnings"},
};

static const foreign_opt *find_foreign(const char *key)
{
    for (int no = 0; no < 2; no++, key += 2) {   /* gnucap's "noname" switches a switch off */
        size_t n = strlen(key);
        for (size_t j = 0; j < sizeof foreign / sizeof foreign[0]; j++) {
            const foreign_opt *f = &foreign[j];
            if (no && strcmp(f->sim, "gnucap")) continue;
            size_t m = strlen(f->min);
            if (n >= m && !strncmp(key, f->min, m) && !strncmp(key, f->full, n) && n <= strlen(f->full)) return f;
        }
        if (strncmp(key, "no", 2) || !key[2]) break;
    }
    return NULL;
}

/* Xyce writes options by package: ".options timeint method=gear". */
static const char *const xyce_packages[] = {"device", "timeint", "nonlin", "nonlin-tran", "nonlin-hb", "linsol",
                                            "linsol-hb", "output", "restart", "hbint", "parser", "sensitivity", NULL};

static void read_options(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    if (c->nit >= 1 && nl_is_word(c->it[0]) && !nl_is_key(c, 0))
        for (int j = 0; xyce_packages[j]; j++)
            if (!strcasecmp(c->it[0]->text, xyce_packages[j])) {
                ms_warning(dg, &c->it[0]->loc, "'%s %s' is ignored: Xyce's options of its %s package, without effect on "
                           "the AC solution", c->dot, c->it[0]->text, xyce_packages[j]);
                return;
            }
    for (int i = 0; i < c->nit; i++) {
        const nl_item *it = c->it[i];
        if (it->k == NL_I_COMMA) continue;
        if (!nl_is_word(it)) { ms_error(dg, &it->loc, "expected an option name, found '%s'", nl_item_text(it)); continue; }
        const char *key = ms_strlower(dsn->arena, it->text);
        int has_val = i + 1 < c->nit && c->it[i + 1]->k == NL_I_EQ;
        if (has_val && i + 2 >= c->nit) { ms_error(dg, &c->it[i + 1]->loc, "missing value after '%s='", key); return; }
        const nl_item *w = has_val ? c->it[i + 2] : NULL;
        if (has_val) i += 2;
        /* gnucap's ".opt out 170": a number after a name is its value */
        double num;
        const char *trap;
        if (!has_val && i + 1 < c->nit && nl_is_word(c->it[i + 1]) && ms_parse_number(c->it[i + 1]->text, &num, &trap) == 1) {
            w = c->it[++i];
            has_val = 1;
        }
        const ms_ptable *opt = w ? ms_ptable_find(ms_options, key) : NULL;
        if (opt && opt->type == MS_P_WORD) {
            int m = nl_is_word(w) ? ms_ptable_word_index(opt, w->text) : -1;
            const char *near = nl_is_word(w) && m < 0 ? ms_ptable_word_near(opt, w->text) : NULL;
            char hint[64] = "";
            if (near) snprintf(hint, sizeof hint, ": did you mean '%s'?", near);
            if (m >= 0 && opt->words == spaces) dsn->fullspace = m;
            else if (m >= 0 && opt->words == acsolvers) dsn->acsolver = m;
            else if (m >= 0) dsn->validity = m;
            else {
                char list[128] = "";   /* 'a', 'b' or 'c' */
                for (int j = 0; opt->words[j]; j++) {
                    size_t l = strlen(list);
                    snprintf(list + l, sizeof list - l, "%s'%s'", !j ? "" : opt->words[j + 1] ? ", " : " or ",
                             opt->words[j]);
                }
                ms_error(dg, &w->loc, "%s must be %s, found '%s'%s", opt->name, list, nl_item_text(w), hint);
            }
            continue;
        }
        if (opt && opt->id < 0) {   /* vport */
            double v;
            const char *trap;
            if (w->k != NL_I_WORD || ms_si_text(dg, &w->loc, key, w->text, opt->unit) < 0) continue;
            if (ms_parse_number(w->text, &v, &trap) != 1 || ms_ptable_rule(opt, v) != MS_PR_OK)
                ms_error(dg, &w->loc, "vport must be a number, m/s, not negative (0: no warning), found '%s'",
                         nl_item_text(w));
            else dsn->vport = v;
            continue;
        }
        if (opt) { set(dsn, (ms_optvalue *)((char *)dsn + opt->id), key, opt->unit, c, i, dg); continue; }
        int known = 0;
        for (int j = 0; ngspice_ignored[j] && !known; j++) known = !strcmp(key, ngspice_ignored[j]);
        if (known) continue;
        const foreign_opt *f = find_foreign(key);
        if (f) {
            ms_warning(dg, &it->loc, "option '%s' is ignored: it is %s's, for %s, without effect on the AC solution", key,
                       f->sim, f->what);
            continue;
        }
        const ms_ptable *tab = ms_options;
        int mine = ms_ptable_find(tab, key) != NULL;
        const char *near = mine ? NULL : ms_ptable_nearest(&tab, 1, key);
        if (mine) ms_error(dg, &it->loc, "option '%s' needs a value: write %s=VALUE", key, key);
        else if (near) ms_error(dg, &it->loc, "unknown option '%s': did you mean '%s'?", key, near);
        else
            ms_warning(dg, &it->loc, "unknown option '%s' is ignored, as ngspice ignores the options it does not know", key);
    }
}

/* .temp T (also .temp = T): the electrical circuit's temperature (ngspice),
 * for R, C and L temperature coefficients; the medium's stays .options temp. */
static void read_temp(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    int i = c->nit >= 1 && c->it[0]->k == NL_I_EQ;   /* SPICE2's ".temp = 20" */
    if (c->nit - i != 1) {
        ms_error(dg, &c->loc, ".temp takes one temperature, in C");
        return;
    }
    if (dsn->opt_ctemp.v.e) {
        ms_error(dg, &c->loc, "more than one .temp");
        return;
    }
    set(dsn, &dsn->opt_ctemp, "temp", "C", c, i, dg);
}

const ms_dot ms_dot_temp = {".temp", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_temp};

const ms_dot ms_dot_options = {".options", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
const ms_dot ms_dot_option = {".option", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
const ms_dot ms_dot_opt = {".opt", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
