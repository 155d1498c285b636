/* The dot commands this folder reads, each one entry {name, phase, read}
 * of the registry that elab/dots.c lists: every dot command but the
 * structural ones (.param .func .subckt .ends .include .lib .endl .end), so
 * that a new analysis or output is one file and one registry line. */
#ifndef MS_ANALYSES_DOTS_H
#define MS_ANALYSES_DOTS_H
#include "../core/design.h"
#include "../parser/deck.h"
#include "../util/ptable.h"

/* When a card is read: first of all (the unsupported ones report there),
 * before the elements are expanded (.options, .model), or after (what
 * refers to nodes and elements). */
enum { MS_DOT_FIRST, MS_DOT_BEFORE_ELEMENTS, MS_DOT_AFTER_ELEMENTS };

typedef struct ms_dot {
    const char *name;            /* ".ac"; aliases are entries of their own */
    int phase;                   /* MS_DOT_* */
    int order;                   /* within a phase: lower first, then as written */
    int in_subckt;               /* allowed inside .subckt (MS_DOT_PER_INSTANCE: and read there by elaboration) */
    /* Reads one card into the design; errors through d. */
    void (*read)(ms_design *dsn, const nl_card *c, ms_diag *dg);
    /* After every card of the phase is read (once, also for aliases): checks
     * across the cards. */
    void (*finish)(ms_design *dsn, ms_diag *dg);
    /* Before anything reads the parameters (right after the top level's
     * .param lines, wherever the card stands): the names the card defines
     * (NULL: none). Quiet: read reports the card's errors. */
    void (*define)(ms_design *dsn, const nl_card *c);
} ms_dot;

extern const ms_dot ms_dot_options, ms_dot_option, ms_dot_opt, ms_dot_temp;   /* options.c */
/* msspice's own .options (options.c): the table msspice elements prints. */
extern const ms_ptable ms_options[];
extern const ms_dot ms_dot_model;                                   /* model.c */
enum { MS_DOT_PER_INSTANCE = 2 };
/* A .model card into the design, its values in scope, its name prefixed
 * ("x1." inside instance x1; "" at top level). NULL after an error. */
ms_modelcard *ms_model_read(ms_design *dsn, const nl_card *c, const ms_scope *scope, const char *prefix, ms_diag *dg);
extern const ms_dot ms_dot_ac;                                      /* ac.c */
extern const ms_dot ms_dot_print, ms_dot_plot;                      /* print.c */
extern const ms_dot ms_dot_step;                                    /* step.c */
extern const ms_dot ms_dot_doe;                                     /* doe.c */
extern const ms_dot ms_dot_optimize, ms_dot_constraint;             /* optimize.c */
extern const ms_dot ms_dot_meas, ms_dot_measure;                    /* meas.c */
extern const ms_dot ms_dot_target;                                  /* target.c */
extern const ms_dot ms_dot_global;                                  /* global.c */
/* other.c: accepted without effect in AC, and analyses msspice does not run */
extern const ms_dot ms_dot_title, ms_dot_save, ms_dot_probe, ms_dot_width, ms_dot_nodeset, ms_dot_ic, ms_dot_backanno,
    ms_dot_protect, ms_dot_unprotect, ms_dot_list, ms_dot_status;
extern const ms_dot ms_dot_op, ms_dot_tran, ms_dot_dc, ms_dot_noise, ms_dot_tf, ms_dot_disto, ms_dot_pz,
    ms_dot_sens, ms_dot_four, ms_dot_fra, ms_dot_sp, ms_dot_net, ms_dot_savebias, ms_dot_loadbias, ms_dot_wave,
    ms_dot_control, ms_dot_endc;

#endif
