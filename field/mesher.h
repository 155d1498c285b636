/* Surface meshes of simple bodies with their radiators' patches as groups of
 * their own, for a target element size h (the BEM takes h from the
 * frequency). Every facet is flat (quads on the planar faces and between
 * the rings of the sphere and the cylinder, triangles where sizes change),
 * the mesh is closed and conforming, and a circular patch keeps its area:
 * its polygon of n sides has the radius a sqrt((2 pi / n) / sin(2 pi / n)).
 *
 * A planar face is a grid of quads of size about h; a patch on it is an
 * O-grid disc (a core square and four mapped blocks); the grid cells within
 * reach of the disc are taken out and the ring between them and the disc
 * triangulated (tri2d.h), with rings of points growing from the disc's edge
 * length to h. Patch i is group i + 1; the rest of the body group 0.
 *
 * Frames (field.h): the listening origin at the centre of the front face
 * (the box, the cylinder) or the front pole (the sphere), front axis +z.
 *   box       w (x) by hgt (y) by d (z): x in [-w/2, w/2], y in [-hgt/2, hgt/2], z in [-d, 0]
 *   cylinder  radius r, length l along z in [-l, 0]
 *   sphere    radius R, centre (0, 0, -R)
 * A patch's (x, y) is its centre from the face's centre in the face's own
 * axes, seen from outside: u = v x n with v = +y on the upright faces, -z on
 * the top and +z on the bottom (front: u = +x; back: u = -x; right (+x):
 * u = -z; left: u = +z; top and bottom: u = +x). */
#ifndef FLD_MESHER_H
#define FLD_MESHER_H
#include <stddef.h>
#include "mesh.h"
#include "sphere.h"

enum { FLD_FRONT, FLD_BACK, FLD_LEFT, FLD_RIGHT, FLD_TOP, FLD_BOTTOM };

typedef struct fld_patch {
    int face;               /* FLD_FRONT ... */
    double x, y;            /* centre from the face's centre (m) */
    double a;               /* radius (m) */
} fld_patch;

/* 0, or -1 with a message (a patch off its face, two patches overlapping) */
int fld_mesh_box(fld_mesh *m, double w, double hgt, double d, const fld_patch *p, int np, double h, char *err,
                 size_t errlen);
/* A box's face: its centre o and its axes U, V (seen from outside, above). */
void fld_box_face_frame(double w, double hgt, double d, int face, double o[3], double U[3], double V[3]);
/* patches on FLD_FRONT (z = 0) and FLD_BACK only */
int fld_mesh_cylinder(fld_mesh *m, double r, double l, const fld_patch *p, int np, double h, char *err,
                      size_t errlen);
/* caps about the z axis only (axis (0,0,1): the front pole, (0,0,-1) the back) */
int fld_mesh_sphere(fld_mesh *m, double R, const fld_cap *cap, int ncap, double h, char *err, size_t errlen);
/* Open plane meshes in z = 0 (normal +z), for the Rayleigh integral: a disc
 * of radius a (one group), and a w by hgt plate with patches on it (face
 * FLD_FRONT). */
int fld_mesh_disc(fld_mesh *m, double a, double h, int group);
int fld_mesh_plate(fld_mesh *m, double w, double hgt, const fld_patch *p, int np, double h, char *err, size_t errlen);

/* The polygon radius that gives a circle of radius a its area with n sides. */
double fld_polygon_radius(double a, int n);

#endif
