/* What R, C and L share with their ngspice .model cards (.model NAME R|C|L
 * (...)): the model's numbers, and the temperature rule
 *   value(T) = value(Tnom) (1 + tc1 dT + tc2 dT^2),  dT = T - Tnom
 * (R with tce: 1.01^(tce dT)), where T is the instance's temp=, else the
 * circuit's temperature (.temp) plus dtemp=; Tnom the model's tnom=, else
 * .options tnom (27 C); tc1, tc2 of the instance over the model's. */
#ifndef EL_PASSIVE_MODEL_H
#define EL_PASSIVE_MODEL_H
#include "registry.h"

/* The parameter rows of the instance's temperature values, ids given. */
#define EL_TEMP_PARAMS(tc1, tc2, temp, dtemp)                                                     \
    {"tc1", tc1, MS_P_REAL, "1/C", "first-order temperature coefficient", -1, 0, 0},               \
    {"tc2", tc2, MS_P_REAL, "1/C^2", "second-order temperature coefficient", -1, 0, 0},            \
    {"temp", temp, MS_P_REAL, "C", "instance temperature", -1, 0, 0},                             \
    {"dtemp", dtemp, MS_P_REAL, "C", "instance temperature above the circuit's", -1, 0, 0}

/* LTspice's part data on R, C, L (from its component database): kept, no
 * effect on the circuit. */
#define EL_PART_PARAMS(mfg, pn, type)                                                                   \
    {"mfg", mfg, MS_P_WORD, "", "manufacturer (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0}, \
    {"pn", pn, MS_P_WORD, "", "part number (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},    \
    {"type", type, MS_P_WORD, "", "part type (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0}

/* z in parallel with a resistance r (r given: *rgiven), as LTspice's Rpar and RLshunt. */
static inline double complex el_par_r(double complex z, int rgiven, double r) { return rgiven ? z * r / (z + r) : z; }

/* Parameter ids of the instance's temperature values (-1: the type has none). */
typedef struct el_tempids { int tc1, tc2, tce, temp, dtemp; } el_tempids;

/* A number of the model card (0 and *out set), or 1 if the card does not give it. */
int el_model_num(const ms_modelval *m, const char *key, double *out);
/* The factor value(T) / value(Tnom) of element e with model m (NULL: none). */
double el_temp_factor(const ms_elem *e, const ms_modelval *m, el_tempids ids);
/* A model card's keys against the type's table (util/ptable.h; NULL-name
 * terminated): each a number; errors at the keys, with a did-you-mean. */
int el_model_check_keys(const ms_modelval *m, const ms_param *keys, ms_diag *dg);
/* A numeric key of an R, C, L or O .model card. */
#define EL_MKEY(k, u, h) {.name = k, .type = MS_P_REAL, .unit = u, .help = h, .pos = -1}
/* The keys R and C models share: the etching of their geometry, and the
 * polynomial temperature coefficients (R, C and L). */
#define EL_MKEYS_ETCH \
    EL_MKEY("narrow", "m", "narrowing of w= by etching"), EL_MKEY("short", "m", "shortening of l= by etching"), \
    EL_MKEY("defw", "m", "default width")
#define EL_MKEYS_TC \
    EL_MKEY("tc1", "1/C", "first-order temperature coefficient"), \
    EL_MKEY("tc2", "1/C^2", "second-order temperature coefficient")
#define EL_MKEY_TNOM EL_MKEY("tnom", "C", "nominal temperature")
/* The derived value of an R, C or L with a model or temperature values
 * (derive stores it in e->priv), else NULL: ac_load then reads e->p. */
static inline const double *el_passive_value(const ms_elem *e) { return e->priv; }
/* Whether the value is derived at all (a model or a temperature value
 * given); *m the element's model card (NULL: none). */
int el_passive_wanted(const ms_elem *e, const ms_prep *pp, int model_id, el_tempids ids, const ms_modelval **m);
/* Stores v0 (the value at Tnom) times the temperature factor times mult
 * (scale, m): 0, or -1 after an error naming the element when the result
 * is not finite (or zero, unless zero_ok). what: "resistance", ... */
int el_passive_store(ms_elem *e, const ms_prep *pp, const ms_modelval *m, el_tempids ids, double v0, double mult,
                     const char *what, int zero_ok);
void el_passive_destroy(ms_elem *e);

#endif
