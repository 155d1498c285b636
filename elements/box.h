/* The enclosure around a diaphragm, as Small's box models see it: the
 * chamber a node is (its YCAVITYs), the vents and passive radiators that
 * leave it, its tuning, and the air-load rule of YDRIVER and YPASSIVE. */
#ifndef EL_BOX_H
#define EL_BOX_H
#include "registry.h"

/* One chamber: the YCAVITYs on a node, the YPORTs and YPASSIVEs leaving it. */
typedef struct el_chamber {
    int node;
    double vb, cab;              /* the cavities' volume (m^3) and compliance V/(rho c^2) (m^5/N) */
    int nport, npr, ncav;
    double map;                  /* the ports' acoustic masses in parallel (kg/m^4; 0: none) */
    double mpr, cpr;             /* the passive radiators' masses in parallel and compliances summed */
} el_chamber;

/* The chamber at node (not 0) of variant v: 1 if it has a cavity. */
int el_chamber_of(const ms_values *v, int node, el_chamber *c);
/* The vents' and radiators' acoustic mass in parallel (0: a closed chamber). */
double el_chamber_mass(const el_chamber *c);
/* The chamber's tuning w_B = 1/sqrt(M Cab), M the vents' and radiators'
 * masses in parallel (Small's f_B, for a passive radiator its mass alone);
 * a closed chamber behind (or before) a YDRIVER: its closed-box resonance
 * w_c = w_s sqrt(1 + Vas/Vb). rad/s, 0 if neither. */
double el_chamber_tuning(const ms_values *v, const el_chamber *c);

/* The w (rad/s) at which a box-loss Q of element e (of variant v) holds:
 * its fb= (the parameter fb_id) if given, else the tuning of the chamber
 * on its first node, failing that its second; 0 when nothing
 * gives it, with an error at e naming what (the Q's) if d is not NULL. */
double el_box_wq(const ms_elem *e, const ms_values *v, int fb_id, ms_diag *dg, const char *what);

/* YDRIVER's and YPASSIVE's mms= rule: a moving mass that includes the
 * free-air load m1 (kg, one side's) gets it back on a side whose node
 * carries a YCAVITY and no YRADIATOR (the air it moves into a box, as in
 * Small's models), and a side on node 0 (no load at all) is a warning at
 * the location given: "<type> '<name>': <form> a free-air load ... so it
 * moves ... kg less than <mass>: load that side with a YRADIATOR, or
 * <remedy>". nodes: the two sides' nodes, names their names. Returns the
 * mass added, kg. */
typedef struct el_airload_text { const char *form, *mass, *remedy; } el_airload_text;
double el_airload_back(const ms_elem *e, const ms_prep *pp, const int nodes[2], const char *const names[2],
                       double m1, const el_airload_text *txt, const ms_loc *at);

/* The box-loss resistances of a YCAVITY (Rab in series, Ral across; 0:
 * none) and of a YPORT (Rap; -1: none, the viscous resistance stands):
 * 0, or -1 when the tuning they need is missing (reported to d if not NULL). */
int el_cavity_losses(const ms_elem *cav, const ms_values *v, ms_diag *dg, double *rab, double *ral);
int el_port_loss(const ms_elem *port, const ms_values *v, ms_diag *dg, double *rap);

#endif
