/* YDRIVER: moving-coil driver from Thiele-Small parameters, and the derived
 * parameters that `msspice ts` reports. */
#ifndef EL_DRIVER_H
#define EL_DRIVER_H
#include "registry.h"

typedef struct el_ts {
    double fs, qms, qes, qts, vas, mms, mmd, cms, rms, bl, re, le, sd, a;
    double mas, cas, ras, res, cmes, lces, rat, rmt, eta0, spl_1w, spl_1v;
} el_ts;

/* Thiele-Small set of a YDRIVER element with its medium (thesis eq. 13-19,
 * 72, 74 with |G| = 1). */
void el_driver_ts(const ms_elem *e, el_ts *t);

/* The box a driver side loads (Small's closed- and vented-box models): the
 * YCAVITYs on that side's node (vb, their volume) and the YPORTs from it
 * (mport, their acoustic masses in parallel; 0 if none). 0 if no cavity. */
typedef struct el_box { int side; double vb, mport; int nport; } el_box;
int el_driver_box(const ms_elem *drv, const ms_elem *all, int n, el_box *box);
/* Acoustic mass of a YPORT, rho (l + K r)/(pi r^2); volume of a YCAVITY. */
double el_port_mass(const ms_elem *port);
double el_cavity_volume(const ms_elem *cavity);

#endif
