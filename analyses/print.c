/* .print ac q(args) ... | gd(q(args)): the printed columns, bound to the
 * design's nodes and elements (core/quantity.c). */
#include <string.h>
#include <strings.h>
#include "../core/quantity.h"
#include "dots.h"
#include "print.h"

int ms_read_quantity_args(const nl_card *c, int i, const nl_item *f, const char **args, ms_loc *argloc, int *na,
                          ms_arena *A, ms_diag *d)
{
    *na = 0;
    while (i < c->nit && c->it[i]->k != NL_I_RPAREN) {
        const nl_item *a = c->it[i];
        if (a->k == NL_I_COMMA) { i++; continue; }
        if (!nl_is_word(a)) {
            ms_error(d, &a->loc, "unexpected '%s' in '%s(...)'", nl_item_text(a), f->text);
            return -1;
        }
        argloc[*na] = a->loc;
        if (i + 2 < c->nit && c->it[i + 1]->k == NL_I_EQ && nl_is_word(c->it[i + 2])) {
            args[(*na)++] = ms_sprintf(A, "%s=%s", ms_strlower(A, a->text), c->it[i + 2]->text);
            i += 3;
            continue;
        }
        args[(*na)++] = ms_strlower(A, a->text);
        i++;
    }
    if (i >= c->nit) { ms_error(d, &f->loc, "missing ')' after '%s('", f->text); return -1; }
    return i + 1;
}

ms_print *ms_read_quantity(ms_design *dsn, const nl_card *c, int *pi, ms_diag *d)
{
    int i = *pi;
    const nl_item *f = c->it[i];
    if (!nl_is_word(f) || i + 1 >= c->nit || c->it[i + 1]->k != NL_I_LPAREN) {
        ms_error(d, &f->loc, "expected an output quantity such as v(node), found '%s'", nl_item_text(f));
        *pi = -1;
        return NULL;
    }
    ms_arena *A = dsn->arena;
    const char **args = ms_alloc(A, (size_t)c->nit * sizeof *args);   /* room for every item */
    ms_loc *argloc = ms_alloc(A, (size_t)c->nit * sizeof *argloc);
    int na;
    const char *name = ms_strlower(A, f->text);
    if (!strcmp(name, "gd")) {
        const nl_item *g = i + 2 < c->nit ? c->it[i + 2] : f;
        if (i + 3 >= c->nit || !nl_is_word(g) || c->it[i + 3]->k != NL_I_LPAREN) {
            ms_error(d, &f->loc, "gd() takes a quantity, as in gd(v(out))");
            *pi = -1;
            return NULL;
        }
        i = ms_read_quantity_args(c, i + 4, g, args, argloc, &na, A, d);
        if (i < 0) { *pi = -1; return NULL; }
        if (i >= c->nit || c->it[i]->k != NL_I_RPAREN) {
            ms_error(d, &f->loc, "missing ')' after 'gd('");
            *pi = -1;
            return NULL;
        }
        *pi = i + 1;
        return ms_print_bind_gd(dsn, ms_strlower(A, g->text), args, argloc, na, &f->loc, d);
    }
    i = ms_read_quantity_args(c, i + 2, f, args, argloc, &na, A, d);
    *pi = i;
    if (i < 0) return NULL;
    return ms_print_bind(dsn, name, args, argloc, na, &f->loc, d);
}

/* .print [ac] q(args) [,] q(args) ...; .plot the same (a table here too).
 * Without an analysis type the quantities are AC's (ngspice prints them
 * for the analysis run); a line for another analysis is ignored. */
static void read_print(ms_design *dsn, const nl_card *c, ms_diag *d)
{
    static const char *const other[] = {"tran", "dc", "op", "noise", "disto", "tf", "pz", "sens", NULL};
    int i = 0;
    if (c->nit >= 1 && nl_is_word(c->it[0]) && !(i + 1 < c->nit && c->it[1]->k == NL_I_LPAREN)) {
        for (int k = 0; other[k]; k++)
            if (!strcasecmp(c->it[0]->text, other[k])) {
                ms_warning(d, &c->it[0]->loc, "'%s %s' is ignored: msspice runs AC analysis only", c->dot, c->it[0]->text);
                return;
            }
        if (!strcasecmp(c->it[0]->text, "ac")) i = 1;
    }
    if (i >= c->nit) { ms_error(d, &c->loc, "'%s' needs at least one output quantity, as v(out)", c->dot); return; }
    while (i < c->nit) {
        if (c->it[i]->k == NL_I_COMMA) { i++; continue; }   /* ngspice accepts commas between items */
        ms_print *p = ms_read_quantity(dsn, c, &i, d);
        if (i < 0) return;
        if (p) ms_print_add(dsn, p, 1);
    }
}

const ms_dot ms_dot_print = {".print", MS_DOT_AFTER_ELEMENTS, 1, 0, read_print};
const ms_dot ms_dot_plot = {".plot", MS_DOT_AFTER_ELEMENTS, 1, 0, read_print};
