/* msspice elements: every Y-device's and .model type's numeric parameters
 * with their SI unit and plausible range (and the Y-devices' keywords), the table the manual prints
 * (msspice-netlist(5), PLAUSIBLE VALUES) and the checks of util/sivalue.c
 * apply; then the quantities every type offers (its declared table). */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "../elements/body.h"
#include "../elements/registry.h"
#include "../fea/model.h"

static void row(const char *owner, const char *key, const char *unit, double lo, double hi, const char *help)
{
    char range[48] = "-";
    if (lo || hi) snprintf(range, sizeof range, "%g to %g", lo, hi);
    printf("%-14s %-11s %-8s %-16s %s\n", owner, key, *unit ? unit : "-", range, help);
}

int ms_cmd_elements(int argc, char **argv)
{
    if (argc > 0) {
        fprintf(stderr, "msspice: error: elements takes no arguments (found '%s')\n", argv[0]);
        return 2;
    }
    printf("%-14s %-11s %-8s %-16s %s\n", "element", "parameter", "unit", "plausible", "meaning");
    for (int i = 0; el_types[i]; i++) {
        const ms_elem_type *t = el_types[i];
        if (strlen(t->prefix) < 2) continue;   /* SPICE letters keep SPICE's reading */
        for (const ms_param *p = t->params; p && p->name; p++)
            if (p->type == MS_P_REAL || p->type == MS_P_WORD) row(t->prefix, p->name, p->unit, p->lo, p->hi, p->help);
    }
    const char *key, *unit, *help;
    double lo, hi;
    for (int i = 0; fea_model_keydef(i, &key, &unit, &lo, &hi, &help); i++) row(".model shell63", key, unit, lo, hi, help);
    for (int i = 0; el_enclosure_keydef(i, &key, &unit, &lo, &hi, &help); i++) row(".model enclosure", key, unit, lo, hi, help);
    /* the numeric arguments of quantities and measures, by the same rules */
    row("spl()", "r", "m", 0.01, 100, "listening distance (default 1); under 2 radii of a radiator named: a warning");
    row("spl()", "angle", "deg", 0, 0, "listening angle from the axis, -90 to 90 (-180 to 180: YFRD, full space, enclosures)");
    row("spl()", "phi", "deg", 0, 0, "plane of the angle: 0 horizontal (toward +x), 90 vertical (toward +y)");
    row(".meas", "at", "Hz", 0, 0, "frequency of FIND ... AT=, as FROM= and TO=");
    row(".meas", "val", "-", 0, 0, "level of a crossing, in the quantity's unit (dB for spl, ohm for zm, ...)");
    /* what each type offers to @name[quantity] (msspice-netlist(5), ELEMENT QUANTITIES) */
    printf("\n%-14s %-11s %-8s %-6s %s\n", "element", "quantity", "unit", "kind", "meaning");
    for (int i = 0; el_types[i]; i++)
        for (const ms_equantity *q = el_types[i]->quantities; q && q->id != MS_EQ_NONE; q++) {
            const ms_eq_info *in = ms_eq_info_of(q->id);
            printf("%-14s %-11s %-8s %-6s %s\n", el_types[i]->prefix, in->name, ms_equantity_unit(q),
                   in->kind == MS_EQK_POINT ? "point" : "value", q->help);
        }
    return 0;
}
