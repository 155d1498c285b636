/* .global n1 n2 ...: nodes that keep their names inside every subcircuit
 * (ngspice), so that a supply or reference node reaches all instances
 * without a port. Read before the elements are expanded. */
#include <string.h>
#include "dots.h"

static void read_global(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    if (!c->nit) ms_error(dg, &c->loc, ".global needs node names");
    for (int i = 0; i < c->nit; i++) {
        const nl_item *it = c->it[i];
        if (!nl_is_word(it) || (i + 1 < c->nit && c->it[i + 1]->k == NL_I_EQ)) {
            ms_error(dg, &it->loc, "expected a node name, found '%s'", nl_item_text(it));
            return;
        }
        const char *name = ms_strlower(dsn->arena, it->text);
        if (strcmp(name, "0") && strcmp(name, "gnd")) ms_strmap_put(&dsn->globals, name, 1);
    }
}

const ms_dot ms_dot_global = {".global", MS_DOT_BEFORE_ELEMENTS, 0, 0, read_global};
