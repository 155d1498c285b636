/* Shell meshes: nodes, 3- and 4-node facets with a region (material) each,
 * and named sets (nodes, elements, edges) that constraints, loads and the
 * radiating surface refer to. Built by the parametric builders here or read
 * from Gmsh files (gmsh.c). */
#ifndef FEA_MESH_H
#define FEA_MESH_H

enum { FEA_SET_NODES, FEA_SET_ELEMS, FEA_SET_EDGES };

typedef struct fea_set {
    char *name;
    int kind;               /* FEA_SET_* */
    int n;                  /* items: nodes, elements, or node pairs (2n ints) */
    int *items;
} fea_set;

typedef struct fea_mesh {
    int nn;
    double *xyz;            /* 3 nn */
    int ne;
    int *conn;              /* 4 ne; a triangle has conn[3] = -1 */
    int *reg;               /* region (material index) per element */
    int nset, cap_set;
    fea_set **set;          /* each allocated alone: a set stays where it is as others are added */
    int cap_n, cap_e;
    /* read from a file: physical groups without a name (dimension, tag, items
     * in it), which no key can name, and the higher-order elements read by
     * their corner nodes */
    struct { int dim, tag, n; } unnamed[16];
    int nunnamed, nhigh;
} fea_mesh;

void fea_mesh_free(fea_mesh *m);
int  fea_mesh_add_node(fea_mesh *m, double x, double y, double z);
int  fea_mesh_add_elem(fea_mesh *m, int a, int b, int c, int d, int reg);   /* d = -1: triangle */
fea_set *fea_mesh_add_set(fea_mesh *m, const char *name, int kind);
void fea_set_push(fea_set *s, int v);
const fea_set *fea_mesh_find_set(const fea_mesh *m, const char *name);
/* Merge nodes closer than tol (seams of revolved and blocked meshes). */
void fea_mesh_merge_nodes(fea_mesh *m, double tol);
/* Nodes of any set kind, sorted and unique; returns the count (*out malloc'ed). */
int  fea_set_nodes(const fea_mesh *m, const fea_set *s, int **out);

/* A voice coil's wall hanging from the closed line (px, py) at z = 0, ns
 * points round, hvc high in ncoil divisions (region 1, outward normals;
 * its elements into wall when not NULL), and the sets drive (the edges of
 * its free edge), coil (its nodes), gap (its free edge's nodes). */
void fea_mesh_coil(fea_mesh *m, const double *px, const double *py, int ns, double hvc, int ncoil, fea_set *wall);
/* The box of the nodes the elements use. */
void fea_mesh_bbox(const fea_mesh *m, double lo[3], double hi[3]);

/* Neighbouring normals agree (see mesh.c). 0, or -1 with *bad set. */
int  fea_mesh_check_orientation(const fea_mesh *m, int *bad);

/* Builders (SI units). */
typedef struct fea_microspeaker {
    double R, t, H, h, d, rc, hvc;     /* Table 3 geometry; rc = 0: R - d */
    int ncorr;                          /* radial corrugations in the roll */
    double corr_depth;
    int nc, ndome, nroll, ncoil;        /* mesh: core cells per side (sectors = 4 nc), radial divisions */
    int ncirc;                          /* points around the roll and the coil: 4 nc 2^k (0: 4 nc) */
} fea_microspeaker;

/* Disc of radius a in the plane z = 0, O-grid: a core of nc x nc quads and
 * four mapped blocks of nc x nr quads; sets "edge" (boundary nodes), "all". */
/* A flat disc of radius a (O-grid, nc core cells, nr radial divisions);
 * ring > 0: the O-grid up to that radius, then rings of quads out to a, so
 * that the circle at r = ring is an edge group "ring" (a voice-coil drive). */
void fea_build_disc(fea_mesh *m, double a, int nc, int nr, double ring);
/* Rectangle lx x ly, nx x ny quads; set "edge" (boundary nodes), "all". */
void fea_build_rect(fea_mesh *m, double lx, double ly, int nx, int ny);
/* Microspeaker diaphragm (dome + roll, region 0) and voice-coil cylinder
 * (region 1); sets "rim", "coil" (nodes), "gap" (the nodes of the coil's
 * free edge), "drive" (edges of the coil's free edge), "diaphragm"
 * (elements). With ncirc > 4 nc the dome's outer rings
 * double the points around, one ring of triangles at a time, so that a
 * corrugated roll can have many points around without a core of ncirc^2
 * cells. */
void fea_build_microspeaker(fea_mesh *m, const fea_microspeaker *g);

/* Rectangular and racetrack microspeakers (fea/racetrack.c): the rim a
 * rectangle lx x ly with corners rounded to rcorner (a racetrack:
 * rcorner = ly/2), the coil line it offset inwards by d (rcorner > d); a
 * dome of height H (0: a flat plate) inside the coil line, a surround of
 * height h across d, a coil wall of height hvc; ncirc points round, ndome,
 * nroll and ncoil divisions. Sets as the microspeaker's (rim, coil, gap,
 * drive, diaphragm) and the surfaces dome, surround, coilwall. */
typedef struct fea_rectspeaker {
    double lx, ly, rcorner, d, H, h, hvc;
    int ncirc, ndome, nroll, ncoil;
} fea_rectspeaker;
void fea_build_rectspeaker(fea_mesh *m, const fea_rectspeaker *g);

#endif
