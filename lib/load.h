/* A deck loaded into its design, with its diagnostics, and a run's
 * settings from the environment: what every front end (the command, the
 * library) starts from. */
#ifndef MS_LOAD_H
#define MS_LOAD_H
#include "../core/common.h"
#include "../elab/elab.h"

/* A deck, its design and their diagnostics. */
typedef struct ms_loaded {
    ms_diag d;
    nl_deck *deck;
    ms_design *design;
} ms_loaded;
/* Parses and elaborates path (flags: MS_ELAB_*). MS_OK, or MS_ERR_INPUT
 * after reporting (a file that cannot be read among them). */
ms_status ms_load(ms_loaded *L, const char *path, int flags);
/* The same from text (NULL: read the file name), reporting nothing if quiet
 * (counts only). */
ms_status ms_load_text(ms_loaded *L, const char *name, const char *text, int flags, int quiet);
/* The same, reporting to out (NULL: standard error), with the settings of
 * cm that elaboration reads (NULL: the defaults). */
ms_status ms_load_into(ms_loaded *L, const char *name, const char *text, int flags, int quiet, FILE *out,
                 const ms_common *cm);
void ms_loaded_free(ms_loaded *L);

/* The settings the environment gives a run: $MSSPICE_BLOCK (points per
 * full factorization) and the FEA cache's directory ($MSSPICE_CACHE, else
 * $XDG_CACHE_HOME/msspice, else $HOME/.cache/msspice). */
void ms_settings_env(ms_common *cm);

#endif
