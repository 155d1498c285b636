#include "load.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

ms_status ms_load(ms_loaded *L, const char *path, int flags) { return ms_load_into(L, path, NULL, flags, 0, NULL, NULL); }

ms_status ms_load_text(ms_loaded *L, const char *name, const char *text, int flags, int quiet)
{
    return ms_load_into(L, name, text, flags, quiet, NULL, NULL);
}

ms_status ms_load_into(ms_loaded *L, const char *name, const char *text, int flags, int quiet, FILE *out,
                 const ms_common *cm)
{
    memset(L, 0, sizeof *L);
    ms_diag_init(&L->d);
    L->d.quiet = quiet;
    if (out) L->d.out = out;
    L->deck = text ? nl_deck_load_string(name, text, &L->d) : nl_deck_load(name, &L->d);
    /* after parse errors too, so that one run reports every error; but not
     * when an included file is missing: what it defines would be reported
     * missing at every use */
    if (L->deck->nmissing)
        ms_note(&L->d, NULL, "the deck is not checked further: what the missing file defines would be missing at every use");
    else L->design = ms_elab(L->deck, flags, cm, &L->d);
    nl_deck_release_cards(L->deck);
    return L->d.nerr ? MS_ERR_INPUT : MS_OK;
}

void ms_loaded_free(ms_loaded *L)
{
    ms_diag_finish(&L->d);
    ms_diag_free(&L->d);
    ms_design_free(&L->design);
    nl_deck_free(&L->deck);
}

void ms_settings_env(ms_common *cm)
{
    const char *b = getenv("MSSPICE_BLOCK");
    cm->block = b ? atoi(b) : 0;
    const char *dn = getenv("MSSPICE_DENSE");
    /* a comma-separated list: envelope, single */
    cm->dense_envelope = dn && strstr(dn, "envelope") != NULL;
    cm->dense_single = dn && strstr(dn, "single") != NULL;
    const char *dir = getenv("MSSPICE_CACHE"), *x = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    const char *base = dir && *dir ? dir : x && *x ? x : home && *home ? home : "/tmp";
    const char *tail = dir && *dir ? "" : x && *x ? "/msspice" : "/.cache/msspice";
    size_t n = strlen(base) + strlen(tail) + 1;
    ms_free(cm->cache_dir);
    cm->cache_dir = ms_xmalloc(n);
    snprintf(cm->cache_dir, n, "%s%s", base, tail);
}
