/* .ac dec|oct|lin N fstart fstop | .ac list f1 f2 ...: the sweep. Its
 * values are expressions (a stepped parameter may set them); each variant
 * turns them into frequencies with ngspice's point counts (core/sweep.c).
 * ngspice runs every .ac line of a deck in turn: here each is a variant,
 * numbered from 1 in deck order by a parameter no netlist can name, and
 * the variants' key column "ac" (analyses/step.c) tells their rows apart. */
#include <string.h>
#include "dots.h"

static void read_ac(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    ms_sweepspec *sw = &dsn->sweep;
    if (sw->given) {
        sw = ms_alloc(A, sizeof *sw);
        if (dsn->acslot < 0) dsn->acslot = ms_scope_param(dsn->global, "<ac>", ms_expr_num(A, 1, c->loc), dsn->global, c->loc);
    }
    sw->loc = c->loc;
    if (c->nit < 1 || !nl_is_word(c->it[0])) { ms_error(dg, &c->loc, ".ac needs dec, oct, lin or list"); return; }
    const char *kind = ms_strlower(A, c->it[0]->text);
    int nv = c->nit - 1;
    const ms_expr **v = ms_alloc(A, (size_t)(nv > 0 ? nv : 1) * sizeof *v);
    ms_loc *vloc = ms_alloc(A, (size_t)(nv > 0 ? nv : 1) * sizeof *vloc);
    for (int i = 0; i < nv; i++) {
        v[i] = nl_item_expr(c->it[i + 1], A, dg);
        vloc[i] = c->it[i + 1]->loc;
        if (!v[i]) return;
    }
    if (!strcmp(kind, "list")) {
        if (nv < 1) { ms_error(dg, &c->loc, ".ac list needs at least one frequency"); return; }
        sw->kind = MS_SW_LIST;
    } else {
        if (!strcmp(kind, "lin")) sw->kind = MS_SW_LIN;
        else if (!strcmp(kind, "dec")) sw->kind = MS_SW_DEC;
        else if (!strcmp(kind, "oct")) sw->kind = MS_SW_OCT;
        else {
            ms_error(dg, &c->it[0]->loc, "unknown sweep '%s': expected dec, oct, lin or list", kind);
            return;
        }
        if (nv != 3) { ms_error(dg, &c->loc, ".ac %s needs a point count, a start and a stop frequency", kind); return; }
    }
    sw->nv = nv;
    sw->v = v;
    sw->vloc = vloc;
    sw->scope = dsn->global;
    sw->given = 1;
    if (sw == &dsn->sweep) return;
    ms_vec_push(A, &dsn->more_sweeps, sw);
    if (dsn->more_sweeps.n == 1)
        ms_warning(dg, &c->loc, "a second .ac analysis: ngspice runs each .ac in turn, and msspice writes them as one table "
                   "whose first column, ac, numbers them in deck order (the .ac at line %d is 1)", dsn->sweep.loc.line);
}

/* A study's variants are its own: several .ac lines go with .step only. */
static void finish_ac(ms_design *dsn, ms_diag *dg)
{
    /* a second .ac that was itself in error set acslot but was not kept */
    if (dsn->acslot < 0 || dsn->more_sweeps.n == 0 || (!dsn->doe && !dsn->opt)) return;
    const ms_sweepspec *sw = dsn->more_sweeps.v[0];
    ms_error(dg, &sw->loc, "several .ac analyses and %s do not go together: write one .ac", dsn->doe ? ".doe" : ".optimize");
}

const ms_dot ms_dot_ac = {".ac", MS_DOT_AFTER_ELEMENTS, 0, 0, read_ac, finish_ac};
