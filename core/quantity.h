/* Output quantities: v(n) v(n1,n2) vr vi vm vp vdb, i(ELEM) ir ii im ip idb
 * (ngspice meanings: vp in radians, vdb = 20 log10), and the loudspeaker
 * quantities zm zp zr zi (impedance a source sees), spl splp (far-field
 * pressure), x u (excursion, velocity), eta (efficiency), gd (group delay).
 * A table of quantity kinds, so a new quantity is one entry. A bound
 * quantity (ms_print) is one or two columns of a variant's result. */
#ifndef MS_QUANTITY_H
#define MS_QUANTITY_H
#include "design.h"
#include "../util/ptable.h"

enum { MS_PART_CPLX, MS_PART_RE, MS_PART_IM, MS_PART_MAG, MS_PART_PH, MS_PART_DB,
       MS_PART_DEG,     /* phase in degrees */
       MS_PART_SPL,     /* dB re 20 uPa */
       MS_PART_GD,      /* group delay, s */
       MS_PART_EGD };   /* excess group delay, s */

typedef struct ms_print ms_print;

/* An output expression, as ngspice evaluates its vectors point by point:
 * numbers, bound quantities (their printed part: vdb(a) is its dB), the
 * frequency, - + * / ^, and the functions of ms_oexpr_func. */
enum { MS_OX_NUM, MS_OX_Q, MS_OX_FREQ, MS_OX_NEG, MS_OX_ADD, MS_OX_SUB, MS_OX_MUL, MS_OX_DIV, MS_OX_POW, MS_OX_FUNC };
typedef struct ms_oexpr {
    int op;                      /* MS_OX_* */
    int fn;                      /* MS_OX_FUNC: index of ms_oexpr_func */
    int cplx;                    /* the value is complex (else real, as ngspice types its vectors) */
    double num;
    const ms_print *q;           /* MS_OX_Q, not a column itself */
    const struct ms_oexpr *a, *b;
} ms_oexpr;

struct ms_print {
    const char *col;             /* column header: the quantity as written, lower case */
    int kind;                    /* index in the quantity table */
    int part;                    /* MS_PART_* */
    int col0;                    /* first column in the result */
    int n1, n2;                  /* nodes */
    int elem;                    /* element index (-1: none) */
    int elem2;                   /* vxmax(), pxmax(): the element whose excursion limits the drive (elem's own: elem) */
    int eq;                      /* @elem[q]: the element's quantity (MS_EQ_*) */
    int *elems;                  /* spl(), eta(): the radiators (in the design's arena) */
    int nelem;
    double dist;                 /* spl(): distance, m */
    const char *dist_text;       /* as written (NULL: the default 1 m) */
    double angle;                /* spl(): listening angle from the axis, rad */
    double phi;                  /* spl(): the plane of that angle, rad about the axis: 0 toward +x (the
                                  * horizontal, x-z plane), pi/2 toward +y (the vertical, y-z plane) */
    int geom;                    /* spl(): angle= given, a radiator placed or a YFRD: each source's own path */
    /* r=, angle=, phi= written as {expressions} (their text here; their
     * parse by the caller, ms_print_listen_expr): evaluated per variant
     * into its listen slot; flows: the sources that radiate into half space
     * only (none of them may be heard behind the baffle) */
    const char *listen_text[3];
    const struct ms_expr *listen_e[3];
    ms_loc listen_loc[3];
    int listen_slot;             /* -1: the numbers above */
    int flows;
    const ms_print *inner;       /* gd(), egd(): the quantity whose phase is differentiated */
    const ms_print *magcol;      /* egd(): the unprinted column of that quantity's magnitude */
    const ms_oexpr *ox;          /* an output expression (db(v(a)/v(b))): part CPLX or RE */
    ms_loc loc;
};

/* Bind "name(args)" (arguments lower case) to the design's nodes and
 * elements. Returns the quantity (not yet a column) or NULL (reported). */
ms_print *ms_print_bind(ms_design *dsn, const char *name, const char *const *args, const ms_loc *argloc, int nargs,
                        const ms_loc *loc, ms_diag *dg);
/* gd(inner(args)): group delay of a complex quantity; egd (excess 1):
 * its excess group delay, the group delay of its phase less the minimum
 * phase of its magnitude. */
ms_print *ms_print_bind_gd(ms_design *dsn, const char *inner, const char *const *args, const ms_loc *argloc,
                           int nargs, const ms_loc *loc, ms_diag *dg, int excess);
/* The function of an output expression of that name: its index, and
 * whether its value is real whatever its argument's (mag, db, ph, real,
 * imag); -1 if none. Functions of ngspice that need the whole sweep
 * (cph, norm, mean, deriv, ...) give -2. */
int ms_oexpr_func(const char *name, int *real);
/* A quantity whose value is the expression e (complex if e->cplx), its
 * column named col: one column for a real value, two for a complex one
 * (real(col), imag(col)). */
ms_print *ms_print_expr(ms_design *dsn, const char *col, const ms_oexpr *e, const ms_loc *loc);
/* A quantity's value as it prints: the complex value, or its part (dB,
 * magnitude, phase, ...) as a real number. */
double complex ms_print_value(const ms_print *p, const ms_sol *s);
/* Make a bound quantity a column of the result: printed (before every
 * unprinted one) or not (a quantity for measures). */
void ms_print_add(ms_design *dsn, ms_print *p, int printed);
/* A quantity for measures: one real column (v() and i() give their real
 * part, as in ngspice's .meas), shared with an equal one already there.
 * Returns the column's quantity. */
const ms_print *ms_print_add_measured(ms_design *dsn, ms_print *p);
/* name( starts an output quantity (v, vdb, spl, ...). */
int ms_quantity_known(const char *name);
/* Default output when nothing is printed: vr/vi of every node. */
void ms_print_default(ms_design *dsn);
/* A variant's checks of its quantities' arguments against its values: a
 * listening distance in the near field of a radiator (under 2 radii) is a
 * warning. */
void ms_print_check(const ms_values *v, ms_diag *dg);
/* The SI unit of a quantity's column ("dB", "ohm", "m"; "" for a ratio). */
const char *ms_print_unit(const ms_print *p);
/* Columns a quantity takes (2 for complex v()/i()). */
int ms_print_width(const ms_print *p);
/* Header of printed column col (0-based, freq not counted), in the arena. */
const char *ms_print_header(const ms_design *dsn, int col);
/* Evaluate every column at a solved point into row[ms_design_ncols]. */
void ms_print_eval(const ms_design *dsn, const ms_sol *s, double *row);
/* After the sweep: turn egd columns (phase) into excess group delay, and
 * with phases gd columns (phase, where an element gave no frequency
 * derivative) into group delay. */
void ms_print_post(const ms_design *dsn, const ms_sweep *sw, double *val, int npts, int phases);
/* A printed quantity's complex value, for time responses: its name there
 * (v(a) for vdb(a), vp(a), ...; i(x), z(v1), spl(...) as the pressure, an
 * output expression's column) in *name, NULL (and 0) for one with no
 * complex value (eta, pin, lw, swl, gd, a real expression, ...). */
const char *ms_print_cplx_name(const ms_design *dsn, const ms_print *p);
double complex ms_print_cplx(const ms_print *p, const ms_sol *s);
/* The listening geometry of a quantity in a variant: distance (m), angle
 * and plane (rad): its numbers, or its expressions' values there. */
typedef struct ms_listen { double dist, angle, phi; } ms_listen;
ms_listen ms_print_listen(const ms_print *p, const ms_values *v);
/* After binding: the parse of each {expression} of p's r=, angle=, phi=
 * (listen_text), which gives p a listen slot of the design. */
void ms_print_listen_expr(ms_design *dsn, ms_print *p, const struct ms_expr *const e[3]);
/* A variant's values of every quantity's expressions (into v->listen):
 * the errors (a distance not positive, an angle out of range, a point
 * behind the baffle of a flow in half space), reported. */
int ms_print_eval_listen(ms_values *v, struct ms_eval *ev, ms_diag *dg);
/* The pressure (Pa, RMS) that spl()'s sources give at the point at (m). */
double complex ms_print_pressure(const ms_print *p, const ms_sol *s, const double at[3]);
/* The point at distance r, angle th off the axis in the plane phi (rad). */
void ms_listening_point(double r, double th, double phi, double at[3]);

/* The listening point's arguments of spl() and the sound-field quantities
 * (r=, angle=, phi=). */
extern const ms_ptable ms_listen_args[];

#endif
