/* .options: numerics and the medium. numdgt, temp and pressure (from which
 * density, speed of sound and viscosity follow), rho and c (given instead),
 * space=half|full; ngspice options without effect in AC are accepted. The
 * values are expressions, evaluated per variant (core/design.c). */
#include <string.h>
#include <strings.h>
#include "dots.h"
#include "../util/sivalue.h"
#include "../util/units.h"

static void set(ms_design *dsn, ms_optvalue *o, const char *key, const char *unit, const nl_card *c, int i, ms_diag *d)
{
    const nl_item *it = c->it[i];
    if (it->k == NL_I_WORD && ms_si_text(d, &it->loc, key, it->text, unit) < 0) return;
    const ms_expr *e = nl_item_expr(it, dsn->arena, d);
    if (!e) return;
    o->v = (ms_pvalue){e, dsn->global, it->k == NL_I_WORD ? ms_strdup(dsn->arena, it->text) : NULL};
    o->loc = c->it[i]->loc;
}

static void read_options(ms_design *dsn, const nl_card *c, ms_diag *d)
{
    static const char *const ignored[] = {"reltol", "abstol", "vntol", "chgtol", "gmin", "itl1", "itl2",
                                          "itl4", "method", "trtol", "noacct", "acct", "nopage", "nomod", "list",
                                          "node", "opts", "keepopinfo", "savecurrents", NULL};
    for (int i = 0; i < c->nit; i++) {
        const nl_item *it = c->it[i];
        if (!nl_is_word(it)) { ms_error(d, &it->loc, "expected an option name, found '%s'", nl_item_text(it)); continue; }
        const char *key = ms_strlower(dsn->arena, it->text);
        int has_val = i + 1 < c->nit && c->it[i + 1]->k == NL_I_EQ;
        if (!strcmp(key, "space") && has_val && i + 2 < c->nit) {
            const nl_item *w = c->it[i + 2];
            if (nl_is_word(w) && !strcasecmp(w->text, "full")) dsn->fullspace = 1;
            else if (nl_is_word(w) && !strcasecmp(w->text, "half")) dsn->fullspace = 0;
            else ms_error(d, &w->loc, "space must be 'half' or 'full', found '%s'", nl_item_text(w));
            i += 2;
            continue;
        }
        if (!strcmp(key, "validity") && has_val && i + 2 < c->nit) {
            const nl_item *w = c->it[i + 2];
            static const char *const modes[] = {"warn", "note", "off"};
            int m = -1;
            for (int j = 0; j < 3; j++)
                if (nl_is_word(w) && !strcasecmp(w->text, modes[j])) m = j;
            if (m < 0) ms_error(d, &w->loc, "validity must be 'warn', 'note' or 'off', found '%s'", nl_item_text(w));
            else dsn->validity = m;
            i += 2;
            continue;
        }
        if (!strcmp(key, "vport") && has_val && i + 2 < c->nit) {
            const nl_item *w = c->it[i + 2];
            double v;
            const char *trap;
            if (w->k != NL_I_WORD || ms_si_text(d, &w->loc, key, w->text, "m/s") < 0) { i += 2; continue; }
            if (ms_parse_number(w->text, &v, &trap) != 1 || !(v >= 0))
                ms_error(d, &w->loc, "vport must be a number, m/s, not negative (0: no warning), found '%s'",
                         nl_item_text(w));
            else dsn->vport = v;
            i += 2;
            continue;
        }
        if (has_val && i + 2 >= c->nit) { ms_error(d, &c->it[i + 1]->loc, "missing value after '%s='", key); return; }
        ms_optvalue *o = NULL;
        const char *unit = "";
        if (has_val) {
            if (!strcmp(key, "numdgt")) o = &dsn->opt_numdgt;
            else if (!strcmp(key, "temp")) o = &dsn->opt_temp, unit = "C";
            else if (!strcmp(key, "tnom")) o = &dsn->opt_tnom, unit = "C";
            else if (!strcmp(key, "pressure")) o = &dsn->opt_pressure, unit = "Pa";
            else if (!strcmp(key, "rho")) o = &dsn->opt_rho, unit = "kg/m^3";
            else if (!strcmp(key, "c")) o = &dsn->opt_c, unit = "m/s";
        }
        if (o) set(dsn, o, key, unit, c, i + 2, d);
        else {
            int known = 0;   /* ngspice options without effect in AC are accepted */
            for (int j = 0; ignored[j]; j++)
                if (!strcmp(key, ignored[j])) known = 1;
            /* HSPICE and Xyce options about output and run control: no effect on the
             * AC solution, ignored with a warning (options that would change it stay errors) */
            static const char *const foreign[] = {"post", "probe", "ingold", "brief", "captab", "measout", "measdgt",
                                                  "accurate", "runlvl", "dccap", "co", "symb", "dcon", "converge",
                                                  "autostop", "statfl", NULL};
            int other = 0;
            for (int j = 0; !known && foreign[j]; j++)
                if (!strcmp(key, foreign[j])) other = 1;
            if (other) ms_warning(d, &it->loc, "option '%s' is ignored: it controls another simulator's output or run, "
                                  "not the AC solution", key);
            else if (!known) ms_error(d, &it->loc, "unknown option '%s'", key);
        }
        if (has_val) i += 2;
    }
}

/* .temp T: the electrical circuit's temperature (ngspice), for R, C and L
 * temperature coefficients; the medium's stays .options temp. */
static void read_temp(ms_design *dsn, const nl_card *c, ms_diag *d)
{
    if (c->nit != 1) {
        ms_error(d, &c->loc, ".temp takes one temperature, in C");
        return;
    }
    if (dsn->opt_ctemp.v.e) {
        ms_error(d, &c->loc, "more than one .temp");
        return;
    }
    set(dsn, &dsn->opt_ctemp, "temp", "C", c, 0, d);
}

const ms_dot ms_dot_temp = {".temp", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_temp};

const ms_dot ms_dot_options = {".options", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
const ms_dot ms_dot_option = {".option", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
const ms_dot ms_dot_opt = {".opt", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_options};
