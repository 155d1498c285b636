/* The AC value shared by independent sources: "dc v", "ac mag [phase_deg]". */
#ifndef EL_SOURCE_AC_H
#define EL_SOURCE_AC_H
#include "registry.h"
#include <math.h>

enum { SRC_DC, SRC_ACMAG, SRC_ACPHASE, SRC_DISTOF1, SRC_DISTOF2 = SRC_DISTOF1 + 2, SRC_END = SRC_DISTOF2 + 2 };
#define EL_SOURCE_PARAMS(unit)                                                                   \
    {"dc", SRC_DC, MS_P_REAL, unit, "DC value (no effect in AC analysis)", 0, MS_PF_ARGS | MS_PF_IGNORED, 1}, \
    {"ac", SRC_ACMAG, MS_P_REAL, unit, "AC magnitude (RMS for power and SPL), then phase in degrees", -1, MS_PF_ARGS, 2}, \
    {"distof1", SRC_DISTOF1, MS_P_REAL, unit, "distortion input (ignored with a warning: no distortion analysis)", -1, \
     MS_PF_ARGS | MS_PF_IGNORED | MS_PF_WARN, 2}, \
    {"distof2", SRC_DISTOF2, MS_P_REAL, unit, "distortion input (ignored with a warning: no distortion analysis)", -1, \
     MS_PF_ARGS | MS_PF_IGNORED | MS_PF_WARN, 2}

static inline double complex el_source_ac(const ms_elem *e)
{
    double mag = e->given[SRC_ACMAG] ? e->p[SRC_ACMAG] : 0.0;
    double ph = e->given[SRC_ACPHASE] ? e->p[SRC_ACPHASE] * M_PI / 180.0 : 0.0;
    return mag * (cos(ph) + I * sin(ph));
}
#endif
