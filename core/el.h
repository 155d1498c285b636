/* What an element file sees: the parameter table, one element of one
 * evaluated variant, and the element-type interface (SPICE3's device table,
 * one file per type). The lifecycle of an element:
 *   setup   once per topology: reserve matrix slots (branches are numbered
 *           before, from the type's nbr);
 *   check   once per variant: validate the values;
 *   derive  once per variant: precompute from the values (YZFEA: Z(f) at
 *           every point of the variant's sweep);
 *   ac_load once per point: add values into the reserved slots.
 * check and derive return a status (core/status.h), MS_OK or the error
 * after reporting it at the element's line; ac_load cannot fail: what
 * could make a point unsolvable was found by check and derive. */
#ifndef MS_EL_H
#define MS_EL_H
#include <complex.h>
#include <stddef.h>
#include "../util/diag.h"
#include "../util/kv.h"
#include "../util/ptable.h"
#include "stamp.h"
#include "status.h"

typedef struct ms_elem ms_elem;
typedef struct ms_values ms_values;        /* one evaluated variant (core/design.h) */
typedef struct ms_common ms_common;        /* settings and statistics of a run (core/common.h) */
typedef struct ms_store ms_store;          /* a run's memo of expensive derived data (core/store.h) */
typedef struct ms_ahead ms_ahead;          /* work done in worker processes before derive (core/ahead.h) */

/* The medium of the acoustic elements (.options), one per variant. */
typedef struct ms_medium {
    double temp, pressure;       /* C, Pa */
    double rho, c;               /* kg/m^3, m/s (derived from temp and pressure unless given) */
    double eta;                  /* shear viscosity, Pa s */
    double nu;                   /* kinematic viscosity, m^2/s */
    int fullspace;               /* .options space=full: radiation into 4 pi */
    /* the electrical circuit's temperature (.temp, else .options temp, else 27)
     * and the nominal one of R, C and L models (.options tnom, else 27), C */
    double ctemp, tnom;
    /* .options scale: of R and C geometry (l= and w=), as ngspice's */
    double scale;
} ms_medium;

/* The frequencies of one variant's sweep. */
typedef struct ms_sweep { int n; const double *f; } ms_sweep;

/* A solved frequency point, as seen by probes and output quantities. */
typedef struct ms_sol {
    const ms_values *v;
    const double complex *x;     /* unknowns: node voltages (node k at k-1), then branch currents */
    double omega;
    int k;                       /* point index in the sweep */
    /* with group delays asked for: dx/domega at the point (A dx = db - dA x,
     * exact where every element gives its derivative; NULL otherwise), the
     * count of unknowns and room for 2 n of them (gd() in core/quantity.c) */
    const double complex *dx;
    int n;
    double complex *scratch;
} ms_sol;

/* ---- parameter tables ---- */
/* An element type's parameters: entries of the one parameter table
 * (util/ptable.h), bound to the element by id (its slot in ms_elem.p) and
 * pos (its place among the values after the nodes). */
typedef ms_ptable ms_param;

struct ms_elem {
    const struct ms_elem_type *type;
    const char *name;            /* lower case, hierarchical: "x1.r3" */
    ms_loc loc;
    int index;                   /* in the design's element list */
    int nnode;
    const int *node;             /* circuit node numbers, 0 = ground */
    const unsigned char *given;  /* by parameter id */
    /* of the parameters given only, in the order of their ids (read them by
     * id through ms_ploc and ms_sval): where each was written, and the
     * MS_P_ELEM / MS_P_WORD / MS_P_MODEL values (lower case) and MS_P_FILE paths */
    const ms_loc *locs;
    const char *const *svals;
    /* this variant */
    const double *p;             /* values by parameter id */
    ms_elem *const *ref;         /* MS_P_ELEM references, to elements of the same variant */
    const ms_medium *med;
    void *priv;                  /* what derive made */
    /* the topology */
    int *br;                     /* branch unknowns, type->nbr of them */
    int *slot;                   /* reserved matrix slots, type->nslot of them */
};

/* Topology classes for the singularity check before solving. */
typedef enum { MS_E_CONDUCT, MS_E_VDEF, MS_E_IDEF } ms_edge_kind;
typedef struct ms_edge { int a, b; ms_edge_kind kind; } ms_edge;

/* What derive sees of the run: the variant's sweep and models, settings,
 * the diagnostics and the run's memo of derived data. */
typedef struct ms_prep {
    const ms_values *v;
    ms_common *cm;
    ms_store *store;
    ms_diag *d;
} ms_prep;

/* One .model card as evaluated for one variant. */
typedef struct ms_modelval {
    const char *name;            /* lower case */
    const struct ms_model_type *type;
    ms_loc loc;
    int n;
    const ms_kv *kv;
} ms_modelval;

const ms_sweep *ms_prep_sweep(const ms_prep *pp);
/* The variant's model card of that name (the name was checked at elaboration). */
const ms_modelval *ms_prep_model(const ms_prep *pp, const char *name);
/* The variant's elements on node (ms_design_node_elems): their indices in
 * its element list, *n of them (none on ground). */
const int *ms_prep_node_elems(const ms_prep *pp, int node, int *n);
/* Another element than an independent source (V, I) shares a terminal of
 * e other than ground: e is in a circuit, not only measured by a source. */
int ms_prep_in_circuit(const ms_prep *pp, const ms_elem *e);
/* A node's name as written (lower case; "0" for ground). */
const char *ms_prep_node_name(const ms_prep *pp, int node);

/* One condition of an element's model: it holds for flo <= f <= fhi (Hz;
 * 0 and INFINITY: unbounded); what says which approximation it is. */
typedef struct ms_validity {
    double flo, fhi;
    char what[192];
    char why[160];               /* what goes wrong where the element works outside it ("": nothing said) */
    double fres;                 /* a resonance of the element that the model leaves out (0: none), Hz */
} ms_validity;

/* An acoustic element's low-frequency reading, for the validity rule
 * (core/validity.h): an acoustic mass (kg/m^4) and a compliance (m^5/N)
 * in series between the nodes a and b (either 0: none of it). */
typedef struct ms_lumped { int a, b; double mass, compl; } ms_lumped;

/* What an element offers to output quantities and to the checks of its
 * neighbours (ngspice's askable parameters): each id has one name, unit and
 * meaning wherever it is offered (ms_eq_info), and a type declares the ids
 * it offers (ms_elem_type.quantities), each with what it is of that type.
 * A quantity is resolved to its id when it is bound, so a solved point
 * compares no names. */
typedef enum {
    MS_EQ_NONE = -1,
    MS_EQ_I,                     /* the current into terminal 1 (the flow of an acoustic or mechanical branch) */
    MS_EQ_U,                     /* a velocity: a cone's, a duct's mean particle velocity */
    MS_EQ_Q,                     /* the volume velocity it radiates */
    MS_EQ_VT,                    /* the voltage across terminals 1 and 2 */
    MS_EQ_A,                     /* the radius of the piston that radiates */
    MS_EQ_RADIUS,                /* the radius of its open area */
    MS_EQ_AREA,                  /* its open or radiating area */
    MS_EQ_X, MS_EQ_Y, MS_EQ_Z,   /* its centre on the baffle (and off it) */
    MS_EQ_LENGTH,
    MS_EQ_VOLUME,                /* the air it holds */
    MS_EQ_XVOL,                  /* the air its cone displaces at xmax */
    MS_EQ_RE,                    /* the coil's resistance */
    MS_EQ_XMAX,                  /* the largest excursion, peak (-1: not given) */
    MS_EQ_PE,                    /* the largest power in the coil (-1: not given) */
    MS_EQ_COUNT
} ms_eq_id;
/* POINT: a complex value at each solved point; VALUE: a real number of
 * one variant's values. */
typedef enum { MS_EQK_POINT, MS_EQK_VALUE } ms_eq_kind;
typedef struct ms_eq_info { const char *name; const char *unit; ms_eq_kind kind; } ms_eq_info;
typedef struct ms_equantity {
    ms_eq_id id;
    const char *unit;            /* NULL: the id's (an acoustic branch's i is a volume velocity, m^3/s) */
    const char *help;            /* what it is of this type */
} ms_equantity;
/* The name, unit and kind of a quantity id (NULL for none). */
const ms_eq_info *ms_eq_info_of(int id);
/* The unit of a type's quantity: its own, else its id's. */
const char *ms_equantity_unit(const ms_equantity *q);
/* The id of the quantity named name (MS_EQ_NONE: none). */
int ms_eq_by_name(const char *name);
/* Type t offers quantity id: its declaration of it, or NULL. */
const ms_equantity *ms_type_offers(const struct ms_elem_type *t, int id);
/* The names of the quantities t offers, ", "-separated, into buf. */
void ms_type_quantity_names(const struct ms_elem_type *t, char *buf, size_t cap);

/* What a type is to the rules outside its file (ms_elem_type's flags), so
 * that nothing compares type names. */
enum {
    MS_EF_VSOURCE = 1u << 0,     /* an independent voltage source (V): its current, v() of a source */
    MS_EF_ISOURCE = 1u << 1,     /* an independent current source (I) */
    MS_EF_M_COPIES = 1u << 2,    /* X ... m=N: N parallel copies, its m= multiplied (SPICE's R C L G F I) */
    MS_EF_M_KEEPS = 1u << 3,     /* X ... m=N: a voltage output, kept (E H V) */
    MS_EF_SENSES = 1u << 4,      /* senses the current of a source (F H) */
    MS_EF_COUPLES = 1u << 5,     /* couples inductors (K) */
    MS_EF_LT_PARASITICS = 1u << 6, /* LTspice's Rser= Lser= RLshunt= Rpar= Cpar= (L C V) */
    MS_EF_LT_KEYS = 1u << 7,     /* LTspice's component keys, tol= pwr= mfg= ... (R L C V I) */
    MS_EF_DRIVER = 1u << 8,      /* a driver with its Thiele-Small parameters (YDRIVER): the driver quantities */
    MS_EF_RADIATOR = 1u << 9,    /* a radiating piston: placed by x= y=, or on a body (enclosure=) */
    MS_EF_XMAX = 1u << 10,       /* a moving part whose xmax= limits the maximum SPL beside the driver's (YPASSIVE) */
    MS_EF_PORT = 1u << 11,       /* a vent whose air speed .options vport watches (YPORT) */
    MS_EF_FEA = 1u << 12         /* an FEA diaphragm, model= (its first parameter) a shell63 card (YZFEA, YZFEA2) */
};

typedef struct ms_elem_type {
    const char *name;            /* "resistor" */
    const char *prefix;          /* "R" for SPICE letters, "YGYRATOR" for extended types */
    unsigned flags;              /* MS_EF_* */
    int nterm;                   /* terminals */
    int nbr;                     /* branch unknowns */
    /* How many entries setup, edges and validity write at most: the arrays
     * they fill are sized from these (writes past them are caught when the
     * topology is built and by the unit test of every registered type). */
    int nslot, nedge, nvalid;
    const ms_param *params;      /* NULL-name terminated */
    const char *help;            /* one line for the manual and `msspice elements` */
    /* Once, at elaboration: values from a file the card names (YDRIVER
     * file=) for the parameters the card leaves out, by parameter id:
     * v[id] (prefilled NaN) and word[id] (a keyword, prefilled NULL). The
     * card's sval, given and ploc as bound. 0, or -1 after reporting. */
    int (*file_values)(const char *const *sval, const unsigned char *given, const ms_loc *ploc, ms_diag *dg,
                       double *v, const char **word);
    /* Validate one variant's values: MS_OK, or MS_ERR_INPUT after
     * reporting each error with ms_error. */
    ms_status (*check)(const ms_elem *, ms_diag *);
    /* Per-variant precomputation into e->priv: MS_OK, or the error after
     * reporting it (MS_ERR_INPUT: a model that does not build). */
    ms_status (*derive)(ms_elem *, const ms_prep *);
    /* Before derive, with the other variants of a chunk: the work derive
     * will do that can be done in a worker process (an FEA solve), added to
     * the jobs; derive then finds its outcome in the run's store. NULL: none. */
    void (*plan)(const ms_elem *, const ms_prep *, ms_ahead *);
    /* Reserve matrix slots (the branches e->br are numbered already). */
    int (*setup)(ms_elem *, ms_stamp *);
    /* Add this element's values at angular frequency omega (point k of the sweep). */
    void (*ac_load)(const ms_elem *, ms_stamp *, double omega, int k);
    /* Add the derivative with respect to omega of what ac_load adds, into the
     * same slots and right-hand side: 0, or -1 where it has none (a table of
     * the sweep's points without one). NULL: none either. el_dload_none
     * serves a type whose load does not depend on omega. */
    int (*ac_dload)(const ms_elem *, ms_stamp *, double omega, int k);
    /* The quantities it offers (MS_EQ_*, terminated by MS_EQ_NONE; NULL:
     * none), and its value of one of them at the solved point (a value
     * quantity: of the variant's values, s->x NULL allowed): 0, or -1 where
     * this element has none after all (an FEA diaphragm without its field). */
    const struct ms_equantity *quantities;
    int (*probe)(const ms_elem *, const ms_sol *, int quantity, double complex *out);
    /* Topology edges (at most nedge); NULL means: terminals 0-1 conduct. */
    int (*edges)(const ms_elem *, ms_edge *out);
    /* Releases e->priv (one variant's). */
    void (*destroy)(ms_elem *);
    /* The frequency ranges of its model (at most nvalid); each variant's
     * sweep is checked against them, with a warning at the first point outside. */
    int (*validity)(const ms_elem *, ms_validity *out);
    /* A source of sound that is no flow (YFRD, a measured response): the
     * complex pressure (Pa, RMS) it gives at the point `at` (m, from the
     * baffle's origin, z toward the listener) at the solved point: what
     * spl() sums and the sound-field outputs integrate. NULL: none. */
    int (*pressure)(const ms_elem *, const ms_sol *, const double at[3], double complex *p);
    /* A flow whose sound field is solved with its body's (a YRADIATOR on an
     * enclosure: the body's diffraction and its other radiators in it), at
     * the solved point, per unit volume velocity (m^3/s, RMS like the
     * circuit's): field_p the pressure at the point `at` (m, the listening
     * frame), field_far r e^{jkr} p along the unit direction dir (phase
     * referred to the origin, Pa m), field_w the entry W_ij towards the flow
     * of `other` on the same body (other == the element: its own) of the
     * matrix whose Re(U^H W U) is the power the flows radiate together (the
     * body's impedance matrix where it holds the field's whole power). Each 0, or -1
     * where the element has no such field (a piston in a baffle: spl()'s
     * far-field formula) or other is on another body. NULL: none. */
    int (*field_p)(const ms_elem *, const ms_sol *, const double at[3], double complex *h);
    int (*field_far)(const ms_elem *, const ms_sol *, const double dir[3], double complex *h);
    int (*field_w)(const ms_elem *, const ms_elem *other, const ms_sol *, double complex *w);
    /* Its low-frequency mass and compliance (ms_lumped): 0, or -1 if it has none. */
    int (*lumped)(const ms_elem *, ms_lumped *out);
} ms_elem_type;

/* A .model type (one registry entry): what its cards mean. */
typedef struct ms_model_type {
    const char *name;            /* "shell63" */
    const char *help;
    /* Validate one variant's card: MS_OK, or MS_ERR_INPUT after reporting
     * at the keys' locations. */
    ms_status (*check)(const ms_modelval *, ms_diag *);
    /* The radiating area of one variant's card (area(NAME) in expressions), memoised in the run's
     * store (NULL: none): 0 or -1 (reported). */
    int (*area)(const ms_modelval *, ms_diag *, ms_store *, double *out);
    /* Keys whose value names a data file, read beside the card (NULL-terminated; NULL: none). */
    const char *const *file_keys;
} ms_model_type;

static inline int ms_unk(int node) { return node - 1; }             /* ground -> -1 */
static inline double complex ms_sol_v(const ms_sol *s, int node) { return node > 0 ? s->x[node - 1] : 0.0; }
const ms_param *ms_param_by_id(const ms_elem_type *t, int id);
/* Slots an element of type t needs in its parameter arrays. */
int ms_type_nparams(const ms_elem_type *t);
/* The room for references an element of type t needs (ms_elem.ref, by
 * parameter id): its parameters' count if one is an element, else none
 * (ref NULL). */
int ms_type_nrefs(const ms_elem_type *t);
/* The place of parameter id among the given ones (those before it that are given). */
int ms_param_rank(const unsigned char *given, int id);
/* Where e's parameter id was written (a location of no file when it was not given). */
const ms_loc *ms_ploc(const ms_elem *e, int id);
/* e's text value of parameter id (NULL when not given, or not text). */
const char *ms_sval(const ms_elem *e, int id);

#endif
