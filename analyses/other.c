/* Dot commands with no meaning in AC analysis: accepted and ignored as
 * ngspice's AC would (.title .save .probe .width .nodeset .ic; LTspice's
 * .backanno, HSPICE's .protect/.unprotect, gnucap's .list/.status); the
 * other analyses of a deck written for ngspice (.op .tran .dc .noise ...)
 * ignored with a warning each, since msspice runs the deck's .ac; a
 * .control block (ngspice's script, skipped by the scanner up to .endc)
 * likewise. */
#include "dots.h"
#include <strings.h>

static void control(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    (void)dsn;
    ms_warning(dg, &c->loc, "the '.control' block is ignored: msspice runs the deck's .ac analysis, not ngspice's scripts");
}

static void endc(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    (void)dsn;
    ms_error(dg, &c->loc, "'.endc' without '.control'");
}

static void other_analysis(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    (void)dsn;
    ms_warning(dg, &c->loc, "'%s' is ignored: msspice runs the deck's .ac analysis only", c->dot);
}

/* Other simulators' commands that ngspice 39 rejects ("unimplemented control card") */
static void foreign(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    (void)dsn;
    const char *who = !strcasecmp(c->dot, ".backanno") ? "LTspice's"
                      : (!strcasecmp(c->dot, ".list") || !strcasecmp(c->dot, ".status")) ? "gnucap's" : "HSPICE's";
    ms_note(dg, &c->loc, "'%s' is %s, without effect on the AC solution (ngspice 39 rejects it): msspice ignores it",
            c->dot, who);
}

#define IGNORED(v, n) const ms_dot v = {n, MS_DOT_AFTER_ELEMENTS, 0, 1, NULL}
#define FOREIGN(v, n) const ms_dot v = {n, MS_DOT_AFTER_ELEMENTS, 0, 1, foreign}
IGNORED(ms_dot_title, ".title");
IGNORED(ms_dot_save, ".save");
IGNORED(ms_dot_probe, ".probe");
IGNORED(ms_dot_width, ".width");
IGNORED(ms_dot_nodeset, ".nodeset");
IGNORED(ms_dot_ic, ".ic");
FOREIGN(ms_dot_backanno, ".backanno");
FOREIGN(ms_dot_protect, ".protect");
FOREIGN(ms_dot_unprotect, ".unprotect");
FOREIGN(ms_dot_list, ".list");
FOREIGN(ms_dot_status, ".status");
#define OTHER(v, n) const ms_dot v = {n, MS_DOT_FIRST, 0, 1, other_analysis}
OTHER(ms_dot_op, ".op");
OTHER(ms_dot_tran, ".tran");
OTHER(ms_dot_dc, ".dc");
OTHER(ms_dot_noise, ".noise");
OTHER(ms_dot_tf, ".tf");
OTHER(ms_dot_disto, ".disto");
OTHER(ms_dot_pz, ".pz");
OTHER(ms_dot_sens, ".sens");
OTHER(ms_dot_four, ".four");
OTHER(ms_dot_fra, ".fra");          /* LTspice's frequency response of a switching circuit */
OTHER(ms_dot_sp, ".sp");            /* ngspice's S-parameter analysis */
OTHER(ms_dot_net, ".net");          /* LTspice's two-port parameters of the .ac */
OTHER(ms_dot_savebias, ".savebias"); /* LTspice's operating-point files */
OTHER(ms_dot_loadbias, ".loadbias");
OTHER(ms_dot_wave, ".wave");        /* LTspice's .wav file of a .tran */
const ms_dot ms_dot_control = {".control", MS_DOT_FIRST, 0, 1, control};
const ms_dot ms_dot_endc = {".endc", MS_DOT_FIRST, 0, 1, endc};
