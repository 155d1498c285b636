/* The quantities elements offer (core/el.h, ms_eq_id): one name, unit and
 * kind per id, and what a type declares of them. */
#include <string.h>
#include <stdio.h>
#include "el.h"

static const ms_eq_info info[MS_EQ_COUNT] = {
    [MS_EQ_I] = {"i", "A", MS_EQK_POINT},
    [MS_EQ_U] = {"u", "m/s", MS_EQK_POINT},
    [MS_EQ_Q] = {"q", "m^3/s", MS_EQK_POINT},
    [MS_EQ_VT] = {"vt", "V", MS_EQK_POINT},
    [MS_EQ_A] = {"a", "m", MS_EQK_VALUE},
    [MS_EQ_RADIUS] = {"radius", "m", MS_EQK_VALUE},
    [MS_EQ_AREA] = {"area", "m^2", MS_EQK_VALUE},
    [MS_EQ_X] = {"x", "m", MS_EQK_VALUE},
    [MS_EQ_Y] = {"y", "m", MS_EQK_VALUE},
    [MS_EQ_Z] = {"z", "m", MS_EQK_VALUE},
    [MS_EQ_LENGTH] = {"length", "m", MS_EQK_VALUE},
    [MS_EQ_VOLUME] = {"volume", "m^3", MS_EQK_VALUE},
    [MS_EQ_XVOL] = {"xvol", "m^3", MS_EQK_VALUE},
    [MS_EQ_RE] = {"re", "ohm", MS_EQK_VALUE},
    [MS_EQ_XMAX] = {"xmax", "m", MS_EQK_VALUE},
    [MS_EQ_PE] = {"pe", "W", MS_EQK_VALUE},
};

const ms_eq_info *ms_eq_info_of(int id) { return id >= 0 && id < MS_EQ_COUNT ? &info[id] : NULL; }

const char *ms_equantity_unit(const ms_equantity *q) { return q->unit ? q->unit : info[q->id].unit; }

int ms_eq_by_name(const char *name)
{
    for (int id = 0; id < MS_EQ_COUNT; id++)
        if (!strcmp(info[id].name, name)) return id;
    return MS_EQ_NONE;
}

const ms_equantity *ms_type_offers(const ms_elem_type *t, int id)
{
    for (const ms_equantity *q = t->quantities; q && q->id != MS_EQ_NONE; q++)
        if (q->id == id) return q;
    return NULL;
}

void ms_type_quantity_names(const ms_elem_type *t, char *buf, size_t cap)
{
    size_t n = 0;
    if (cap) buf[0] = 0;
    for (const ms_equantity *q = t->quantities; q && q->id != MS_EQ_NONE && n + 1 < cap; q++) {
        int w = snprintf(buf + n, cap - n, "%s%s", n ? ", " : "", info[q->id].name);
        if (w < 0) break;
        n += (size_t)w < cap - n ? (size_t)w : cap - n - 1;
    }
}
