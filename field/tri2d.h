/* Triangulation of a plane polygon with holes: ear clipping after bridging
 * each hole to the outer boundary (Eberly, "Triangulation by ear clipping",
 * 2002), Lawson's flips to the constrained Delaunay triangulation (the
 * boundary edges kept), and Steiner points inserted one at a time with the
 * same flips (de Berg et al., Computational Geometry, 9.3). The surface
 * meshers fill the ring between a circular patch and the grid cells around
 * it with it. */
#ifndef FLD_TRI2D_H
#define FLD_TRI2D_H

typedef struct fld_tri2d fld_tri2d;

/* Points xy[2 i] (the triangulation keeps a copy; inserted points get the
 * next ids); loops of point ids: loop 0 the outer boundary, the rest holes,
 * in either orientation. NULL when the polygon cannot be triangulated
 * (self-touching or degenerate). */
fld_tri2d *fld_tri2d_new(const double *xy, int np, const int *const *loop, const int *len, int nloops);
/* Insert a point strictly inside the region, at least dmin from every
 * point and boundary edge: its id, or -1 (refused). */
int fld_tri2d_insert(fld_tri2d *t, double x, double y, double dmin);
/* Insert points (at least dmin from every point and boundary edge) until no
 * triangle has an edge longer than lmax, or no more fit. */
void fld_tri2d_refine(fld_tri2d *t, double lmax, double dmin);
int fld_tri2d_ntri(const fld_tri2d *t);
const int *fld_tri2d_tri(const fld_tri2d *t, int i);      /* 3 ids, counter-clockwise */
int fld_tri2d_npoints(const fld_tri2d *t);
const double *fld_tri2d_point(const fld_tri2d *t, int id);
void fld_tri2d_free(fld_tri2d *t);

#endif
