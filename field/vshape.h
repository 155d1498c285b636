/* A velocity field given on a flat mesh of its own (an FEA diaphragm's
 * surface projected on its plane), to be laid on a surface group of a BEM
 * mesh: the group's facets take, at each of their quadrature points x, the
 * shapes' values at (u, v) = ((x - o).U, (x - o).V), times the cosine
 * between the facet's normal and the shape's axis U x V. The shapes are
 * axial velocities, so that the normal velocity on a curved group (a cap of
 * a sphere) carries the same volume velocity as the flat field: its flux
 * through the plane. A point outside the shape's facets within `reach` of
 * their edges (the group's polygonal rim past the field's) takes the value
 * at the nearest point of an edge; farther out (a group larger than the
 * field) none. Values are
 * interpolated linearly on triangles, a quadrilateral split along its
 * diagonal 0-2; a group's velocities are scaled to the field's own area
 * over the part of the group the field covers (below). */
#ifndef FLD_VSHAPE_H
#define FLD_VSHAPE_H

typedef struct fld_vshape {
    int nn;
    double *uv;             /* 2 nn */
    int ne;
    int *conn;              /* 4 ne (-1 fourth: a triangle) */
    int nb;                 /* shapes */
    double *val;            /* nb nn */
    double o[3], U[3], V[3];/* the frame: U and V orthonormal */
    int group;              /* the BEM mesh's group it lies on */
    double reach;           /* how far past its facets a point takes its nearest edge's value (m) */
    /* the field's own area (its facets'), > 0: the group's velocities scaled
     * by it over the group's area projected on the plane, so that the field
     * carries its own volume velocity through a faceted curved group (a
     * cap: its polygons' area is the sphere's cap's less the faceting) as
     * a piston's 1/S does; 0: unscaled */
    double area;
} fld_vshape;

/* a deep copy into *out; free with fld_vshape_free */
void fld_vshape_copy(fld_vshape *out, const fld_vshape *in);
void fld_vshape_free(fld_vshape *s);
/* the nb axial values at the point x (3-D, in the frame's plane or near
 * it): 1, or 0 where x is off the field (out all 0) */
int fld_vshape_at(const fld_vshape *s, const double x[3], double *out);
/* the cosine between a unit normal n and the shape's axis */
double fld_vshape_cos(const fld_vshape *s, const double n[3]);

#endif
