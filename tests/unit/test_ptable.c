/* The parameter table's validator and did-you-mean (util/ptable.h): each
 * rule on values either side of its bound, the words of a keyword with the
 * reported message, the nearest name over two tables (patterns left out),
 * and the tables the program keeps: every name in each one once, lower
 * case, a unit on every number. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../util/ptable.h"
#include "../../analyses/dots.h"
#include "../../analyses/meas.h"
#include "../../core/quantity.h"
#include "../../elements/body.h"
#include "../../elements/registry.h"
#include "../../fea/model.h"
#include "unit.h"

static const char *const colours[] = {"red", "green", "blue", NULL};
static const ms_ptable tab[] = {
    {.name = "gain", .type = MS_P_REAL, .unit = "", .flags = MS_PF_GT0 | MS_PF_FINITE},
    {.name = "level", .type = MS_P_REAL, .unit = "dB", .flags = MS_PF_GE0},
    {.name = "ratio", .type = MS_P_REAL, .unit = "", .flags = MS_PF_NZ},
    {.name = "order", .type = MS_P_INT, .unit = "", .flags = MS_PF_ABOVE | MS_PF_FINITE, .above = 1},
    {.name = "colour", .type = MS_P_WORD, .unit = "", .words = colours},
    {.name = "tK", .type = MS_P_REAL, .unit = "m", .flags = MS_PF_PATTERN},
    {NULL},
};
static const ms_ptable tab2[] = {{.name = "threshold", .type = MS_P_REAL, .unit = "V"}, {NULL}};

/* What a word's report prints, into buf. */
static int word_report(const char *text, char *buf, size_t n)
{
    ms_diag d;
    ms_diag_init(&d);
    FILE *f = tmpfile();
    d.out = f;
    int i = ms_ptable_word(&d, NULL, ms_ptable_find(tab, "colour"), text, NULL);
    rewind(f);
    size_t k = fread(buf, 1, n - 1, f);
    buf[k] = 0;
    fclose(f);
    ms_diag_free(&d);
    return i;
}

/* Names once each, lower case (command options as written), numbers with a unit string. */
static int sound(const ms_ptable *t, char *why, size_t n, const char *what)
{
    for (const ms_ptable *p = t; p->name; p++) {
        if (ms_ptable_find(t, p->name) != p) { snprintf(why, n, "%s: '%s' twice", what, p->name); return 0; }
        for (const char *c = p->name; *c; c++)
            if (*c >= 'A' && *c <= 'Z' && !(p->flags & MS_PF_PATTERN)) {
                snprintf(why, n, "%s: '%s' not lower case", what, p->name);
                return 0;
            }
        if ((p->type == MS_P_REAL || p->type == MS_P_INT) && !p->unit) { snprintf(why, n, "%s: '%s' no unit", what, p->name); return 0; }
        if (!p->help || !*p->help) { snprintf(why, n, "%s: '%s' no help", what, p->name); return 0; }
        if (p->lo > p->hi) { snprintf(why, n, "%s: '%s' range %g > %g", what, p->name, p->lo, p->hi); return 0; }
        /* every allowed word found, and the list ended (the sanitized build reads past an unended one) */
        for (int w = 0; p->words && p->words[w]; w++)
            if (ms_ptable_word_index(p, p->words[w]) != w) { snprintf(why, n, "%s: '%s' word %d", what, p->name, w); return 0; }
        if (p->words && ms_ptable_word_index(p, "no such word") != -1) { snprintf(why, n, "%s: '%s' words", what, p->name); return 0; }
    }
    return 1;
}

int main(void)
{
    const ms_ptable *g = ms_ptable_find(tab, "gain"), *l = ms_ptable_find(tab, "level"), *r = ms_ptable_find(tab, "ratio"),
                    *o = ms_ptable_find(tab, "order");
    CHECK("ptable.find", g == &tab[0] && !ms_ptable_find(tab, "Gain") && !ms_ptable_find(tab, "gai"), "find");
    CHECK("ptable.gt0", ms_ptable_rule(g, 1e-300) == MS_PR_OK && ms_ptable_rule(g, 0) == MS_PR_GT0 &&
          ms_ptable_rule(g, -1) == MS_PR_GT0 && ms_ptable_rule(g, NAN) == MS_PR_GT0 && ms_ptable_rule(g, INFINITY) == MS_PR_GT0,
          "gt0");
    CHECK("ptable.ge0", ms_ptable_rule(l, 0) == MS_PR_OK && ms_ptable_rule(l, -1e-300) == MS_PR_GE0 &&
          ms_ptable_rule(l, INFINITY) == MS_PR_OK, "ge0 (not FINITE: infinity passes)");
    CHECK("ptable.nz", ms_ptable_rule(r, -2) == MS_PR_OK && ms_ptable_rule(r, 0) == MS_PR_NZ, "nz");
    CHECK("ptable.above_int", ms_ptable_rule(o, 2) == MS_PR_OK && ms_ptable_rule(o, 1) == MS_PR_ABOVE &&
          ms_ptable_rule(o, 2.5) == MS_PR_INT && ms_ptable_rule(o, 2e6) == MS_PR_INT && ms_ptable_rule(o, INFINITY) == MS_PR_ABOVE,
          "above/int");
    char buf[512];
    CHECK("ptable.rule_text", !strcmp(ms_ptable_rule_text(o, MS_PR_ABOVE, buf, sizeof buf), "larger than 1") &&
          !strcmp(ms_ptable_rule_text(l, MS_PR_GE0, buf, sizeof buf), "0 or more"), "'%s'", buf);
    const ms_ptable *c = ms_ptable_find(tab, "colour");
    CHECK("ptable.word_index", ms_ptable_word_index(c, "GREEN") == 1 && ms_ptable_word_index(c, "gren") == -1, "index");
    int i = word_report("gren", buf, sizeof buf);
    CHECK("ptable.word_near", i == -1 && !strcmp(buf, "msspice: error: unknown colour 'gren' (red, green, blue): did you mean 'green'?\n"),
          "%d '%s'", i, buf);
    i = word_report("purple", buf, sizeof buf);
    CHECK("ptable.word_far", i == -1 && !strcmp(buf, "msspice: error: unknown colour 'purple' (red, green, blue)\n"), "%d '%s'", i, buf);
    const ms_ptable *both[] = {tab, tab2};
    const char *n1 = ms_ptable_nearest(both, 2, "treshold"), *n2 = ms_ptable_nearest(both, 2, "t1"),
               *n3 = ms_ptable_nearest(both, 2, "gain"), *n4 = ms_ptable_nearest(both, 2, "levle");
    CHECK("ptable.nearest", n1 && !strcmp(n1, "threshold") && !n2 && !n3 && n4 && !strcmp(n4, "level"),
          "%s %s %s %s", n1 ? n1 : "-", n2 ? n2 : "-", n3 ? n3 : "-", n4 ? n4 : "-");
    CHECK("ptable.hint", !strcmp(ms_ptable_hint(both, 2, "ratoi", buf, sizeof buf), ": did you mean 'ratio'?") &&
          !*ms_ptable_hint(both, 2, "xyzzy", buf, sizeof buf), "'%s'", buf);
    ms_ptable_list(tab, buf, sizeof buf);
    CHECK("ptable.list", !strcmp(buf, "gain, level, ratio, order, colour, tK"), "'%s'", buf);

    /* the program's own tables */
    char why[256] = "";
    int ok = sound(ms_options, why, sizeof why, ".options") && sound(ms_listen_args, why, sizeof why, "spl()") &&
             sound(ms_meas_args, why, sizeof why, ".meas") && sound(el_enclosure_keys, why, sizeof why, "enclosure");
    const ms_ptable *model;
    ms_ptable mat[64];
    int nm = fea_model_keys(&model, mat, 64);
    ok = ok && sound(model, why, sizeof why, "shell63") && sound(mat, why, sizeof why, "shell63 material");
    for (int k = 0; ok && el_types[k]; k++) ok = sound(el_types[k]->params, why, sizeof why, el_types[k]->prefix);
    CHECK("ptable.program_tables", ok && nm > 10, "%s (%d material keys)", why, nm);
    return unit_failures ? 1 : 0;
}
