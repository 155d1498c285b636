#include "dots.h"
#include <strings.h>

static const ms_dot *const registry[] = {
    &ms_dot_options, &ms_dot_option, &ms_dot_opt, &ms_dot_model, &ms_dot_global,
    &ms_dot_ac, &ms_dot_print, &ms_dot_plot, &ms_dot_step, &ms_dot_doe, &ms_dot_optimize, &ms_dot_constraint, &ms_dot_meas, &ms_dot_measure, &ms_dot_target,
    &ms_dot_title, &ms_dot_save, &ms_dot_probe, &ms_dot_width, &ms_dot_nodeset, &ms_dot_ic, &ms_dot_temp,
    &ms_dot_op, &ms_dot_tran, &ms_dot_dc, &ms_dot_noise, &ms_dot_tf, &ms_dot_disto, &ms_dot_pz, &ms_dot_sens,
    &ms_dot_four, &ms_dot_control, &ms_dot_endc, &ms_dot_backanno, &ms_dot_protect, &ms_dot_unprotect, &ms_dot_list,
    &ms_dot_status, &ms_dot_fra, &ms_dot_sp, &ms_dot_net, &ms_dot_savebias, &ms_dot_loadbias, &ms_dot_wave,
    NULL,
};

static const ms_dot *lookup(const char *name)
{
    for (int i = 0; registry[i]; i++)
        if (!strcasecmp(registry[i]->name, name)) return registry[i];
    return NULL;
}

void ms_dots_read(const nl_deck *k, ms_design *dsn, int phase, ms_diag *dg, int (*active)(void *, const nl_card *),
                  void *ctx)
{
    if (phase == MS_DOT_BEFORE_ELEMENTS)   /* the names the top level's cards define, before anything reads them */
        for (int i = 0; i < k->dots.n; i++) {
            const nl_dotref *r = k->dots.v[i];
            const ms_dot *e = lookup(r->c->dot);
            if (e && e->define && r->in == &k->top && active(ctx, r->c)) e->define(dsn, r->c);
        }
    if (phase == MS_DOT_BEFORE_ELEMENTS)
        for (int i = 0; i < k->dots.n; i++) {
            const nl_dotref *r = k->dots.v[i];
            const ms_dot *e = lookup(r->c->dot);
            int top = r->in == &k->top;   /* the .if blocks of a subcircuit body are the instances' to decide */
            if (!e) ms_error(dg, &r->c->loc, "unknown dot command '%s'", r->c->dot);
            else if (!top && r->c->ifb && e->in_subckt != MS_DOT_PER_INSTANCE)
                ms_error(dg, &r->c->loc, "'%s' inside a .if block of a subcircuit is not supported", r->c->dot);
            else if (top && !active(ctx, r->c)) continue;
            else if (e->phase == MS_DOT_FIRST) { if (e->read) e->read(dsn, r->c, dg); }
            else if (!top && !e->in_subckt)
                ms_error(dg, &r->c->loc, "'%s' is not allowed inside .subckt", r->c->dot);
        }
    int maxorder = 0;
    for (int i = 0; registry[i]; i++)
        if (registry[i]->order > maxorder) maxorder = registry[i]->order;
    for (int order = 0; order <= maxorder; order++)
        for (int i = 0; i < k->dots.n; i++) {
            const nl_dotref *r = k->dots.v[i];
            const ms_dot *e = lookup(r->c->dot);
            if (e && e->phase == phase && e->order == order && e->read && (r->in == &k->top || e->in_subckt == 1) &&
                (r->in != &k->top || active(ctx, r->c)))
                e->read(dsn, r->c, dg);
        }
    for (int i = 0; registry[i]; i++) {
        const ms_dot *e = registry[i];
        int first = 1;   /* aliases share their finish: run it once */
        for (int j = 0; j < i; j++) first &= registry[j]->finish != e->finish;
        if (e->phase == phase && e->finish && first) e->finish(dsn, dg);
    }
}
