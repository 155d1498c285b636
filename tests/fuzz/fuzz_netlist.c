/* libFuzzer harness: a netlist through the reader, the deck builder and
 * elaboration (nothing is solved). Any input must end in diagnostics or a
 * design, never a crash, a leak or undefined behaviour. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../../core/design.h"
#include "../../elab/elab.h"
#include "../../parser/deck.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    ms_diag d;
    ms_diag_init(&d);
    d.quiet = 1;
    d.max_errors = 0;
    nl_deck *k = nl_deck_load_string("fuzz.cir", text, &d);
    if (k) {
        /* robustness, not scale: a million elements take over the time limit under the sanitizers */
        ms_common cm;
        ms_common_init(&cm, &d);
        cm.max_expanded = 20000;
        ms_design *dsn = ms_elab(k, 0, &cm, &d);
        ms_common_free(&cm);
        ms_design_free(&dsn);
        nl_deck_free(&k);
    }
    ms_diag_free(&d);
    free(text);
    return 0;
}
