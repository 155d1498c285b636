/* msspice elements: every Y-device's and .model type's numeric parameters
 * with their SI unit and plausible range (and the Y-devices' keywords), the table the manual prints
 * (msspice-netlist(5), PLAUSIBLE VALUES) and the checks of util/sivalue.c
 * apply; then the quantities every type offers (its declared table). */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "../elements/body.h"
#include "../elements/registry.h"
#include "../analyses/dots.h"
#include "../analyses/meas.h"
#include "../core/quantity.h"
#include "../fea/model.h"

ms_status ms_cmd_elements(int argc, char **argv)
{
    if (argc > 0) {
        fprintf(stderr, "msspice: error: elements takes no arguments (found '%s')\n", argv[0]);
        return MS_ERR_INPUT;
    }
    printf("%-14s %-11s %-8s %-16s %s\n", "element", "parameter", "unit", "plausible", "meaning");
    for (int i = 0; el_types[i]; i++) {
        const ms_elem_type *t = el_types[i];
        if (strlen(t->prefix) < 2) continue;   /* SPICE letters keep SPICE's reading */
        ms_ptable_rows(t->prefix, t->params, 0);
    }
    const ms_ptable *model;
    ms_ptable mat[64];
    fea_model_keys(&model, mat, 64);
    ms_ptable_rows(".model shell63", model, 1);
    ms_ptable_rows(".model shell63", mat, 1);
    ms_ptable_rows(".model enclosure", el_enclosure_keys, 1);
    /* the numeric arguments of quantities and measures, by the same rules */
    ms_ptable_rows("spl()", ms_listen_args, 0);
    ms_ptable_rows(".meas", ms_meas_args, 0);
    ms_ptable_rows(".options", ms_options, 0);
    /* what each type offers to @name[quantity] (msspice-netlist(5), ELEMENT QUANTITIES) */
    printf("\n%-14s %-11s %-8s %-6s %s\n", "element", "quantity", "unit", "kind", "meaning");
    for (int i = 0; el_types[i]; i++)
        for (const ms_equantity *q = el_types[i]->quantities; q && q->id != MS_EQ_NONE; q++) {
            const ms_eq_info *in = ms_eq_info_of(q->id);
            printf("%-14s %-11s %-8s %-6s %s\n", el_types[i]->prefix, in->name, ms_equantity_unit(q),
                   in->kind == MS_EQK_POINT ? "point" : "value", q->help);
        }
    return MS_OK;
}
