/* msspice: the simulator as a C library (msspice(3)).
 *
 * A deck is read once (msspice_deck_open, msspice_deck_parse) and run any
 * number of times (msspice_run), each run with its own overrides of the
 * deck's top-level .param values, as `msspice run -D NAME=VALUE` does. A
 * run holds every variant the deck asks for (its .step or .doe values, or
 * an .optimize search's start and optimum) and, for each, the sweep's
 * frequencies, the printed columns and the .meas values: the same doubles
 * `msspice run --digits 17` prints.
 *
 * Every function that can fail takes `int *status` (may be NULL) and sets
 * it to one of the codes below; none of them exits the process, whatever
 * the input. A deck that cannot be read is still returned, holding its
 * status and its diagnostics; a run of it returns that status. A deck is
 * immutable once made: several threads may run one deck at once. */
#ifndef MSSPICE_H
#define MSSPICE_H

#ifdef __cplusplus
extern "C" {
#endif

#define MSSPICE_VERSION "0.2.0"

enum {
    MSSPICE_OK = 0,
    MSSPICE_ERR_INPUT = 1,     /* the deck, a value or an override is in error (the diagnostics say where) */
    MSSPICE_ERR_SOLVE = 2,     /* points the solver could not solve (singular); the result holds the rest */
    MSSPICE_ERR_NOMEM = 3,     /* out of memory: the call released what it had allocated */
    MSSPICE_ERR_IO = 4,        /* a file could not be read (the deck, an included or data file) */
    MSSPICE_ERR_INTERNAL = 5,  /* a fault of msspice itself */
    MSSPICE_ERR_ARGUMENT = 6   /* a null pointer, or a count out of range, given to the call */
};

typedef struct msspice_deck msspice_deck;     /* parsed and elaborated; immutable, shareable between threads */
typedef struct msspice_result msspice_result; /* every variant of one run */

/* The deck in file path (its .include and data files relative to it), or
 * in text as if it were the file name (the name its diagnostics give;
 * .include and data files relative to name's directory). NULL only when
 * memory for the deck object itself is lacking (*status MSSPICE_ERR_NOMEM)
 * or path / text is NULL (MSSPICE_ERR_ARGUMENT). */
msspice_deck *msspice_deck_open(const char *path, int *status);
msspice_deck *msspice_deck_parse(const char *text, const char *name, int *status);
/* The deck's status (as *status was set). */
int msspice_deck_status(const msspice_deck *d);
/* The warnings and errors of reading the deck: what msspice run prints on
 * standard error before it solves ("" if none). */
const char *msspice_deck_diagnostics(const msspice_deck *d);
void msspice_deck_free(msspice_deck *d);

/* Runs the deck with n overrides names[i] = values[i] (top-level .param
 * names, any case; SI values). NULL only when memory for the result object
 * itself is lacking or d is NULL; otherwise the result holds the status
 * and the run's diagnostics, and its variants unless the status is
 * MSSPICE_ERR_INPUT, MSSPICE_ERR_NOMEM, MSSPICE_ERR_IO or
 * MSSPICE_ERR_INTERNAL. */
msspice_result *msspice_run(const msspice_deck *d, int n, const char *const *names, const double *values, int *status);
int msspice_result_status(const msspice_result *r);
/* What msspice run prints on standard error while it solves ("" if none). */
const char *msspice_result_diagnostics(const msspice_result *r);

/* Variants 0 .. msspice_result_variants(r) - 1, in the order of the CSV. */
int msspice_result_variants(const msspice_result *r);
/* Frequency points of a variant (-1: no such variant). */
int msspice_result_points(const msspice_result *r, int variant);
/* The printed quantities, named as in the CSV header (the stepped
 * parameters and freq are not columns). */
int msspice_result_columns(const msspice_result *r);
const char *msspice_result_column_name(const msspice_result *r, int column);
/* A variant's frequencies and one column's values, msspice_result_points
 * doubles each (NaN where a point failed); NULL out of range. */
const double *msspice_result_freq(const msspice_result *r, int variant);
const double *msspice_result_column(const msspice_result *r, int variant, int column);
/* The .meas values of each variant, in the deck's order. */
int msspice_result_measures(const msspice_result *r);
const char *msspice_result_measure_name(const msspice_result *r, int m);
double msspice_result_measure(const msspice_result *r, int variant, int m); /* NaN where it failed */
/* The stepped parameters of each variant (the first columns of the CSV). */
int msspice_result_params(const msspice_result *r);
const char *msspice_result_param_name(const msspice_result *r, int j);
double msspice_result_param(const msspice_result *r, int variant, int j);   /* NaN out of range */
void msspice_result_free(msspice_result *r);

/* "out of memory" and the like; "unknown status" for any other number. */
const char *msspice_status_string(int status);
/* The library's version, MSSPICE_VERSION when it was built. */
const char *msspice_version(void);

#ifdef __cplusplus
}
#endif
#endif
