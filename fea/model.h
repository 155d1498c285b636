/* A shell63 model: a key/value list (a .model card's, evaluated) read into
 * a mesh, materials, constraints, drive, radiating set and damping; built
 * into K and M; its modes and the 2x2 mobility of its two ports (coil and
 * radiating surface; the thesis's Z = F / u_mean, eq. 43, is one entry of
 * it), cached on disk under a hash of everything the result depends on.
 * Knows nothing of circuits. */
#ifndef FEA_MODEL_H
#define FEA_MODEL_H
#include <complex.h>
#include <stdint.h>
#include "../util/kv.h"
#include "harmonic.h"
#include "material.h"

#define FEA_VERSION "msspice-fea-10"   /* 10: block Lanczos's Gram-Schmidt in its own sums (their last digits); 9: modes by block Lanczos; 8: the ports' 2x2 mobility, static receptance and basis top */

enum { FEA_GEO_MICRO, FEA_GEO_DISC, FEA_GEO_RECT, FEA_GEO_MESH, FEA_GEO_RECTSPK, FEA_GEO_RACETRACK };
/* the coil's supports of the speaker geometries: the thesis's (its X and Y
 * held everywhere), at the gap only (it may rock), or none (the surround's) */
enum { FEA_SUPPORT_GUIDED, FEA_SUPPORT_GAP, FEA_SUPPORT_FREE };
enum { FEA_MODAL, FEA_DIRECT };

typedef struct fea_fixspec { char *group; unsigned dofs; ms_loc loc; } fea_fixspec;   /* group: owned */

/* The configuration as written: a name for messages, the card's location
 * (a relative mesh= path is relative to its file) and the key/values. */
typedef struct fea_card { const char *name; ms_loc loc; int n; const ms_kv *kv; } fea_card;

typedef struct fea_model {
    fea_card card;               /* kv: a copy owned by the model */
    int geometry;
    fea_microspeaker g;
    double a, lx, ly;
    double rcorner;             /* rectspeaker: the rim's corner radius (racetrack: ly/2) */
    int support;                /* FEA_SUPPORT_* (speaker geometries, without fix=) */
    double asym, asym_angle;    /* the drive's share times 1 + asym cos(phi - angle), angle in degrees */
    double ring;                /* disc: radius of the edge group "ring" (0: none) */
    int nc, nr, nx, ny;
    const char *meshfile;
    double scale;               /* mesh=: metres per file unit */
    int scale_given;
    fea_material mat[8];        /* 0 diaphragm, 1 coil, 2.. per-group materials (key.GROUP=) */
    fea_matspec spec[8];        /* what the card wrote for them (fea/material.h) */
    fea_visco visco;            /* the film's viscoelastic law (kind 0: none) */
    int nmat;
    struct { char *group; int reg; ms_loc loc; } gmat[6];   /* group names: owned, any length */
    int ngmat;
    fea_fixspec fix[16];
    int nfix;
    char *drive, *radiate;      /* owned */
    double force;
    fea_damping damp;
    int method, nmodes;
    int method_given;           /* the card chose it */
    int eigen_lanczos;          /* eigen=lanczos: ARPACK's single-vector Lanczos, not the block solver */
    double modes_factor;        /* modal: modes up to this times the top frequency */
    double ftop;                /* modal: the top frequency the basis is for, unless the sweep goes higher */
    int port_coil;              /* the one-port at the coil's velocity (1/Y_cc) instead of u_mean (1/Y_rc) */
    int modes_only;             /* set before the build: no impedance, so drive and radiate groups are
                                   optional where the card does not name them */
    int mesh_built;
    int no_damping;             /* a geometry other than the microspeaker without damping keys */
    int fix_none;               /* fix=none: a free body, as meant */
    /* told at the start of each phase of an impedance (mesh and matrices,
     * modes, response), for a progress line; NULL: nothing */
    void (*phase)(void *ctx, const char *what);
    void *phase_ctx;
    int procs;                  /* solver processes of the direct method: the run's threads (0: one) */
    /* built */
    int built, cm_started;
    cholmod_common cm;
    fea_mesh mesh;
    fea_system sys;
    fea_modes modes;
    double modes_fmax;          /* top frequency the modes were computed for */
} fea_model;

/* Read the card (errors at its key/value locations). 0 or errors. */
int fea_model_configure(fea_model *fm, const fea_card *card, ms_diag *dg);
/* A card value's checks, for every key reader: a warning where |value| is
 * outside lo..hi (the suggestion nearest typ, when typ > 0), and the note
 * naming the parameter a {name} value came from. */
void fea_kv_plausible(ms_diag *dg, const ms_kv *kv, const char *k, const char *model, const char *unit, double lo,
                      double hi, double typ);
void fea_kv_via_note(ms_diag *dg, const ms_kv *kv);
/* The radiating area of a configured model, from its mesh alone (the
 * matrices are not assembled): the area its Z(f) divides by. 0 or -1. */
int fea_model_area(fea_model *fm, ms_diag *dg, const ms_loc *loc, double *area);
/* A shell63 card's keys: the model's own table (*model) and the material
 * keys into material (room for max; fea_material_keys), for the listing of
 * msspice elements and the did-you-mean. The count of material keys. */
int fea_model_keys(const ms_ptable **model, ms_ptable *material, int max);
/* Whether the card writes key. */
int fea_card_has(const fea_card *card, const char *key);
/* A hash of everything the model's matrices and modes depend on: the card's
 * evaluated values and the mesh file's contents. */
uint64_t fea_model_key(const fea_model *fm);
/* Mesh and assemble. 0 or errors (at loc). */
int fea_model_build(fea_model *fm, ms_diag *dg, const ms_loc *loc);
/* n lowest modes (in fm->modes). */
int fea_model_modes(fea_model *fm, int n, double fmax, ms_diag *dg, const ms_loc *loc);
/* The two ports of a model: the drive set (the coil: a force F_c on it,
 * its mean velocity u_c, both with the drive's weights) and the radiating
 * surface (the resultant F_r of a uniform pressure on it, its area-weighted
 * mean normal velocity u_r):
 *   [u_c; u_r] = Y(f) [F_c; F_r],   Y = j w X,
 * y: 4 values a frequency, row-major (Y_cc, Y_cr, Y_rc, Y_rr; Y_cr = Y_rc);
 * x0: the static receptance X(0) likewise, NaN where the structure is not
 * held (a free body). The thesis's impedance (eq. 43) is 1/Y_rc. */
typedef struct fea_ports { double complex *y; double x0[4]; } fea_ports;
/* The mobility at each frequency into out->y (4 nf values, allocated by the
 * caller), and x0; uses and fills the disk cache in cache_dir (NULL: none).
 * Returns 0 (from the cache), 1 (computed) or -1 (reported). */
int fea_model_mobility(fea_model *fm, const double *f, int nf, const char *cache_dir, fea_ports *out, ms_diag *dg,
                       const ms_loc *loc);
/* 1 if the cache holds a whole entry for the model's mobility over f (so
 * that fea_model_mobility reads it, computing nothing), else 0. */
int fea_model_cached(const fea_model *fm, const double *f, int nf, const char *cache_dir);
/* The modal basis a sweep up to fmax has (modesfactor x the top
 * frequency, or nmodes=), computed unless the model has it. 0 or -1. */
int fea_model_sweep_modes(fea_model *fm, double fmax, ms_diag *dg, const ms_loc *loc);
/* The radiating surface's motion over a sweep, in the few vectors it is a
 * sum of: the displacement along z (the baffle's normal) of each basis
 * vector psi_b (the modes either port's load moves, then the two loads'
 * static residuals; fea_response_basis) at each node of the radiate=
 * group, with each vector's receptance h at each frequency, the ports'
 * loads as generalized forces on it (g: the coil's unit force F_c, the
 * surface's F_r, as fea_ports) and its velocities at the ports (w: the
 * weights of u_c and u_mean applied to it), so that
 *   x_z(node, f_k) = sum_b h[k nb + b] sum_j g[b nl + j] F_j uz[b nn + node],
 *   Y_ij(f_k)      = j w sum_b w[i nb + b] h[k nb + b] g[b nl + j]   (the ports' mobility).
 * The modal method only (the direct one keeps no basis). 0 or -1 (reported). */
typedef struct fea_surface {
    int nn;                      /* nodes of the radiating surface */
    double *xyz;                 /* 3 nn */
    int ne;
    int *conn;                   /* 4 ne, by the surface's own node numbers (-1: a triangle's fourth) */
    int nb, nl, nf;              /* basis vectors; loads (2: coil, surface); frequencies */
    double *uz;                  /* nb nn */
    double complex *h;           /* nf nb */
    double *g, *w;               /* nb nl; nl nb */
    double area;                 /* the radiating area u_mean is the mean over */
} fea_surface;
int fea_model_surface(fea_model *fm, const double *f, int nf, fea_surface *out, ms_diag *dg, const ms_loc *loc);
void fea_surface_free(fea_surface *sf);
void fea_model_free(fea_model *fm);

/* Exports: mode shapes as VTK (.vtu), the mesh and constraints as an
 * Abaqus/CalculiX .inp with a *FREQUENCY step for n modes. 0, -1 (not
 * written), or -2 for the .inp of a model with a material other than an
 * isotropic, elastic sheet (laminates, orthotropic or viscoelastic films). */
int fea_write_vtu(const fea_model *fm, const char *path);
int fea_write_inp(const fea_model *fm, const char *path, int nmodes);

#endif
