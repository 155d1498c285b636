#include "assemble.h"
#include "../util/xalloc.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int elem_nodes(const fea_mesh *m, int e, double (*x)[3], int *ids)
{
    int nn = m->conn[4 * e + 3] < 0 ? 3 : 4;
    for (int i = 0; i < nn; i++) {
        ids[i] = m->conn[4 * e + i];
        memcpy(x[i], m->xyz + 3 * ids[i], 3 * sizeof(double));
    }
    return nn;
}

void fea_symv(const cholmod_sparse *A, const double *x, double *y)
{
    const int *Ap = A->p, *Ai = A->i;
    const double *Ax = A->x;
    memset(y, 0, sizeof(double) * A->nrow);
    for (size_t j = 0; j < A->ncol; j++)
        for (int k = Ap[j]; k < Ap[j + 1]; k++) {
            int i = Ai[k];
            y[i] += Ax[k] * x[j];
            if (i != (int)j) y[j] += Ax[k] * x[i];
        }
}

double fea_set_area(const fea_mesh *m, const fea_set *set)
{
    double A = 0;
    for (int i = 0; i < set->n; i++) {
        double x[4][3];
        int ids[4], nn = elem_nodes(m, set->items[i], x, ids);
        fea_frame fr;
        if (!fea_shell_frame((const double (*)[3])x, nn, &fr)) A += fr.area;
    }
    return A;
}

void fea_drive_vector(const fea_mesh *m, const fea_set *drive, double force, double asym, double angle, fea_system *s)
{
    /* total force F along +z, spread by length over an edge set, by area over
     * an element set (each node's consistent share int N_i dA, as the
     * radiating set's), equally over a node set; asym: the share round the
     * set's centroid times 1 + asym cos(phi - angle), scaled back to F */
    memset(s->f, 0, sizeof(double) * (size_t)(s->n ? s->n : 1));
    s->F = force;
    if (!drive) return;
    double *w = ms_xcalloc((size_t)m->nn, sizeof(double)), tot = 0;
    if (drive->kind == FEA_SET_EDGES)
        for (int i = 0; i < drive->n; i++) {
            int a = drive->items[2 * i], b = drive->items[2 * i + 1];
            double l = sqrt(pow(m->xyz[3 * a] - m->xyz[3 * b], 2) + pow(m->xyz[3 * a + 1] - m->xyz[3 * b + 1], 2) +
                            pow(m->xyz[3 * a + 2] - m->xyz[3 * b + 2], 2));
            w[a] += l / 2; w[b] += l / 2;
        }
    else if (drive->kind == FEA_SET_ELEMS)
        for (int i = 0; i < drive->n; i++) {
            double x[4][3], wk[4];
            int ids[4], nn = elem_nodes(m, drive->items[i], x, ids);
            fea_shell_weights((const double (*)[3])x, nn, wk);
            for (int k = 0; k < nn; k++) w[ids[k]] += wk[k];
        }
    else
        for (int i = 0; i < drive->n; i++) w[drive->items[i]] += 1;
    if (asym != 0) {
        double cx = 0, cy = 0, sw = 0;
        for (int i = 0; i < m->nn; i++) { cx += w[i] * m->xyz[3 * i]; cy += w[i] * m->xyz[3 * i + 1]; sw += w[i]; }
        if (sw > 0) cx /= sw, cy /= sw;
        for (int i = 0; i < m->nn; i++)
            if (w[i] > 0) w[i] *= 1 + asym * cos(atan2(m->xyz[3 * i + 1] - cy, m->xyz[3 * i] - cx) - angle);
    }
    for (int i = 0; i < m->nn; i++) tot += w[i];
    for (int i = 0; i < m->nn; i++) {
        int d = s->map[6 * i + 2];
        if (d >= 0 && tot > 0) s->f[d] += force * w[i] / tot;
    }
    ms_free(w);
}

int fea_assemble(const fea_mesh *m, const fea_material *mat, int nmat, const fea_fix *fix, int nfix,
                 const fea_set *drive, double force, const fea_set *radiate, cholmod_common *cm, fea_system *s,
                 int *bad)
{
    memset(s, 0, sizeof *s);
    s->cm = cm;
    s->nn = m->nn;
    int nd = 6 * m->nn;
    s->map = ms_xcalloc((size_t)nd, sizeof(int));
    for (int f = 0; f < nfix; f++) {
        int *nodes, k = fea_set_nodes(m, fix[f].set, &nodes);
        for (int i = 0; i < k; i++)
            for (int d = 0; d < 6; d++)
                if (fix[f].dofs & (1u << d)) s->map[6 * nodes[i] + d] = -1;
        ms_free(nodes);
    }
    /* DOFs that no element touches (nodes of no element) are fixed too */
    char *used = ms_xcalloc((size_t)m->nn, 1);
    for (int e = 0; e < m->ne; e++)
        for (int q = 0; q < 4; q++) if (m->conn[4 * e + q] >= 0) used[m->conn[4 * e + q]] = 1;
    int n = 0;
    for (int i = 0; i < nd; i++) s->map[i] = (s->map[i] < 0 || !used[i / 6]) ? -1 : n++;
    ms_free(used);
    s->n = n;
    /* a viscoelastic film among elastic parts: its stiffness apart too */
    int nvisco = 0;
    for (int e = 0; e < m->ne; e++) nvisco += mat[m->reg[e] < nmat ? m->reg[e] : 0].visco != 0;
    s->visco_all = nvisco == m->ne;
    int split = nvisco > 0 && nvisco < m->ne;
    /* The upper triangle's entries of every element, in element order: their
     * rows and columns first, then the compressed columns (K, M and Kv share
     * the pattern) and where each entry goes, then the element matrices
     * summed into place in that order, as a triplet form's duplicates are
     * summed (the same sums; each entry starts at -0, which adds to any
     * value exactly, so the first term is kept as it is, its sign of zero
     * too). */
    size_t cap = (size_t)m->ne * 300, nt = 0;
    int *ti = ms_xmalloc(cap * sizeof *ti), *tj = ms_xmalloc(cap * sizeof *tj);
    for (int e = 0; e < m->ne; e++) {
        double x[4][3];
        int ids[4], nn = elem_nodes(m, e, x, ids), dof[24];
        for (int i = 0; i < nn; i++)
            for (int d = 0; d < 6; d++) dof[6 * i + d] = s->map[6 * ids[i] + d];
        for (int a = 0; a < 6 * nn; a++) {
            if (dof[a] < 0) continue;
            for (int b = 0; b < 6 * nn; b++) {
                if (dof[b] < 0 || dof[a] > dof[b]) continue;
                if (nt == cap) {
                    cap *= 2;
                    ti = ms_xrealloc(ti, cap * sizeof *ti);
                    tj = ms_xrealloc(tj, cap * sizeof *tj);
                }
                ti[nt] = dof[a], tj[nt++] = dof[b];
            }
        }
    }
    int *Ap = ms_xcalloc((size_t)n + 1, sizeof *Ap), *slot = ms_xmalloc((nt ? nt : 1) * sizeof *slot);
    for (size_t t = 0; t < nt; t++) Ap[tj[t] + 1]++;
    for (int j = 0; j < n; j++) Ap[j + 1] += Ap[j];
    int *next = ms_xmalloc(((size_t)n + 1) * sizeof *next);   /* each column's entries in element order */
    memcpy(next, Ap, ((size_t)n + 1) * sizeof *next);
    for (size_t t = 0; t < nt; t++) slot[next[tj[t]]++] = (int)t;
    /* the distinct rows of each column, ascending; pos[t] the place of entry t */
    int *Ai = ms_xmalloc((nt ? nt : 1) * sizeof *Ai), *pos = ti;   /* pos overwrites ti entry by entry */
    int *mark = next, *place = ms_xmalloc(((size_t)n + 1) * sizeof *place);
    for (int i = 0; i < n; i++) mark[i] = -1;
    size_t nz = 0;
    for (int j = 0; j < n; j++) {
        size_t c0 = nz;
        for (int k = Ap[j]; k < Ap[j + 1]; k++) {
            int i = ti[slot[k]];
            if (mark[i] != j) mark[i] = j, Ai[nz++] = i;
        }
        for (size_t q = c0 + 1; q < nz; q++) {   /* a column's few rows: insertion sort */
            int v = Ai[q];
            size_t r = q;
            for (; r > c0 && Ai[r - 1] > v; r--) Ai[r] = Ai[r - 1];
            Ai[r] = v;
        }
        for (size_t q = c0; q < nz; q++) place[Ai[q]] = (int)q;
        for (int k = Ap[j]; k < Ap[j + 1]; k++) pos[slot[k]] = place[ti[slot[k]]];
        Ap[j] = (int)c0;
    }
    Ap[n] = (int)nz;
    ms_free(place);
    ms_free(next);
    ms_free(slot);
    ms_free(tj);
    cholmod_sparse *sp[3] = {NULL, NULL, NULL};
    for (int k = 0; k < (split ? 3 : 2); k++) {
        sp[k] = cholmod_allocate_sparse((size_t)n, (size_t)n, nz ? nz : 1, 1, 1, 1, CHOLMOD_REAL, cm);
        memcpy(sp[k]->p, Ap, ((size_t)n + 1) * sizeof *Ap);
        memcpy(sp[k]->i, Ai, nz * sizeof *Ai);
        double *v = sp[k]->x;
        for (size_t q = 0; q < nz; q++) v[q] = -0.0;
    }
    ms_free(Ap);
    ms_free(Ai);
    double *Kx = sp[0]->x, *Mx = sp[1]->x, *Vx = split ? sp[2]->x : NULL;
    size_t t = 0;
    for (int e = 0; e < m->ne; e++) {
        double x[4][3], K[24 * 24], M[24 * 24];
        int ids[4], nn = elem_nodes(m, e, x, ids);
        int reg = m->reg[e] < nmat ? m->reg[e] : 0;
        int r = fea_shell_matrices((const double (*)[3])x, nn, &mat[reg], K, M);
        if (r) {
            *bad = e;
            ms_free(pos);
            for (int k = 0; k < 3; k++) cholmod_free_sparse(&sp[k], cm);
            fea_system_free(s);
            return r;
        }
        int isv = mat[reg].visco != 0;
        fea_frame fr;
        fea_shell_frame((const double (*)[3])x, nn, &fr);
        if (fr.warp > 0.05) s->nwarp++;
        int dof[24];
        for (int i = 0; i < nn; i++)
            for (int d = 0; d < 6; d++) dof[6 * i + d] = s->map[6 * ids[i] + d];
        int ndof = 6 * nn;
        for (int a = 0; a < ndof; a++) {
            if (dof[a] < 0) continue;
            for (int b = 0; b < ndof; b++) {
                if (dof[b] < 0 || dof[a] > dof[b]) continue;
                int q = pos[t++];
                Kx[q] += K[a * ndof + b];
                Mx[q] += M[a * ndof + b];
                if (Vx) Vx[q] += isv ? K[a * ndof + b] : 0;   /* K's pattern, the film's values */
            }
        }
    }
    ms_free(pos);
    s->K = sp[0];
    s->M = sp[1];
    s->Kv = sp[2];
    /* total mass: rigid z translation through the full (unconstrained) mass */
    for (int e = 0; e < m->ne; e++) {
        double x[4][3];
        int ids[4], nn = elem_nodes(m, e, x, ids);
        fea_frame fr;
        if (fea_shell_frame((const double (*)[3])x, nn, &fr)) continue;
        fea_section sc;
        fea_section_of(&mat[m->reg[e] < nmat ? m->reg[e] : 0], 0, &sc);
        s->mass += sc.I0 * fr.area;
    }
    s->f = ms_xcalloc((size_t)(n ? n : 1), sizeof(double));
    fea_drive_vector(m, drive, force, 0, 0, s);
    /* radiating set: u_mean = sum_e A_e (n_e . u_e) / sum_e A_e, u_e from the
     * consistent nodal weights int N_i dA of the element */
    s->r = ms_xcalloc((size_t)(n ? n : 1), sizeof(double));
    if (radiate) {
        double A = fea_set_area(m, radiate);
        for (int i = 0; i < radiate->n; i++) {
            double x[4][3], fv[24];
            int ids[4], nn = elem_nodes(m, radiate->items[i], x, ids);
            fea_shell_pressure((const double (*)[3])x, nn, 1.0, fv);   /* int N_i dA * n */
            fea_frame fr;
            if (fea_shell_frame((const double (*)[3])x, nn, &fr)) continue;
            for (int k = 0; k < nn; k++)
                for (int d = 0; d < 3; d++) {
                    int q = s->map[6 * ids[k] + d];
                    if (q >= 0) s->r[q] += fv[6 * k + d];
                }
        }
        s->area = A;
        if (A > 0) for (int i = 0; i < n; i++) s->r[i] /= A;
    }
    return 0;
}

cholmod_sparse *fea_k_plus_m(const fea_system *s, double beta)
{
    const cholmod_sparse *K = s->K, *M = s->M;
    size_t n = K->ncol;
    const int *Kp = K->p, *Mp = M->p;
    if (K->packed && M->packed && M->ncol == n && !memcmp(Kp, Mp, (n + 1) * sizeof *Kp) &&
        !memcmp(K->i, M->i, (size_t)Kp[n] * sizeof(int))) {
        size_t nz = (size_t)Kp[n];
        cholmod_sparse *A = cholmod_allocate_sparse(n, n, nz ? nz : 1, 1, 1, K->stype, CHOLMOD_REAL, s->cm);
        if (!A) return NULL;
        memcpy(A->p, Kp, (n + 1) * sizeof *Kp);
        memcpy(A->i, K->i, nz * sizeof(int));
        const double *kx = K->x, *mx = M->x;
        double *ax = A->x;
        for (size_t q = 0; q < nz; q++) ax[q] = kx[q] + beta * mx[q];
        return A;
    }
    double one[2] = {1, 0}, b[2] = {beta, 0};
    return cholmod_add((cholmod_sparse *)K, (cholmod_sparse *)M, one, b, 1, 1, s->cm);
}

void fea_system_free(fea_system *s)
{
    if (s->cm) {
        cholmod_free_sparse(&s->K, s->cm);
        cholmod_free_sparse(&s->M, s->cm);
        cholmod_free_sparse(&s->Kv, s->cm);
        cholmod_free_factor(&s->Ls, s->cm);
    }
    ms_free(s->map); ms_free(s->f); ms_free(s->r);
    memset(s, 0, sizeof *s);
}
