/* Surface meshes for the field solvers: nodes, flat 3- and 4-node facets
 * (nodes counter-clockwise about the facet's normal, which points into the
 * fluid), a group per facet (0: the rigid body; a radiator's patch its own
 * group). A plain struct, so that any reader (the FEA's Gmsh meshes) can
 * fill it. */
#ifndef FLD_MESH_H
#define FLD_MESH_H
#include <stddef.h>

typedef struct fld_mesh {
    int nn;
    double *xyz;            /* 3 nn */
    int ne;
    int *conn;              /* 4 ne; a triangle has conn[4e + 3] = -1 */
    int *group;             /* ne */
    int cap_n, cap_e;
} fld_mesh;

void fld_mesh_free(fld_mesh *m);
int fld_mesh_add_node(fld_mesh *m, double x, double y, double z);
int fld_mesh_add_facet(fld_mesh *m, int a, int b, int c, int d, int group);   /* d = -1: triangle */
/* Merge nodes closer than tol (the seams of meshes built face by face);
 * facets keep their order. */
void fld_mesh_merge_nodes(fld_mesh *m, double tol);
/* Append every facet of b to a (nodes copied; groups kept). */
void fld_mesh_append(fld_mesh *a, const fld_mesh *b);

/* Geometry of facet e: centroid (of the area), unit normal, area, size (its
 * longest edge). */
typedef struct fld_facet {
    int nv;                 /* 3 or 4 */
    double v[4][3];
    double c[3], n[3], area, size;
} fld_facet;
void fld_mesh_facet(const fld_mesh *m, int e, fld_facet *f);
double fld_mesh_group_area(const fld_mesh *m, int group);

/* A closed surface: every edge in exactly two facets, traversed in opposite
 * directions by them (consistent orientation), enclosing a positive volume
 * (normals outward), every quad flat to 1e-6 of its size, no facet of zero
 * area. 0, or -1 with a message naming the facet or edge. */
int fld_mesh_check_closed(const fld_mesh *m, char *err, size_t errlen);
/* Facets flat and of positive area only (an open surface: a baffle). */
int fld_mesh_check_facets(const fld_mesh *m, char *err, size_t errlen);
/* Volume enclosed (divergence theorem over the facets). */
double fld_mesh_volume(const fld_mesh *m);

/* Element size against the wavelength: the largest facet size (longest
 * edge) h, the facet that has it, and the highest frequency at which the
 * mesh still has per_lambda facets per wavelength: c / (per_lambda h). */
double fld_mesh_max_size(const fld_mesh *m, int *facet);
double fld_mesh_fmax(const fld_mesh *m, double c, double per_lambda);
/* 0 if the mesh has per_lambda facets per wavelength at f; else 1 and a
 * message with the numbers: the largest facet, the wavelength, the facets per
 * wavelength it gives, the size needed and the highest frequency it serves. */
int fld_mesh_check_freq(const fld_mesh *m, double f, double c, double per_lambda, char *msg, size_t len);

#endif
