/* A configured shell63 model built and solved: its mesh and matrices,
 * modes, the ports' mobility (through the disk cache, fea/cache.h) and the
 * radiating surface's motion. The card is read in fea/config.c, the
 * exports are fea/export.c. */
#include "model.h"
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <dlfcn.h>
#include "cache.h"
#include "check.h"
#include "gmsh.h"
#include "picture.h"
#include "ports.h"
#include "../util/diskcache.h"
#include "../util/hash.h"
#include "../util/path.h"
#include "../util/xalloc.h"
#include "../util/sivalue.h"
#include "../util/units.h"
#include "../util/strdist.h"
/* ---- build -------------------------------------------------------------- */

static const fea_set *need_set(fea_model *fm, const char *name, ms_diag *dg, const ms_loc *loc, const char *what)
{
    const fea_set *s = fea_mesh_find_set(&fm->mesh, name);
    if (!s) {
        char have[400] = "";
        for (int i = 0; i < fm->mesh.nset; i++) {
            size_t l = strlen(have);
            snprintf(have + l, sizeof have - l, "%s%s", i ? ", " : "", fm->mesh.set[i]->name);
        }
        char unn[300] = "";
        for (int i = 0; i < fm->mesh.nunnamed; i++) {
            static const char *const dim[] = {"point", "curve", "surface", "volume"};
            size_t l = strlen(unn);
            snprintf(unn + l, sizeof unn - l, "%sphysical %s %d", i ? ", " : "; unnamed: ",
                     dim[fm->mesh.unnamed[i].dim & 3], fm->mesh.unnamed[i].tag);
        }
        if (unn[0]) {
            size_t l = strlen(unn);
            snprintf(unn + l, sizeof unn - l, ", which no key can name: name them in Gmsh, as Physical "
                     "Curve(\"%s\") = {...} or Physical Surface(\"%s\") = {...}", name, name);
        }
        ms_error(dg, loc, "model '%s': no group '%s' for %s in the mesh (groups: %s%s)", fm->card.name, name, what,
                 have[0] ? have : "none", unn);
    }
    return s;
}

/* A threaded BLAS (OpenBLAS, when it is the system's libblas) sums in an
 * order that depends on its thread count; one BLAS thread keeps the FEA's
 * results identical for any OMP_NUM_THREADS (the frequency points carry
 * the parallelism). */
static void blas_single_thread(void)
{
    void (*set)(int) = (void (*)(int))dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
    if (set) set(1);
}

/* Each group's material onto its elements; two groups that both give one
 * to an element are an error. */
static int group_materials(fea_model *fm, ms_diag *dg)
{
    int *owner = ms_xmalloc(sizeof(int) * (size_t)(fm->mesh.ne ? fm->mesh.ne : 1)), rc = 0;
    for (int e = 0; e < fm->mesh.ne; e++) owner[e] = -1;
    for (int g = 0; g < fm->ngmat && !rc; g++) {
        const fea_set *gs = need_set(fm, fm->gmat[g].group, dg, &fm->gmat[g].loc, "a material");
        if (!gs) { rc = -1; break; }
        if (gs->kind != FEA_SET_ELEMS) {
            ms_error(dg, &fm->gmat[g].loc, "model '%s': group '%s' is not a surface group", fm->card.name, fm->gmat[g].group);
            rc = -1;
            break;
        }
        int shared = 0, other = -1;
        for (int i = 0; i < gs->n; i++) {
            int e = gs->items[i];
            if (owner[e] >= 0 && owner[e] != g) { shared++; other = owner[e]; }
            owner[e] = g;
            fm->mesh.reg[e] = fm->gmat[g].reg;
        }
        if (shared) {
            ms_error(dg, &fm->gmat[g].loc, "model '%s': groups '%s' and '%s' share %d elements and each gives them a "
                     "material of its own: one material an element (make the groups apart, or give the shared part "
                     "a group of its own)", fm->card.name, fm->gmat[other].group, fm->gmat[g].group, shared);
            rc = -1;
        }
    }
    ms_free(owner);
    return rc;
}

/* The mesh of the card (built once): scaled, checked (duplicates, span,
 * orientation), each group's material on its elements. */
static int build_mesh(fea_model *fm, ms_diag *dg, const ms_loc *loc)
{
    if (fm->mesh_built) return 0;
    char err[512];
    switch (fm->geometry) {
    case FEA_GEO_MICRO: fea_build_microspeaker(&fm->mesh, &fm->g); break;
    case FEA_GEO_DISC: fea_build_disc(&fm->mesh, fm->a, fm->nc, fm->nr, fm->ring); break;
    case FEA_GEO_RECT: fea_build_rect(&fm->mesh, fm->lx, fm->ly, fm->nx, fm->ny); break;
    case FEA_GEO_RECTSPK:
    case FEA_GEO_RACETRACK: {
        fea_rectspeaker rs = {fm->lx, fm->ly, fm->rcorner, fm->g.d, fm->g.H, fm->g.h, fm->g.hvc,
                              fm->g.ncirc, fm->g.ndome, fm->g.nroll, fm->g.ncoil};
        fea_build_rectspeaker(&fm->mesh, &rs);
        break;
    }
    default:
        if (fea_gmsh_read(fm->meshfile, &fm->mesh, err, sizeof err)) {
            ms_error(dg, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
    }
    if (fm->mesh.ne == 0) { ms_error(dg, loc, "model '%s': the mesh has no shell elements", fm->card.name); return -1; }
    if (fm->geometry == FEA_GEO_MESH) {
        for (int i = 0; i < 3 * fm->mesh.nn; i++) fm->mesh.xyz[i] *= fm->scale;
        if (fm->mesh.nhigh)
            ms_note(dg, loc, "model '%s': %d higher-order elements of the mesh are read by their corner nodes (the shell "
                    "is a flat 3- or 4-node facet: a curved mesh's facets follow its corners)", fm->card.name,
                    fm->mesh.nhigh);
    }
    for (int e = 0; e < fm->mesh.ne; e++) {   /* every element a shell before anything is measured on them */
        double x[4][3];
        int nn = fm->mesh.conn[4 * e + 3] < 0 ? 3 : 4;
        for (int k = 0; k < nn; k++) memcpy(x[k], fm->mesh.xyz + 3 * fm->mesh.conn[4 * e + k], sizeof x[k]);
        fea_frame fr;
        int r = fea_shell_frame((const double (*)[3])x, nn, &fr);
        if (r) {
            ms_error(dg, loc, "model '%s': element %d is %s", fm->card.name, e + 1,
                     r == -2 ? "inverted or not convex" : "degenerate (zero area or collinear nodes)");
            return -1;
        }
    }
    if (fea_check_duplicates(fm, dg, loc) || fea_check_extent(fm, dg, loc)) return -1;
    int bad = 0, orient = fea_mesh_check_orientation(&fm->mesh, &bad);
    if (orient) {
        ms_error(dg, loc, "model '%s': element %d's normal is flipped against its neighbours (a flipped normal "
                 "reverses its pressure and its share of the mean velocity)", fm->card.name, bad + 1);
        return -1;
    }
    if (group_materials(fm, dg)) return -1;
    fm->mesh_built = 1;
    return 0;
}

int fea_model_area(fea_model *fm, ms_diag *dg, const ms_loc *loc, double *area)
{
    if (build_mesh(fm, dg, loc)) return -1;
    const fea_set *rad = need_set(fm, fm->radiate, dg, loc, "radiate=");
    if (!rad) return -1;
    if (rad->kind != FEA_SET_ELEMS) {
        ms_error(dg, loc, "model '%s': radiate=%s must be a surface group", fm->card.name, fm->radiate);
        return -1;
    }
    *area = fea_set_area(&fm->mesh, rad);
    return 0;
}

/* CHOLMOD's report of an error: out of memory ends the run as any
 * allocation does, so no constructor of it returns NULL but for bad
 * arguments; other statuses (not positive definite) are read by the caller. */
static void cholmod_failed(int status, const char *file, int line, const char *message)
{
    (void)file, (void)line, (void)message;
    if (status == CHOLMOD_OUT_OF_MEMORY || status == CHOLMOD_TOO_LARGE) ms_oom();
}

/* The mesh's warped elements: said whenever its impedance is used, from the
 * build or from the cache entry, which keeps the count. */
static void warn_warped(const fea_model *fm, int nwarp, ms_diag *dg, const ms_loc *loc)
{
    if (nwarp) ms_warning(dg, loc, "model '%s': %d elements are warped more than 5 %%", fm->card.name, nwarp);
}

int fea_model_build(fea_model *fm, ms_diag *dg, const ms_loc *loc)
{
    if (fm->built) return 0;
    blas_single_thread();
    if (!fm->cm_started) {
        cholmod_start(&fm->cm);
        fm->cm_started = 1;
        /* AMD alone: on shell meshes of this size it orders as well as METIS, far faster */
        fm->cm.nmethods = 1;
        fm->cm.method[0].ordering = CHOLMOD_AMD;
        fm->cm.postorder = 1;
    }
    fm->cm.print = 0;
    fm->cm.error_handler = cholmod_failed;
    if (build_mesh(fm, dg, loc)) return -1;
    int bad = 0;
    fea_fix fx[16];
    for (int i = 0; i < fm->nfix; i++) {
        fx[i].set = need_set(fm, fm->fix[i].group, dg, &fm->fix[i].loc, "fix=");
        fx[i].dofs = fm->fix[i].dofs;
        if (!fx[i].set) return -1;
    }
    /* modes alone need neither a drive nor a radiating set: a default group
     * the mesh lacks is left out then; a group the card names must exist */
    int skip_drive = fm->modes_only && !fea_card_has(&fm->card, "drive") && !fea_mesh_find_set(&fm->mesh, fm->drive);
    int skip_rad = fm->modes_only && !fea_card_has(&fm->card, "radiate") && !fea_mesh_find_set(&fm->mesh, fm->radiate);
    const fea_set *drive = skip_drive ? NULL : need_set(fm, fm->drive, dg, loc, "drive=");
    const fea_set *rad = skip_rad ? NULL : need_set(fm, fm->radiate, dg, loc, "radiate=");
    if ((!drive && !skip_drive) || (!rad && !skip_rad)) return -1;
    if (rad && rad->kind != FEA_SET_ELEMS) {
        ms_error(dg, loc, "model '%s': radiate=%s must be a surface group", fm->card.name, fm->radiate);
        return -1;
    }
    if (fea_check_drive(fm, drive, rad, dg, loc)) return -1;
    fm->nmat = 2 + fm->ngmat;
    int r = fea_assemble(&fm->mesh, fm->mat, fm->nmat, fx, fm->nfix, drive, fm->force, rad, &fm->cm, &fm->sys, &bad);
    if (r) {
        ms_error(dg, loc, "model '%s': element %d is %s", fm->card.name, bad + 1,
                 r == -2 ? "inverted or not convex" : "degenerate (zero area or collinear nodes)");
        return -1;
    }
    fm->sys.lanczos = fm->eigen_lanczos;
    const char *ser = getenv("MSSPICE_FEA_SERIAL");
    fm->sys.serial = ser && atoi(ser) > 0;
    if (fm->asym != 0) fea_drive_vector(&fm->mesh, drive, fm->force, fm->asym, fm->asym_angle * M_PI / 180, &fm->sys);
    warn_warped(fm, fm->sys.nwarp, dg, loc);
    fm->built = 1;
    return 0;
}

#define MAX_MODES 1500   /* the modal basis: beyond it the direct method is the cheaper one */

int fea_model_modes(fea_model *fm, int n, double fmax, ms_diag *dg, const ms_loc *loc)
{
    char err[256];
    fea_modes_free(&fm->modes);
    double sigma = -pow(2 * M_PI * 1.0, 2);   /* 1 Hz below zero: safe for rigid-body modes */
    if (fmax > 0 && fm->sys.n <= FEA_DENSE_ALL) {
        /* a small model: all its modes densely, then those below fmax and two
         * more, as the count below would choose them (and whether or not it
         * could: the same basis every time) */
        if (fea_eigen(&fm->sys, fm->sys.n, sigma, &fm->modes, err, sizeof err)) {
            ms_error(dg, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
        int k = 0;
        while (k < fm->modes.n && fm->modes.lambda[k] < pow(2 * M_PI * fmax, 2)) k++;
        if (k + 2 < fm->modes.n) fm->modes.n = k + 2;
        fm->modes_fmax = fmax;
        return 0;
    }
    int below = -1;
    if (fmax > 0) {
        /* exactly the modes below fmax, counted by the inertia of K - (2 pi fmax)^2 M, and two past it; the
         * extrapolation below only where the count fails (fmax on an eigenvalue, to rounding) */
        fea_count cnt;
        below = fea_count_start(&fm->sys, pow(2 * M_PI * fmax, 2), &cnt);
        if (below == 0) {
            /* the factor of K - sigma M while the count's process factors on
             * the other core; a failure here is the eigensolver's to report */
            if (!fm->sys.serial) fea_shift_factor(&fm->sys, sigma, err, sizeof err);
            below = fea_count_finish(&cnt);
        }
        if (below == -2) {
            ms_error(dg, loc, "model '%s': counting its modes below %.6g Hz (the inertia of MUMPS's LDL' of "
                     "K - w^2 M) failed", fm->card.name, fmax);
            return -1;
        }
        if (below >= 0) n = below + 2;
        if (n > fm->sys.n - 1) n = fm->sys.n - 1;
    }
    for (;;) {
        if (fea_eigen(&fm->sys, n, sigma, &fm->modes, err, sizeof err)) {
            ms_error(dg, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
        if (fmax > 0 && below >= 0 && !fm->sys.lanczos) {
            /* the block solver's modes below fmax are the count's, or ARPACK's are taken */
            int k = 0;
            while (k < fm->modes.n && fm->modes.lambda[k] < pow(2 * M_PI * fmax, 2)) k++;
            if (k != below) {
                fea_modes_free(&fm->modes);
                fm->sys.lanczos = 1;
                int r = fea_eigen(&fm->sys, n, sigma, &fm->modes, err, sizeof err);
                fm->sys.lanczos = fm->eigen_lanczos;
                if (r) { ms_error(dg, loc, "model '%s': %s", fm->card.name, err); return -1; }
            }
        }
        double top = fm->modes.n ? sqrt(fabs(fm->modes.lambda[fm->modes.n - 1])) / (2 * M_PI) : 0;
        if (fmax <= 0 || top >= fmax || n >= fm->sys.n - 1) break;
        if (n >= MAX_MODES) {   /* a sum cut short would be silently wrong near the top of the sweep */
            ms_error(dg, loc, "model '%s': %d modes reach %.6g Hz only, below the %.6g Hz the modal sum needs, and more "
                     "than %d modes are not computed: use method=direct, or a coarser mesh", fm->card.name, fm->modes.n,
                     top, fmax, MAX_MODES);
            fea_modes_free(&fm->modes);
            return -1;
        }
        /* size the next (normally last) run from the modes found so far; a
         * curved shell's mode count grows faster than linearly with frequency,
         * so extrapolate quadratically (an overshoot costs less than a rerun) */
        double ratio = fmax / (top > 0 ? top : 1);
        int want = (int)ceil(1.1 * n * ratio * ratio) + 8;
        if (want <= n) want = n + 8;
        n = want > fm->sys.n - 1 ? fm->sys.n - 1 : want;
        if (n > MAX_MODES) n = MAX_MODES;
        fea_modes_free(&fm->modes);
    }
    fm->modes_fmax = fmax;
    return 0;
}


static int mobility(fea_model *fm, const double *f, int nf, const char *path, uint64_t key,
                    const ms_bytes *ck, fea_ports *out, ms_diag *dg, const ms_loc *loc);

/* A structure its constraints do not hold (K singular, so no static
 * receptance) responds with its rigid-body motions: a mass line at low
 * frequency. Said unless fix=none says it is meant. */
static void warn_unheld(const fea_model *fm, const double x0[4], ms_diag *dg)
{
    if (isfinite(x0[0]) || fm->fix_none) return;
    if (fm->nfix == 0)
        ms_warning(dg, &fm->card.loc, "model '%s': no fix=, so the body is free: its rigid-body modes (0 Hz) are in "
                   "the response (a mass line at low frequency); write fix=none where a free body is meant, or "
                   "fix=GROUP:DOFS to hold it", fm->card.name);
    else
        ms_warning(dg, &fm->card.loc, "model '%s': the constraints (fix=) leave rigid-body motions free (the "
                   "stiffness matrix is singular): they are in the response (a mass line at low frequency); hold "
                   "more DOFs, or write fix=none where a free body is meant", fm->card.name);
}

int fea_model_sweep_modes(fea_model *fm, double fmax, ms_diag *dg, const ms_loc *loc)
{
    double want = fm->nmodes ? 0 : fm->modes_factor * (fmax > fm->ftop ? fmax : fm->ftop);
    if (fm->modes.n && fm->modes_fmax == want) return 0;
    if (fm->phase) fm->phase(fm->phase_ctx, "modes");
    return fea_model_modes(fm, fm->nmodes ? fm->nmodes : 12, want, dg, loc);
}

void fea_surface_free(fea_surface *sf)
{
    ms_free(sf->xyz);
    ms_free(sf->conn);
    ms_free(sf->uz);
    ms_free(sf->h);
    ms_free(sf->g);
    ms_free(sf->w);
    memset(sf, 0, sizeof *sf);
}

int fea_model_surface(fea_model *fm, const double *f, int nf, fea_surface *out, ms_diag *dg, const ms_loc *loc)
{
    memset(out, 0, sizeof *out);
    if (fm->method == FEA_DIRECT || fm->visco.kind) {
        ms_error(dg, loc, "model '%s': the radiating surface's own field needs the modal method and an elastic or "
                 "hysteretic film (its velocity is kept as a few mode shapes): leave method= and the viscoelastic "
                 "law out, or radiate the diaphragm as a piston (a YRADIATOR on the surface port)", fm->card.name);
        return -1;
    }
    if (fea_model_build(fm, dg, &fm->card.loc)) return -1;
    double ftop = 0;
    for (int i = 0; i < nf; i++) if (f[i] > ftop) ftop = f[i];
    if (fea_model_sweep_modes(fm, ftop, dg, loc)) return -1;
    const fea_set *rad = need_set(fm, fm->radiate, dg, loc, "radiate=");
    if (!rad) return -1;
    const fea_system *s = &fm->sys;
    int n = s->n, nm = fm->modes.n, nl = 2, nb = nm + nl;
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1));
    fea_coil_weights(s, wc);
    const double *L[2] = {wc, s->r};
    double *res = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1) * nl), *g = ms_xmalloc(sizeof(double) * nb * nl);
    double complex *h = ms_xmalloc(sizeof *h * (size_t)(nf ? nf : 1) * nb);
    char err[256];
    if (fea_response_basis(s, &fm->modes, &fm->damp, f, nf, L, nl, res, h, g, err, sizeof err)) {
        ms_error(dg, loc, "model '%s': %s", fm->card.name, err);
        ms_free(wc); ms_free(res); ms_free(g); ms_free(h);
        return -1;
    }
    /* the surface's nodes and elements, numbered among themselves */
    int *nodes, nn = fea_set_nodes(&fm->mesh, rad, &nodes);
    int *local = ms_xmalloc(sizeof(int) * (size_t)(fm->mesh.nn ? fm->mesh.nn : 1));
    for (int i = 0; i < fm->mesh.nn; i++) local[i] = -1;
    for (int i = 0; i < nn; i++) local[nodes[i]] = i;
    out->nn = nn;
    out->xyz = ms_xmalloc(sizeof(double) * 3 * (size_t)(nn ? nn : 1));
    for (int i = 0; i < nn; i++) memcpy(out->xyz + 3 * i, fm->mesh.xyz + 3 * nodes[i], 3 * sizeof(double));
    out->ne = rad->n;
    out->conn = ms_xmalloc(sizeof(int) * 4 * (size_t)(rad->n ? rad->n : 1));
    for (int i = 0; i < rad->n; i++)
        for (int a = 0; a < 4; a++) {
            int g = fm->mesh.conn[4 * rad->items[i] + a];
            out->conn[4 * i + a] = g < 0 ? -1 : local[g];
        }
    /* the basis vectors along z at the surface's nodes; modes neither load
     * moves (those of another symmetry than the drive's) left out */
    double *vz = ms_xmalloc(sizeof(double) * (size_t)(nn ? nn : 1) * nb);
    double *amp = ms_xcalloc((size_t)nb, sizeof(double)), top = 0;
    for (int b = 0; b < nb; b++) {
        const double *v = b < nm ? fm->modes.phi + (size_t)b * n : res + (size_t)(b - nm) * n;
        double vmax = 0;
        for (int i = 0; i < nn; i++) {
            int q = s->map[6 * nodes[i] + 2];
            vz[(size_t)b * nn + i] = q >= 0 ? v[q] : 0;
            vmax = fmax(vmax, fabs(vz[(size_t)b * nn + i]));
        }
        double gmax = fmax(fabs(g[(size_t)b * nl]), fabs(g[(size_t)b * nl + 1]));
        for (int k = 0; k < nf; k++) amp[b] = fmax(amp[b], cabs(h[(size_t)k * nb + b]) * gmax * vmax);
        top = fmax(top, amp[b]);
    }
    int *keep = ms_xmalloc(sizeof(int) * (size_t)nb), nk = 0;
    for (int b = 0; b < nb; b++) if (b >= nm || amp[b] > 1e-10 * top) keep[nk++] = b;
    out->nb = nk;
    out->nl = nl;
    out->nf = nf;
    out->uz = ms_xmalloc(sizeof(double) * (size_t)(nn ? nn : 1) * nk);
    out->h = ms_xmalloc(sizeof *out->h * (size_t)(nf ? nf : 1) * nk);
    out->g = ms_xmalloc(sizeof(double) * (size_t)nk * nl);
    out->w = ms_xmalloc(sizeof(double) * (size_t)nk * nl);
    for (int c = 0; c < nk; c++) {
        int b = keep[c];
        const double *v = b < nm ? fm->modes.phi + (size_t)b * n : res + (size_t)(b - nm) * n;
        memcpy(out->uz + (size_t)c * nn, vz + (size_t)b * nn, sizeof(double) * (size_t)nn);
        for (int k = 0; k < nf; k++) out->h[(size_t)k * nk + c] = h[(size_t)k * nb + b];
        for (int j = 0; j < nl; j++) {
            out->g[(size_t)c * nl + j] = g[(size_t)b * nl + j];
            double m = 0;
            for (int q = 0; q < n; q++) m += L[j][q] * v[q];
            out->w[(size_t)j * nk + c] = m;
        }
    }
    out->area = s->area;
    ms_free(keep); ms_free(amp); ms_free(vz); ms_free(local); ms_free(nodes); ms_free(wc); ms_free(res); ms_free(g); ms_free(h);
    return 0;
}

int fea_model_mobility(fea_model *fm, const double *f, int nf, const char *cache_dir, fea_ports *out, ms_diag *dg,
                       const ms_loc *loc)
{
    if (fm->no_damping) {
        ms_error(dg, &fm->card.loc, "model '%s': an impedance needs damping, and only geometry=microspeaker has a "
                 "default (its film's zeta 0.16 / 0.07): give zeta= (modal damping ratio), eta= (hysteretic loss "
                 "factor) or alpha=/beta= (Rayleigh)", fm->card.name);
        return -1;
    }
    if (fm->visco.kind == FEA_VISCO_TABLE) {   /* no extrapolation of a material */
        double flo, fhi;
        fea_visco_range(&fm->visco, &flo, &fhi);
        for (int i = 0; i < nf; i++)
            if (f[i] < flo || f[i] > fhi) {
                ms_error(dg, &fm->visco.loc, "model '%s': etable=%s holds %g to %g Hz, and the sweep reaches %g Hz",
                         fm->card.name, fm->visco.file, flo, fhi, f[i]);
                return -1;
            }
    }
    ms_bytes ck;
    uint64_t key;
    char *path = fea_cache_entry(fm, f, nf, cache_dir, &ck, &key);
    int r = mobility(fm, f, nf, path, key, &ck, out, dg, loc);
    ms_free(path);
    ms_free(ck.b);
    if (r >= 0) warn_unheld(fm, out->x0, dg);
    return r;
}

/* fea_model_mobility with the cache entry's path (NULL: no cache). The
 * entry holds the 4 nf mobilities, X0 as two complex numbers, and the modal
 * basis's top frequency (for its check on a cached result). */
static int mobility(fea_model *fm, const double *f, int nf, const char *path, uint64_t key, const ms_bytes *ck,
                    fea_ports *out, ms_diag *dg, const ms_loc *loc)
{
    int nv = 4 * nf + 3;
    double fmax = 0;
    for (int i = 0; i < nf; i++) if (f[i] > fmax) fmax = f[i];
    /* the mesh's checks hold for a cached result as for a computed one */
    if (build_mesh(fm, dg, &fm->card.loc)) return -1;
    fea_check_resolution(fm, fmax, dg, &fm->card.loc);
    double complex *buf = ms_xmalloc(sizeof *buf * (size_t)nv);
    const char *why = NULL;
    int nwarp = 0;
    int cr = !path ? -1 : fea_cache_read(path, key, ck, nv, buf, &nwarp, &why);
    if (cr == 0) {
        warn_warped(fm, nwarp, dg, &fm->card.loc);
        memcpy(out->y, buf, sizeof *buf * (size_t)(4 * nf));
        out->x0[0] = creal(buf[4 * nf]); out->x0[1] = cimag(buf[4 * nf]);
        out->x0[2] = creal(buf[4 * nf + 1]); out->x0[3] = cimag(buf[4 * nf + 1]);
        fea_check_basis(fm, creal(buf[4 * nf + 2]), fmax, dg, &fm->card.loc);
        ms_free(buf);
        return 0;
    }
    if (cr == 1)
        ms_warning(dg, &fm->card.loc, "model '%s': the FEA cache entry %s is damaged (%s): computed again and "
                   "replaced", fm->card.name, path, why);

    if (fm->phase) fm->phase(fm->phase_ctx, "mesh and matrices");
    if (fea_model_build(fm, dg, &fm->card.loc)) { ms_free(buf); return -1; }   /* mesh problems point at the .model card */
    const fea_system *s = &fm->sys;
    double basis_top = INFINITY;   /* the direct method: no basis */
    fea_damping dmp = fm->damp;
    int method = fm->method;
    if (fm->visco.kind) {
        dmp.visco = &fm->visco;
        if (s->Kv && method == FEA_MODAL) {   /* a viscoelastic film beside elastic parts: only the direct method is exact */
            if (fm->method_given) {
                ms_error(dg, &fm->card.loc, "model '%s': method=modal cannot hold a viscoelastic film beside elastic "
                         "parts (its stiffness K_e + kappa(f) Kv is not one matrix times a number): leave method= out "
                         "(the direct method is used) or write method=direct", fm->card.name);
                ms_free(buf);
                return -1;
            }
            method = FEA_DIRECT;
        }
    }
    /* the ports: the drive set (coil) with unit-force weights wc = f/F, the
     * radiating surface with the weights r (a unit force spread as a uniform
     * pressure is r; its mean velocity is r . v): each port's load vector is
     * its velocity's weights, so that the 2x2 response is symmetric */
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(s->n ? s->n : 1));
    fea_coil_weights(s, wc);
    const double *L[2] = {wc, s->r};
    double complex *x = ms_xmalloc(sizeof *x * (size_t)(nf ? nf : 1) * 4);
    char err[256];
    int r = 0;
    if (method == FEA_DIRECT) {
        if (fm->phase) fm->phase(fm->phase_ctx, "direct response");
        r = fea_response_direct(s, &dmp, f, nf, L, 2, L, 2, fm->procs, x, err, sizeof err);
    } else {
        /* the modal basis covers modesfactor x ftop, the same for every sweep
         * within ftop, so that a frequency's Z does not depend on the others
         * in the sweep; a sweep above ftop raises it (and then its Z differs) */
        if (fea_model_sweep_modes(fm, fmax, dg, loc)) {
            ms_free(wc); ms_free(x); ms_free(buf);
            return -1;
        }
        basis_top = fm->modes.n ? sqrt(fabs(fm->modes.lambda[fm->modes.n - 1])) / (2 * M_PI) : 0;
        fea_check_basis(fm, basis_top, fmax, dg, &fm->card.loc);
        if (fm->phase) fm->phase(fm->phase_ctx, "response");
        r = fea_response_modal(s, &fm->modes, &dmp, f, nf, L, 2, L, 2, 1, x, err, sizeof err);
    }
    if (!r) fea_static_ports(s, L, out->x0);
    if (!r && fm->nfix == 0)   /* nothing holds it: K is singular, whatever its factorization says to rounding */
        for (int q = 0; q < 4; q++) out->x0[q] = NAN;
    ms_free(wc);
    if (r) {
        ms_error(dg, &fm->card.loc, "model '%s': %s", fm->card.name, err);
        ms_free(x); ms_free(buf);
        return -1;
    }
    for (int k = 0; k < nf; k++) {   /* Y = j w X, X the 2x2 receptance */
        double complex jw = I * 2 * M_PI * f[k];
        for (int q = 0; q < 4; q++) out->y[4 * k + q] = jw * x[4 * k + q];
    }
    ms_free(x);
    if (path) {
        memcpy(buf, out->y, sizeof *buf * (size_t)(4 * nf));
        memcpy(buf + 4 * nf, out->x0, sizeof out->x0);   /* re, im pairs (C11's layout; clang has no CMPLX) */
        buf[4 * nf + 2] = basis_top;
        fea_cache_write(path, key, ck, nv, s->nwarp, buf);
    }
    ms_free(buf);
    return 1;
}

void fea_model_free(fea_model *fm)
{
    fea_material_free(fm);
    fea_modes_free(&fm->modes);
    fea_system_free(&fm->sys);
    if (fm->cm_started) cholmod_finish(&fm->cm);
    fea_mesh_free(&fm->mesh);
    ms_free((void *)fm->meshfile);
    ms_free((void *)fm->card.kv);
    for (int i = 0; i < fm->nfix; i++) ms_free(fm->fix[i].group);
    for (int i = 0; i < fm->ngmat; i++) ms_free(fm->gmat[i].group);
    ms_free(fm->drive);
    ms_free(fm->radiate);
    memset(fm, 0, sizeof *fm);
}
