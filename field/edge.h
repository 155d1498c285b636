/* Edge diffraction of a flat baffle: the pistons' field in an infinite
 * baffle plus the first-order diffraction of the baffle's edges as lines of
 * secondary sources, in the exact form of Biot, Tolstoy and Medwin for a
 * rigid wedge written as an integral along the edge (Svensson, Fred &
 * Vanderkooy, "An analytic secondary source model of edge diffraction
 * impulse responses", JASA 106, 1999; the baffle-step form of Vanderkooy,
 * "A simple theory of cabinet edge diffraction", JAES 39, 1991, is its
 * special case of a thin baffle). For a point source and a receiver, with
 * the edge along z, cylindrical coordinates (r, theta, z) about it, theta
 * measured from the baffle's face into the fluid, the wedge's open angle
 * theta_w, nu = pi / theta_w:
 *     p_d = A (-nu / 4 pi) integral along the edge of beta(z) e^{-jk(m + l)} / (m l) dz
 *     beta = sum over the four phi = pi +- theta_S +- theta_R of
 *            sin(nu phi) / (cosh(nu eta) - cos(nu phi)),
 *     cosh(eta) = (m l + (z - z_S)(z - z_R)) / (r_S r_R),
 * m, l the distances from the source and the receiver to the edge point, A
 * the source's free-field amplitude (p = A e^{-jkr}/r). A piston of volume
 * velocity U on the face (theta_S = 0) is a source of A = j w rho U / (4 pi)
 * times its own directivity at grazing incidence, 2 J1(ka)/(ka); its direct
 * field is the baffled piston's (piston.h), which includes the face's
 * reflection. Near a zone boundary (the plane of the face beyond the edge)
 * the terms whose nu phi nears 0 or 2 pi peak at the apex point (the edge
 * point on the shortest path): over 1e-3 of the shorter distance about it
 * their integral is the closed form of the peak (Svensson & Calamia, Acta
 * Acustica 92, 2006); on the boundary itself the singular term is dropped
 * and the direct field halved, which keeps the total continuous.
 *
 * Baffles: a w x hgt rectangle centred at the origin, or a disc of radius r
 * (a polygon of 256 straight edges), in z = 0, the front face +z.
 * wedge: the edges' open angle, 2 pi for a thin plate, 3 pi/2 for the front
 * of a box (the box's sides then block the receivers behind them: a
 * receiver at theta > theta_w of an edge gets nothing from it; the box's
 * own back and the edges' second-order diffraction are not modelled).
 * Impedance: the infinite baffle's (the edges' effect on the load is not
 * modelled). */
#ifndef FLD_EDGE_H
#define FLD_EDGE_H
#include "field.h"
#include "piston.h"

enum { FLD_BAFFLE_RECT, FLD_BAFFLE_DISC };

typedef struct fld_baffle {
    int shape;              /* FLD_BAFFLE_RECT or FLD_BAFFLE_DISC */
    double w, hgt;          /* rectangle (m) */
    double r;               /* disc (m) */
    double wedge;           /* open angle at the edges (rad): 2 pi a thin plate, 3 pi / 2 a box's front */
} fld_baffle;

fld_model *fld_edge_new(const fld_baffle *b, const fld_piston *p, int n, fld_medium med, char *err, size_t errlen);

#endif
