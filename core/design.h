/* The elaborated design and its evaluation.
 *
 * A design (ms_design) is what elaboration makes of a deck: nodes, elements
 * bound to their types, output requests, .model cards, the sweep, and every
 * value kept as an expression with its scope. It does not change once made.
 * An evaluation (ms_design_eval) with a set of parameter overrides gives one
 * variant (ms_values): the parameters' values, the medium, the sweep, the
 * model cards and the element values of that variant. A design is evaluated
 * as many times as there are variants, side by side if wanted. */
#ifndef MS_DESIGN_H
#define MS_DESIGN_H
#include <stdint.h>
#include "../util/arena.h"
#include "../util/expr.h"
#include "../util/strmap.h"
#include "el.h"
#include "sweep.h"

/* A value as the design keeps it: an expression and the scope it is
 * evaluated in (its location is the expression's). */
/* A value: its expression, the scope it reads, and the text as written
 * (NULL for an expression), for messages that quote it. */
typedef struct ms_pvalue {
    const ms_expr *e;
    const ms_scope *s;
    const char *text;            /* the number as written (on the card, or in the .param it names) */
    const char *via;             /* that .param's name, when the value is {name} (NULL: on the card) */
} ms_pvalue;

/* An element of the design: the template every variant copies, its values
 * as expressions, and its references as element or model indices. */
typedef struct ms_delem {
    ms_elem e;                   /* p, ref, med, priv, br, slot unset */
    /* of the parameters given only (e.given), in the order of their ids
     * (ms_param_rank), as e.locs and e.svals: a deck's elements set few of
     * their type's parameters, so none is kept for the others */
    int nset;
    ms_pvalue *pv;               /* MS_P_REAL values */
    int *ref;                    /* MS_P_ELEM: element, MS_P_MODEL: model index (-1: not resolved) */
} ms_delem;

/* An element's parameters as a card binds them, by parameter id (its
 * type's ms_type_nparams of each): what ms_design_add_elem keeps. */
typedef struct ms_pset {
    const ms_pvalue *pv;
    const unsigned char *given;
    const ms_loc *ploc;
    const char *const *sval;
} ms_pset;

/* A .model card: its keys as written and each value as an expression (or a word). */
typedef struct ms_modelcard {
    const char *name;            /* lower case */
    const ms_model_type *type;
    ms_loc loc;
    int n;
    ms_kv *kv;                   /* key, text, locations; num and isnum are per variant */
    ms_pvalue *pv;               /* e NULL for a word */
} ms_modelcard;

/* An option whose value is an expression (e NULL if not given). */
typedef struct ms_optvalue { ms_pvalue v; ms_loc loc; } ms_optvalue;

/* The order in which an evaluation visits scopes and elements: the order of
 * the expansion, so that errors come out as the netlist reads. */
typedef struct ms_evalstep { int scope; int elem; } ms_evalstep;   /* one of the two is -1 */

typedef struct ms_design {
    ms_arena *arena;             /* owns everything below (and nothing of the deck) */
    const char *title;
    const ms_srcfile *topfile;
    uint64_t digest;             /* the deck's */
    /* parameters */
    ms_params *params;
    ms_scope *global;
    ms_vec scopes;               /* ms_scope *: global first, then instance scopes */
    ms_vec order;                /* ms_evalstep * */
    /* nodes */
    int nnodes;                  /* including ground (node 0) */
    ms_vec nodes;                /* const char * names; [0] = "0" */
    ms_vec nodelocs;             /* ms_loc * of first use */
    ms_strmap nodemap;
    /* elements */
    ms_vec elems;                /* ms_delem * */
    /* the elements on each node (ms_design_node_elems): node n's are
     * node_elem[node_first[n] .. node_first[n + 1]) */
    int *node_first, *node_elem;
    ms_strmap elemmap;
    ms_strmap failed;            /* elements whose cards had errors: references to them stay silent */
    ms_strmap globals;           /* .global node names (lower case) */
    /* .options */
    ms_optvalue opt_temp, opt_pressure, opt_rho, opt_c, opt_numdgt;
    ms_optvalue opt_ctemp, opt_tnom;  /* .temp, .options tnom: of the electrical circuit */
    /* ngspice's: a resistor and a capacitor from every node to ground, a
     * resistance in series with every inductor, the scale of l= and w= */
    ms_optvalue opt_rshunt, opt_cshunt, opt_rseries, opt_scale;
    int fullspace;
    int validity;                /* .options validity=warn (0), note (1), off (2) */
    int acsolver;                /* .options acsolver: MS_ACSOLVER_* */
    /* .ac: the first line's sweep, and those of the lines after it (ngspice
     * runs each in turn: they are variants, numbered by the parameter
     * acslot, which no netlist can name; -1 with one .ac) */
    ms_sweepspec sweep;
    ms_vec more_sweeps;          /* ms_sweepspec * */
    int acslot;
    /* output requests: .print columns first, then quantities that only
     * measures use (not printed) */
    ms_vec prints;               /* ms_print * */
    ms_vec portwatch;            /* ms_print *: u() of every YPORT, for the air-speed warning */
    double vport;                /* .options vport: that warning's level, m/s peak (0: none) */
    int nprint;                  /* of them printed */
    int ngd;                     /* of them group delays (the solve then finds dx/domega) */
    int nlisten;                 /* quantities whose r=, angle= or phi= are expressions (ms_values.listen) */
    /* .model cards */
    ms_vec models;               /* ms_modelcard *, added by ms_design_add_model */
    ms_strmap modelmap;          /* name -> index of its first card */
    /* what analyses add (analyses/step.c, analyses/meas.c) */
    struct ms_stepplan *steps;
    struct ms_doeplan *doe;      /* .doe (analyses/doe.c) */
    struct ms_optplan *opt;      /* .optimize (analyses/optimize.c) */
    struct ms_measset *meas;
    struct ms_targetset *targets; /* .target (analyses/target.c) */
    /* .if conditions as elaboration decided them: a variant must decide the same */
    ms_vec ifconds;              /* ms_ifcond * */
} ms_design;

/* .options acsolver=auto|klu|mor: how the AC sweep solves (core/mor.h) */
enum { MS_ACSOLVER_AUTO, MS_ACSOLVER_KLU, MS_ACSOLVER_MOR, MS_ACSOLVER_MUMPS };

typedef struct ms_ifcond { const ms_expr *e; const ms_scope *s; int value; ms_loc loc; } ms_ifcond;

ms_design *ms_design_new(void);
void ms_design_free(ms_design **d);
int  ms_design_node(ms_design *dsn, const char *name, const ms_loc *loc);   /* finds or adds; "0"/"gnd" = 0 */
int  ms_design_find_node(const ms_design *dsn, const char *name);           /* -1 if absent */
int  ms_design_find_elem(const ms_design *dsn, const char *name);           /* index or -1 */
/* An element written in the deck whose card was rejected (its error told). */
int  ms_design_failed_elem(const ms_design *dsn, const char *name);
int  ms_design_find_model(const ms_design *dsn, const char *name);          /* index or -1 */
void ms_design_add_model(ms_design *dsn, ms_modelcard *m);
static inline ms_delem *ms_design_elem(const ms_design *dsn, int i) { return dsn->elems.v[i]; }
static inline int ms_design_nelems(const ms_design *dsn) { return dsn->elems.n; }
/* Once the last element is added (elaboration's end): the index of the
 * elements on each node, so that a neighbour is found without walking
 * the design. */
void ms_design_index_nodes(ms_design *dsn);
/* The elements with a terminal on node, in ascending index order, each
 * once: *n of them (none on ground, node 0, which every circuit shares). */
const int *ms_design_node_elems(const ms_design *dsn, int node, int *n);
/* A new element of type t named name (lower case, hierarchical), with the
 * given parameters of ps (NULL: none; references unresolved). Returns NULL
 * if the name is taken (not added). */
ms_delem *ms_design_add_elem(ms_design *dsn, const ms_elem_type *t, const char *name, ms_loc loc, int *node,
                             const ms_pset *ps);
/* A design element's value of parameter id, and its reference (NULL when not given). */
const ms_pvalue *ms_delem_pv(const ms_delem *de, int id);
int *ms_delem_ref(const ms_delem *de, int id);
/* The references of de's copy among the copies el of the design's elements:
 * refs[id] for each resolved MS_P_ELEM parameter (ms_type_nrefs of them). */
void ms_delem_refs(const ms_delem *de, ms_elem *el, ms_elem **refs);
/* The number a value written {name} stands for: e itself if a number, or
 * the number that defines parameter name (through further names), with
 * that parameter's name in *via and its slot in *slot (-1: e itself);
 * NULL if it is no such chain. */
const ms_expr *ms_design_number_of(const ms_design *dsn, const ms_expr *e, const ms_scope *s, const char **via, int *slot);
/* Some value of the design (a parameter, an element, a model, an option,
 * the sweep) reads parameter `slot`. */
int ms_design_reads(const ms_design *dsn, int slot);
/* Columns of the result: every output request's columns (printed first). */
int ms_design_ncols(const ms_design *dsn);
/* The .ac lines: how many, and the k-th (0: the first). */
int ms_design_nsweeps(const ms_design *dsn);
const ms_sweepspec *ms_design_sweep(const ms_design *dsn, int k);

/* An override of a parameter: a number, or an expression evaluated in the
 * global scope. */
typedef struct ms_override {
    int slot;
    const ms_expr *e;            /* NULL: v */
    double v;
} ms_override;

/* What functions of .model cards (area(NAME)) see: the design, and the
 * run's store that memoises them (NULL: none). */
typedef struct ms_calls { const ms_design *d; struct ms_store *store; } ms_calls;

/* One evaluated variant. */
struct ms_values {
    const ms_design *d;
    double *param;               /* every parameter slot */
    unsigned char *pstate;
    ms_medium med;
    int numdgt;                  /* .options numdgt */
    int ac;                      /* which .ac line's sweep (0: the first) */
    int impulse;                 /* the sweep is the time responses' grid (ms_common.impulse): no output columns */
    ms_sweep sweep;
    double *listen;              /* 3 a listen slot: the quantities' distances and angles (core/quantity.h) */
    ms_elem *el;                 /* the elements, as the design's list */
    ms_modelval *model;          /* the .model cards */
    int nerr;                    /* errors of this evaluation */
    ms_calls calls;              /* its evaluators' area() */
    /* storage */
    double *f, *pv;
    ms_elem **refs;
    ms_kv *kv;
};

/* Evaluates the design with the overrides (in order, each fixed before
 * anything reads it). Errors are reported through cm's diagnostics;
 * returns the variant (check ->nerr) or NULL only if nothing could be
 * evaluated. Element checks and model checks run here. */
ms_values *ms_design_eval(const ms_design *dsn, const ms_override *ov, int nov, ms_common *cm);
/* The pieces of an evaluation, in the order it makes them; elaboration
 * uses them too, to check each piece of a design as soon as it exists (so
 * that errors come out in reading order). Each reports through ev->d and
 * returns the number of errors (the sweep: its point count, or -1). */
void ms_eval_medium(const ms_design *dsn, ms_eval *ev, ms_medium *m, int *numdgt);
/* The design's functions of .model cards (area(NAME)) for an evaluator; c
 * outlives it. */
void ms_eval_calls(const ms_calls *c, ms_eval *ev);
int ms_eval_model(const ms_modelcard *mc, ms_eval *ev, ms_kv *kv /* mc->n */, ms_modelval *out);
/* e: an instance of de with room for its values (e->p), its references
 * (NULL when unresolved) and its medium: values, ranges, the type's check.
 * MS_OK, or MS_ERR_INPUT after reporting. */
ms_status ms_eval_elem(const ms_delem *de, ms_elem *e, ms_eval *ev);
int ms_eval_sweep(const ms_sweepspec *sp, ms_eval *ev, double **f /* malloc'ed */);

/* Runs each element's derive (FEA tables) for this variant: MS_OK, or the
 * first one's error (reported). */
ms_status ms_values_prepare(ms_values *v, ms_common *cm, ms_store *store);
/* Each element's plan: the work its derive can have done in worker processes. */
void ms_values_plan(ms_values *v, ms_common *cm, ms_store *store, ms_ahead *a);
void ms_values_free(ms_values **v);
/* An evaluator over the variant's parameters, to evaluate further
 * expressions in the design's scopes (step values, measures). */
void ms_values_evaluator(const ms_values *v, ms_eval *ev, ms_diag *dg);
/* The value of a top-level parameter in this variant (slot from ms_scope_resolve). */
static inline double ms_values_param(const ms_values *v, int slot) { return v->param[slot]; }

#endif
