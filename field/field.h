/* Sound fields of radiators on a body: the interface every solver shares.
 *
 * A model is a body (a sphere, an infinite baffle, a closed surface mesh, a
 * flat baffle with edges) with n sources on it: pistons, caps, or surface
 * groups with a normal-velocity field. Solving it at one frequency gives a
 * solution from which, by post-processing alone:
 *   - the radiation impedance matrix Z (fld_z),
 *   - the pressure at any points (fld_pressure) or in any far-field
 *     directions (fld_far), per unit amplitude of each source,
 *   - the power and directivity index of any complex combination of the
 *     sources (fld_power, fld_power_far, fld_di).
 * The solvers know nothing of circuits: a source's amplitude is a number the
 * caller scales by (the volume velocity the circuit computes).
 *
 * Conventions (every solver):
 *   - Time dependence e^{jwt}; outgoing waves e^{-jkr}/r; k = w/c.
 *   - Phasors are peak amplitudes: power = 1/2 Re(p v*), SPL from |p|/sqrt 2.
 *   - Frame: the listening origin (the centre of the front face of a box or
 *     a cylinder, the front pole of a sphere, the centre of coordinates of a
 *     baffle or a mesh) at (0,0,0); the front axis +z; x horizontal, y
 *     vertical. A listening point at distance r, angle theta from the front
 *     axis, in the plane phi (0 horizontal, 90 vertical) is
 *     r (sin theta cos phi, sin theta sin phi, cos theta) (fld_point).
 *   - A source's velocity field v_i (normal velocity, positive out of the
 *     body into the fluid) is given per unit amplitude. A piston or cap has
 *     amplitude = its volume velocity (m^3/s): v_i = 1/S_i on its surface. A
 *     velocity shape (nodal values) has whatever amplitude its values are
 *     scaled to.
 *   - Z[i n + j] = integral over the surface of conj(v_i) p_j dS, p_j the
 *     pressure of source j at unit amplitude, every other source at rest
 *     (rigid). For pistons and caps this is the mean pressure over piston
 *     i per unit volume velocity of piston j: the acoustic impedance,
 *     Pa s/m^3, self terms on the diagonal, mutual terms off it; symmetric
 *     (reciprocity). For real velocity shapes of unit velocity amplitude it
 *     is the modal (mechanical) radiation impedance, N s/m.
 *   - The power of amplitudes a is 1/2 Re(a^H Z a), W.
 *   - fld_pressure: p[q n + j], pressure at point q per unit amplitude of
 *     source j (Pa per m^3/s for a piston); fld_far: r e^{jkr} p as r goes to
 *     infinity along direction q, the origin as phase reference (Pa m per
 *     unit amplitude).
 *
 * A solution is independent of every other: solving frequencies on several
 * threads at once gives the same numbers as solving them one by one. One
 * solution serves one thread at a time (some compute Z when first asked). */
#ifndef FLD_FIELD_H
#define FLD_FIELD_H
#include <complex.h>
#include <stddef.h>

typedef struct fld_medium {
    double rho, c;          /* density (kg/m^3) and speed of sound (m/s) */
} fld_medium;

typedef struct fld_model fld_model;
typedef struct fld_sol fld_sol;

/* What a solver provides (the other fields of fld_model are common). */
typedef struct fld_model_ops {
    fld_sol *(*solve)(const fld_model *m, double f, char *err, size_t errlen);
    void (*free)(fld_model *m);
    /* a solution from the bytes its save gave (NULL: the solver's solutions are not kept as bytes) */
    fld_sol *(*load)(const fld_model *m, double f, const void *b, size_t n, int borrow, char *err, size_t errlen);
    /* what the model built for its solutions (NULL: nothing worth keeping) */
    size_t (*save_built)(const fld_model *m, void *b);
    int (*load_built)(fld_model *m, const void *b, size_t n, int threads, char *err, size_t errlen);
} fld_model_ops;

typedef struct fld_sol_ops {
    void (*z)(const fld_sol *s, double complex *Z);
    /* 0, or -1 with a message when a point is inside the body */
    int (*pressure)(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen);
    void (*far)(const fld_sol *s, int nd, const double *dir, double complex *p);
    void (*free)(fld_sol *s);
    size_t (*save)(const fld_sol *s, void *b);   /* its bytes into b (NULL: their count only) */
} fld_sol_ops;

struct fld_model {
    const fld_model_ops *ops;
    fld_medium med;
    int nsrc;
    int half_space;         /* 1: an infinite baffle in z = 0, the field in z > 0 */
    double radius;          /* the body's extent about the origin (m): the far-field quadrature's order */
};

struct fld_sol {
    const fld_sol_ops *ops;
    const fld_model *model;
    double f, k, omega;
};

/* For the solvers: a solution's common part at frequency f. */
void fld_sol_init(fld_sol *s, const fld_sol_ops *ops, const fld_model *m, double f);

/* One frequency (f > 0): NULL with a message on failure. */
fld_sol *fld_solve(const fld_model *m, double f, char *err, size_t errlen);
void fld_sol_free(fld_sol *s);
void fld_model_free(fld_model *m);

/* A solution as bytes, for a cache between runs: only the solvers whose
 * solution is costly and not the model's closed form keep one (the BEM: its
 * surface pressures and the mesh level they are on); fld_can_save says
 * which. fld_sol_save writes the bytes into b (NULL: returns their count
 * only); fld_sol_load makes, for the same model (rebuilt from the same
 * inputs) and f, a solution that gives the same numbers bit for bit, or NULL
 * with a message when the bytes are not one of this model's. borrow: the
 * bytes (16-byte aligned) stay, unchanged, until the solution is freed, and
 * it may use them in place rather than copy them (a mapped cache entry). */
int fld_can_save(const fld_model *m);
size_t fld_sol_save(const fld_sol *s, void *b);
fld_sol *fld_sol_load(const fld_model *m, double f, const void *b, size_t n, int borrow, char *err, size_t errlen);
/* What a model builds for its solutions as they need it (the BEM body's
 * meshes, one a level: nodes, facets, groups), as bytes kept beside its
 * solutions, so that a model rebuilt from the same inputs takes them instead
 * of building them again (the facets, and every number from them, the same
 * bit for bit). fld_model_save_built: the bytes into b (NULL: their count;
 * 0: nothing kept); fld_model_load_built: 0, or -1 with a message when the
 * bytes are not such a model's (nothing taken), on up to threads threads. */
size_t fld_model_save_built(const fld_model *m, void *b);
int fld_model_load_built(fld_model *m, const void *b, size_t n, int threads, char *err, size_t errlen);

/* Z: nsrc x nsrc, row-major (see the conventions above). */
void fld_z(const fld_sol *s, double complex *Z);
/* p[q nsrc + j] at np points xyz[3 q..]: 0, or -1 with a message. */
int fld_pressure(const fld_sol *s, int np, const double *xyz, double complex *p, char *err, size_t errlen);
/* far field along nd directions (normalised here; need not be unit) */
void fld_far(const fld_sol *s, int nd, const double *dir, double complex *p);

/* The point at r, theta (degrees from the front axis), phi (degrees: the plane). */
void fld_point(double r, double theta_deg, double phi_deg, double xyz[3]);

/* Power of the combination a (nsrc amplitudes): 1/2 Re(a^H Z a), W. */
double fld_power(const fld_sol *s, const double complex *a);
/* The same from the far field: 1/(2 rho c) times the integral of |sum a_j F_j|^2
 * over the sphere (the front hemisphere of a baffle), by Gauss-Legendre in
 * cos(theta) (nt points) times the trapezoidal rule in phi (2 nt points):
 * exact for a far field of angular bandwidth below nt. nt = 0: chosen from
 * k times the model's radius (nt = k radius + 12). */
double fld_power_far(const fld_sol *s, const double complex *a, int nt);
/* Directivity index (dB) of a along dir for a radiated power P (W):
 * 10 log10(4 pi |sum a_j F_j(dir)|^2 / (2 rho c P)). */
double fld_di(const fld_sol *s, const double complex *a, const double dir[3], double P);

/* A sweep: every frequency solved (threads > 1: on that many threads, each
 * taking whole frequencies, the most expensive first); each(s, k, ctx) is
 * called once per frequency f[k], on the thread that solved it, and copies
 * out what the caller needs. Results do not depend on the thread count.
 * 0, or -1 with the message of the lowest failing frequency index. */
int fld_sweep(const fld_model *m, const double *f, int nf, int threads,
              void (*each)(const fld_sol *s, int k, void *ctx), void *ctx, char *err, size_t errlen);
/* The same, keeping every solution: keep[k] (nf of them, the caller frees
 * each with fld_sol_free; NULL where frequency k failed). each may be NULL. */
int fld_sweep_keep(const fld_model *m, const double *f, int nf, int threads,
                   void (*each)(const fld_sol *s, int k, void *ctx), void *ctx, fld_sol **keep, char *err,
                   size_t errlen);

/* Gauss-Legendre nodes and weights on [-1, 1] (Newton on the recurrence). */
void fld_gauss_legendre(int n, double *x, double *w);

#endif
