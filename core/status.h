/* The status every step of a run returns and ms_common keeps, as KLU's
 * klu_common.status: MS_OK, or why the step stopped, after the diagnostics
 * have said where. The values are the public API's MSSPICE_ codes
 * (msspice.h); the command chooses its exit status from them (app/main.c). */
#ifndef MS_STATUS_H
#define MS_STATUS_H

typedef enum ms_status {
    MS_OK = 0,
    MS_ERR_INPUT = 1,     /* the deck, a value, an override or a command-line argument is in error */
    MS_ERR_SOLVE = 2,     /* a point or a comparison failed: the solver's (singular) or a check's */
    MS_ERR_NOMEM = 3,     /* out of memory: what the step had allocated is released */
    MS_ERR_IO = 4,        /* a file could not be read or written */
    MS_ERR_INTERNAL = 5   /* a fault of msspice itself */
} ms_status;

/* The worse of two statuses: the first error stays, as the first
 * diagnostic does. */
static inline ms_status ms_status_join(ms_status a, ms_status b) { return a != MS_OK ? a : b; }

#endif
