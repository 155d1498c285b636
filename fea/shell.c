#include "shell.h"
#include <math.h>
#include <string.h>

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double norm(const double *a) { return sqrt(dot(a, a)); }

int fea_shell_frame(const double (*x)[3], int nn, fea_frame *f)
{
    double d1[3], d2[3], n[3], s12[3];
    for (int k = 0; k < 3; k++) {
        f->c[k] = 0;
        for (int i = 0; i < nn; i++) f->c[k] += x[i][k] / nn;
        if (nn == 4) { d1[k] = x[2][k] - x[0][k]; d2[k] = x[3][k] - x[1][k]; }
        else { d1[k] = x[1][k] - x[0][k]; d2[k] = x[2][k] - x[0][k]; }
        s12[k] = x[1][k] - x[0][k];
    }
    cross(d1, d2, n);
    double ln = norm(n);
    if (!(ln > 0)) return -1;
    for (int k = 0; k < 3; k++) f->e[2][k] = n[k] / ln;
    double p = dot(s12, f->e[2]);
    for (int k = 0; k < 3; k++) s12[k] -= p * f->e[2][k];
    double l1 = norm(s12);
    if (!(l1 > 0)) return -1;
    for (int k = 0; k < 3; k++) f->e[0][k] = s12[k] / l1;
    cross(f->e[2], f->e[0], f->e[1]);
    f->warp = 0;
    for (int i = 0; i < nn; i++) {
        double r[3] = {x[i][0] - f->c[0], x[i][1] - f->c[1], x[i][2] - f->c[2]};
        f->xl[i][0] = dot(r, f->e[0]);
        f->xl[i][1] = dot(r, f->e[1]);
        double w = fabs(dot(r, f->e[2]));
        if (w > f->warp) f->warp = w;
    }
    /* area; a quad must be convex (all corner cross products positive) */
    double A = 0;
    for (int i = 0; i < nn; i++) {
        const double *a = f->xl[i], *b = f->xl[(i + 1) % nn];
        A += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }
    f->area = A;
    if (!(A > 0)) return -1;
    if (nn == 4)
        for (int i = 0; i < 4; i++) {
            const double *a = f->xl[(i + 3) % 4], *b = f->xl[i], *c = f->xl[(i + 1) % 4];
            double z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            if (!(z > 0)) return -2;
        }
    f->warp /= sqrt(A);
    return 0;
}

/* ---- membrane ------------------------------------------------------------ */

/* K += w B^T D B for B of size 3 x n */
static void btdb(const double *B, int n, double D[3][3], double w, double *K, int ldk)
{
    for (int i = 0; i < n; i++) {
        double db[3];
        for (int r = 0; r < 3; r++) db[r] = D[r][0] * B[0 * n + i] + D[r][1] * B[1 * n + i] + D[r][2] * B[2 * n + i];
        for (int j = 0; j < n; j++) K[i * ldk + j] += w * (B[0 * n + j] * db[0] + B[1 * n + j] * db[1] + B[2 * n + j] * db[2]);
    }
}

/* K += w B1^T D B2 for B1 3 x n1, B2 3 x n2 (the membrane-bending coupling) */
static void btdc(const double *B1, int n1, const double *B2, int n2, const double D[3][3], double w, double *K, int ldk)
{
    for (int j = 0; j < n2; j++) {
        double db[3];
        for (int r = 0; r < 3; r++) db[r] = D[r][0] * B2[0 * n2 + j] + D[r][1] * B2[1 * n2 + j] + D[r][2] * B2[2 * n2 + j];
        for (int i = 0; i < n1; i++) K[i * ldk + j] += w * (B1[0 * n1 + i] * db[0] + B1[1 * n1 + i] * db[1] + B1[2 * n1 + i] * db[2]);
    }
}

static const double QXI[4] = {-1, 1, 1, -1}, QET[4] = {-1, -1, 1, 1};

/* The quad's membrane strain matrix at (s, t): 3 x 12, the 8 nodal DOFs
 * (u, v of each node) and the 4 incompatible ones (Wilson-Taylor modes
 * 1 - s^2, 1 - t^2 in u and v, their derivatives through the centre's
 * Jacobian and scaled by det0/det: Taylor's patch-test fix); *det the
 * Jacobian's determinant there. */
static void quad_bm(const fea_frame *f, double s, double t, double *B, double *det)
{
    double dNs[4], dNt[4];
    for (int i = 0; i < 4; i++) { dNs[i] = 0.25 * QXI[i] * (1 + QET[i] * t); dNt[i] = 0.25 * QET[i] * (1 + QXI[i] * s); }
    double J[2][2] = {{0, 0}, {0, 0}}, J0[2][2] = {{0, 0}, {0, 0}};
    for (int i = 0; i < 4; i++) {
        J[0][0] += dNs[i] * f->xl[i][0]; J[0][1] += dNs[i] * f->xl[i][1];
        J[1][0] += dNt[i] * f->xl[i][0]; J[1][1] += dNt[i] * f->xl[i][1];
        J0[0][0] += 0.25 * QXI[i] * f->xl[i][0]; J0[0][1] += 0.25 * QXI[i] * f->xl[i][1];
        J0[1][0] += 0.25 * QET[i] * f->xl[i][0]; J0[1][1] += 0.25 * QET[i] * f->xl[i][1];
    }
    *det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    double det0 = J0[0][0] * J0[1][1] - J0[0][1] * J0[1][0];
    double Ji[2][2] = {{J[1][1] / *det, -J[0][1] / *det}, {-J[1][0] / *det, J[0][0] / *det}};
    double J0i[2][2] = {{J0[1][1] / det0, -J0[0][1] / det0}, {-J0[1][0] / det0, J0[0][0] / det0}};
    memset(B, 0, sizeof(double) * 36);
    for (int i = 0; i < 4; i++) {
        double dx = Ji[0][0] * dNs[i] + Ji[0][1] * dNt[i], dy = Ji[1][0] * dNs[i] + Ji[1][1] * dNt[i];
        B[0 * 12 + 2 * i] = dx; B[1 * 12 + 2 * i + 1] = dy; B[2 * 12 + 2 * i] = dy; B[2 * 12 + 2 * i + 1] = dx;
    }
    double dP[2][2] = {{-2 * s, 0}, {0, -2 * t}}, sc = det0 / *det;
    for (int k = 0; k < 2; k++) {
        double dx = sc * (J0i[0][0] * dP[k][0] + J0i[0][1] * dP[k][1]);
        double dy = sc * (J0i[1][0] * dP[k][0] + J0i[1][1] * dP[k][1]);
        int c = 8 + 2 * k;
        B[0 * 12 + c] = dx; B[1 * 12 + c + 1] = dy; B[2 * 12 + c] = dy; B[2 * 12 + c + 1] = dx;
    }
}

/* The natural coordinates (s, t) of the local point (x, y) in the quad: the
 * bilinear map inverted by Newton's method (a convex quad: a few steps). */
static void quad_natural(const fea_frame *f, double x, double y, double *s, double *t)
{
    *s = *t = 0;
    for (int it = 0; it < 20; it++) {
        double px = 0, py = 0, a = 0, b = 0, c = 0, d = 0;
        for (int i = 0; i < 4; i++) {
            double N = 0.25 * (1 + QXI[i] * *s) * (1 + QET[i] * *t);
            double ns = 0.25 * QXI[i] * (1 + QET[i] * *t), nt = 0.25 * QET[i] * (1 + QXI[i] * *s);
            px += N * f->xl[i][0]; py += N * f->xl[i][1];
            a += ns * f->xl[i][0]; b += nt * f->xl[i][0]; c += ns * f->xl[i][1]; d += nt * f->xl[i][1];
        }
        double rx = x - px, ry = y - py, det = a * d - b * c;
        double ds = (d * rx - b * ry) / det, dt = (-c * rx + a * ry) / det;
        *s += ds; *t += dt;
        if (fabs(ds) + fabs(dt) < 1e-14) break;
    }
}

/* ---- bending: DKT ---------------------------------------------------------- */

/* The DKT curvature matrix of triangle p[3] (local 2-D) at its area
 * coordinates (s, t): k = [bx,x; by,y; bx,y + by,x] = B (w, thx, thy)_1..3,
 * thx = dw/dy, thy = -dw/dx, bx = thy, by = -thx (Batoz, Bathe & Ho 1980). 3 x 9. */
static void dkt_b(const double p[3][2], double s, double t, double *B)
{
    double x12 = p[0][0] - p[1][0], x23 = p[1][0] - p[2][0], x31 = p[2][0] - p[0][0];
    double y12 = p[0][1] - p[1][1], y23 = p[1][1] - p[2][1], y31 = p[2][1] - p[0][1];
    /* sides k = 4 (23), 5 (31), 6 (12) */
    double xs[3] = {x23, x31, x12}, ys[3] = {y23, y31, y12};
    double a[3], b[3], c[3], d[3], e[3];
    for (int k = 0; k < 3; k++) {
        double l2 = xs[k] * xs[k] + ys[k] * ys[k];
        a[k] = -xs[k] / l2;
        b[k] = 0.75 * xs[k] * ys[k] / l2;
        c[k] = (0.25 * xs[k] * xs[k] - 0.5 * ys[k] * ys[k]) / l2;
        d[k] = -ys[k] / l2;
        e[k] = (0.25 * ys[k] * ys[k] - 0.5 * xs[k] * xs[k]) / l2;
    }
    double A2 = x31 * y12 - x12 * y31;   /* twice the area */
    /* derivatives of N1..N6 with respect to s (xi) and t (eta) */
    double Ns[6] = {-3 + 4 * (s + t), 4 * s - 1, 0, 4 * t, -4 * t, 4 * (1 - t - 2 * s)};
    double Nt[6] = {-3 + 4 * (s + t), 0, 4 * t - 1, 4 * s, 4 * (1 - s - 2 * t), -4 * s};
    double Hxs[9], Hxt[9], Hys[9], Hyt[9];
    const double *Nd[2] = {Ns, Nt};
    double *Hx[2] = {Hxs, Hxt}, *Hy[2] = {Hys, Hyt};
    for (int v = 0; v < 2; v++) {
        const double *N = Nd[v];
        /* N4 = N[3] (side 23, k=0), N5 = N[4] (side 31, k=1), N6 = N[5] (side 12, k=2) */
        double N4 = N[3], N5 = N[4], N6 = N[5];
        double *X = Hx[v], *Y = Hy[v];
        X[0] = 1.5 * (a[2] * N6 - a[1] * N5);
        X[1] = b[1] * N5 + b[2] * N6;
        X[2] = N[0] - c[1] * N5 - c[2] * N6;
        X[3] = 1.5 * (a[0] * N4 - a[2] * N6);
        X[4] = b[2] * N6 + b[0] * N4;
        X[5] = N[1] - c[2] * N6 - c[0] * N4;
        X[6] = 1.5 * (a[1] * N5 - a[0] * N4);
        X[7] = b[0] * N4 + b[1] * N5;
        X[8] = N[2] - c[0] * N4 - c[1] * N5;
        Y[0] = 1.5 * (d[2] * N6 - d[1] * N5);
        Y[1] = -N[0] + e[1] * N5 + e[2] * N6;
        Y[2] = -X[1];
        Y[3] = 1.5 * (d[0] * N4 - d[2] * N6);
        Y[4] = -N[1] + e[2] * N6 + e[0] * N4;
        Y[5] = -X[4];
        Y[6] = 1.5 * (d[1] * N5 - d[0] * N4);
        Y[7] = -N[2] + e[0] * N4 + e[1] * N5;
        Y[8] = -X[7];
    }
    for (int i = 0; i < 9; i++) {
        B[0 * 9 + i] = (y31 * Hxs[i] + y12 * Hxt[i]) / A2;
        B[1 * 9 + i] = (-x31 * Hys[i] - x12 * Hyt[i]) / A2;
        B[2 * 9 + i] = (-x31 * Hxs[i] - x12 * Hxt[i] + y31 * Hys[i] + y12 * Hyt[i]) / A2;
    }
}

/* ---- membrane, bending and their coupling ---------------------------------- */

/* The local stiffness of the section sc over the element's (u, v, w, thx,
 * thy) DOFs, 5 nn x 5 nn, node-major. Membrane: the constant-strain
 * triangle, or the quad's QM6 (bilinear plus two incompatible modes,
 * 2 x 2 Gauss); bending: DKT, a quad taking the average of its two diagonal
 * splits (four overlaid triangles, each at its three midside-Gauss points);
 * coupling (the laminate's B, zero for a symmetric section): the membrane
 * strain and the DKT curvature at those triangles' points. The quad's
 * incompatible modes are condensed last, with the bending DOFs they couple
 * to. */
static void stiffness(const fea_frame *f, int nn, const fea_section *sc, double *L5)
{
    enum { NMAX = 24 };   /* 8 membrane + 4 incompatible + 12 bending (quad) */
    int nm = nn == 4 ? 12 : 6, nb = 3 * nn, nt = nm + nb;
    double K[NMAX * NMAX];
    memset(K, 0, sizeof K);
    int coupled = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) coupled |= sc->B[i][j] != 0;
    /* membrane */
    double Bm[36];
    if (nn == 3) {
        const double (*p)[2] = f->xl;
        double A2 = 2 * f->area;
        double b[3] = {p[1][1] - p[2][1], p[2][1] - p[0][1], p[0][1] - p[1][1]};
        double c[3] = {p[2][0] - p[1][0], p[0][0] - p[2][0], p[1][0] - p[0][0]};
        memset(Bm, 0, sizeof(double) * 18);
        for (int i = 0; i < 3; i++) {
            Bm[0 * 6 + 2 * i] = b[i] / A2;
            Bm[1 * 6 + 2 * i + 1] = c[i] / A2;
            Bm[2 * 6 + 2 * i] = c[i] / A2;
            Bm[2 * 6 + 2 * i + 1] = b[i] / A2;
        }
        btdb(Bm, 6, (double (*)[3])sc->A, f->area, K, nt);
    } else {
        const double g = 1 / sqrt(3.0);
        for (int gp = 0; gp < 4; gp++) {
            double det;
            quad_bm(f, QXI[gp] * g, QET[gp] * g, Bm, &det);
            btdb(Bm, 12, (double (*)[3])sc->A, det, K, nt);
        }
    }
    /* bending and coupling over the triangles */
    static const int tris[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
    static const double gpt[3][2] = {{1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
    int ntri = nn == 3 ? 1 : 4;
    double wt = nn == 3 ? 1.0 : 0.5;
    for (int tr = 0; tr < ntri; tr++) {
        double p[3][2];
        for (int i = 0; i < 3; i++) { p[i][0] = f->xl[tris[tr][i]][0]; p[i][1] = f->xl[tris[tr][i]][1]; }
        double A2 = (p[2][0] - p[0][0]) * (p[0][1] - p[1][1]) - (p[0][0] - p[1][0]) * (p[2][1] - p[0][1]);
        for (int q = 0; q < 3; q++) {
            double s = gpt[q][0], t = gpt[q][1], b9[27], Bb[3 * 12];
            dkt_b(p, s, t, b9);
            /* the triangle's 9 columns into the element's bending columns */
            memset(Bb, 0, sizeof Bb);
            for (int r = 0; r < 3; r++)
                for (int i = 0; i < 3; i++)
                    for (int a = 0; a < 3; a++) Bb[r * nb + 3 * tris[tr][i] + a] = b9[r * 9 + 3 * i + a];
            double w = wt * A2 / 6.0;   /* weight 1/6 each, area 2A x 1/2 */
            btdb(Bb, nb, (double (*)[3])sc->D, w, K + nm * nt + nm, nt);
            if (!coupled) continue;
            if (nn == 4) {
                double x = (1 - s - t) * p[0][0] + s * p[1][0] + t * p[2][0];
                double y = (1 - s - t) * p[0][1] + s * p[1][1] + t * p[2][1], qs, qt, det;
                quad_natural(f, x, y, &qs, &qt);
                quad_bm(f, qs, qt, Bm, &det);
            }
            btdc(Bm, nm, Bb, nb, sc->B, w, K + nm, nt);   /* K_mb; K_bm below */
        }
    }
    for (int i = 0; i < nm; i++)
        for (int j = 0; j < nb; j++) K[(nm + j) * nt + i] = K[i * nt + nm + j];
    /* condense the quad's incompatible DOFs (8..11): K = Kcc - Kci Kii^-1 Kic */
    int keep[NMAX], nk = 0;
    for (int i = 0; i < nt; i++) if (!(nn == 4 && i >= 8 && i < 12)) keep[nk++] = i;
    double Kc[NMAX * NMAX];
    for (int i = 0; i < nk; i++)
        for (int j = 0; j < nk; j++) Kc[i * nk + j] = K[keep[i] * nt + keep[j]];
    if (nn == 4) {
        double Kii[4][8];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) { Kii[i][j] = K[(8 + i) * nt + 8 + j]; Kii[i][4 + j] = i == j; }
        for (int c = 0; c < 4; c++) {   /* Gauss-Jordan with partial pivoting */
            int piv = c;
            for (int r = c + 1; r < 4; r++) if (fabs(Kii[r][c]) > fabs(Kii[piv][c])) piv = r;
            for (int j = 0; j < 8; j++) { double tmp = Kii[c][j]; Kii[c][j] = Kii[piv][j]; Kii[piv][j] = tmp; }
            double dd = Kii[c][c];
            for (int j = 0; j < 8; j++) Kii[c][j] /= dd;
            for (int r = 0; r < 4; r++)
                if (r != c) { double qq = Kii[r][c]; for (int j = 0; j < 8; j++) Kii[r][j] -= qq * Kii[c][j]; }
        }
        for (int i = 0; i < nk; i++)
            for (int j = 0; j < nk; j++) {
                double v = 0;
                for (int a = 0; a < 4; a++)
                    for (int b = 0; b < 4; b++) v += K[keep[i] * nt + 8 + a] * Kii[a][4 + b] * K[(8 + b) * nt + keep[j]];
                Kc[i * nk + j] -= v;
            }
    }
    /* into node-major (u, v, w, thx, thy): membrane rows 2i, 2i+1; bending 2nn + 3i.. */
    int map[20];
    for (int i = 0; i < nn; i++) {
        map[2 * i] = 5 * i; map[2 * i + 1] = 5 * i + 1;
        for (int a = 0; a < 3; a++) map[2 * nn + 3 * i + a] = 5 * i + 2 + a;
    }
    int n5 = 5 * nn;
    memset(L5, 0, sizeof(double) * (size_t)(n5 * n5));
    for (int i = 0; i < nk; i++)
        for (int j = 0; j < nk; j++) L5[map[i] * n5 + map[j]] = Kc[i * nk + j];
}

/* Shape-function mass integrals m_ij = int N_i N_j dA. */
static void mass_integrals(const fea_frame *f, int nn, double mij[4][4])
{
    memset(mij, 0, sizeof(double) * 16);
    if (nn == 3) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) mij[i][j] = f->area / 12.0 * (i == j ? 2 : 1);
        return;
    }
    static const double xi[4] = {-1, 1, 1, -1}, et[4] = {-1, -1, 1, 1};
    const double g = 1 / sqrt(3.0);
    for (int gp = 0; gp < 4; gp++) {
        double s = xi[gp] * g, t = et[gp] * g, N[4], dNs[4], dNt[4];
        for (int i = 0; i < 4; i++) {
            N[i] = 0.25 * (1 + xi[i] * s) * (1 + et[i] * t);
            dNs[i] = 0.25 * xi[i] * (1 + et[i] * t);
            dNt[i] = 0.25 * et[i] * (1 + xi[i] * s);
        }
        double J[2][2] = {{0, 0}, {0, 0}};
        for (int i = 0; i < 4; i++) {
            J[0][0] += dNs[i] * f->xl[i][0]; J[0][1] += dNs[i] * f->xl[i][1];
            J[1][0] += dNt[i] * f->xl[i][0]; J[1][1] += dNt[i] * f->xl[i][1];
        }
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) mij[i][j] += det * N[i] * N[j];
    }
}

/* Rotate a local 6nn x 6nn matrix to global: G = T^T L T, T = diag(R,...). */
static void to_global(const fea_frame *f, int nn, const double *L, double *G)
{
    int n = 6 * nn;
    double tmp[24 * 24];
    /* tmp = L T */
    for (int i = 0; i < n; i++)
        for (int b = 0; b < 2 * nn; b++)
            for (int k = 0; k < 3; k++) {
                double s = 0;
                for (int a = 0; a < 3; a++) s += L[i * n + 3 * b + a] * f->e[a][k];
                tmp[i * n + 3 * b + k] = s;
            }
    for (int b = 0; b < 2 * nn; b++)
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int a = 0; a < 3; a++) s += f->e[a][k] * tmp[(3 * b + a) * n + j];
                G[(3 * b + k) * n + j] = s;
            }
}

/* Drilling: each node's ROTz is tied to the membrane's rotation at the
 * centroid, w = (dv/dx - du/dy)/2, by a penalty gamma A/nn per node with
 * gamma = 1e-4 G t (the section's in-plane shear stiffness A66): a rigid
 * in-plane rotation costs nothing, a ROTz without in-plane motion does (no
 * spurious zero-energy mode on a flat free plate). */
static void drilling(const fea_frame *f, int nn, double gt, double *L)
{
    int n = 6 * nn;
    double dx[4], dy[4];
    if (nn == 3) {
        const double (*p)[2] = f->xl;
        double A2 = 2 * f->area;
        dx[0] = (p[1][1] - p[2][1]) / A2; dx[1] = (p[2][1] - p[0][1]) / A2; dx[2] = (p[0][1] - p[1][1]) / A2;
        dy[0] = (p[2][0] - p[1][0]) / A2; dy[1] = (p[0][0] - p[2][0]) / A2; dy[2] = (p[1][0] - p[0][0]) / A2;
    } else {
        static const double xi[4] = {-1, 1, 1, -1}, et[4] = {-1, -1, 1, 1};
        double J[2][2] = {{0, 0}, {0, 0}};
        for (int i = 0; i < 4; i++) {
            J[0][0] += 0.25 * xi[i] * f->xl[i][0]; J[0][1] += 0.25 * xi[i] * f->xl[i][1];
            J[1][0] += 0.25 * et[i] * f->xl[i][0]; J[1][1] += 0.25 * et[i] * f->xl[i][1];
        }
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        for (int i = 0; i < 4; i++) {
            double ds = 0.25 * xi[i], dt = 0.25 * et[i];
            dx[i] = (J[1][1] * ds - J[0][1] * dt) / det;
            dy[i] = (-J[1][0] * ds + J[0][0] * dt) / det;
        }
    }
    double k = 1e-4 * gt * f->area / nn;
    double g[24];
    for (int a = 0; a < nn; a++) {
        memset(g, 0, sizeof g);
        g[6 * a + 5] = 1;
        for (int j = 0; j < nn; j++) {       /* minus w: -(dN_j/dx v_j - dN_j/dy u_j)/2 */
            g[6 * j + 0] += 0.5 * dy[j];
            g[6 * j + 1] -= 0.5 * dx[j];
        }
        for (int r = 0; r < n; r++)
            if (g[r] != 0)
                for (int c = 0; c < n; c++) L[r * n + c] += k * g[r] * g[c];
    }
}

double fea_material_angle(const fea_material *m, const fea_frame *f)
{
    if (m->nlayer == 0 && !m->ortho) return 0;   /* isotropic: no axis */
    double a[3] = {1, 0, 0};
    if (m->axes == FEA_AXES_RADIAL) {
        double r = hypot(f->c[0], f->c[1]);
        if (r > 0) { a[0] = f->c[0] / r; a[1] = f->c[1] / r; }
    }
    /* a onto the element's plane; an element facing a (its normal along it)
     * takes the next axis round: y for x, z for radial (a coil's wall) */
    double an = dot(a, f->e[2]);
    if (1 - fabs(an) < 1e-6) {
        if (m->axes == FEA_AXES_RADIAL) { a[0] = 0; a[1] = 0; a[2] = 1; }
        else { a[0] = 0; a[1] = 1; a[2] = 0; }
    }
    return atan2(dot(a, f->e[1]), dot(a, f->e[0]));
}

int fea_shell_matrices(const double (*x)[3], int nn, const fea_material *m, double *K, double *M)
{
    fea_frame f;
    int r = fea_shell_frame(x, nn, &f);
    if (r) return r;
    int n = 6 * nn, n5 = 5 * nn;
    fea_section sc;
    fea_section_of(m, fea_material_angle(m, &f), &sc);
    double L[24 * 24], L5[20 * 20];
    memset(L, 0, sizeof L);
    stiffness(&f, nn, &sc, L5);
    for (int i = 0; i < n5; i++)
        for (int j = 0; j < n5; j++) L[(6 * (i / 5) + i % 5) * n + 6 * (j / 5) + j % 5] = L5[i * n5 + j];
    drilling(&f, nn, sc.A[2][2], L);
    to_global(&f, nn, L, K);
    if (M) {
        double mij[4][4];
        mass_integrals(&f, nn, mij);
        memset(L, 0, sizeof L);
        for (int i = 0; i < nn; i++)
            for (int j = 0; j < nn; j++) {
                /* translations I0, rotations I2 (rotary inertia about the
                 * reference surface); ROTz is a fictitious (drilling) freedom:
                 * no inertia, or its penalty would make spurious modes at
                 * sqrt(1.2e-3 G/rho)/t */
                for (int a = 0; a < 5; a++) L[(6 * i + a) * n + 6 * j + a] = (a < 3 ? sc.I0 : sc.I2) * mij[i][j];
                /* an unsymmetric laminate's first moment I1: u(z) = u + z thy, v(z) = v - z thx */
                if (sc.I1 != 0) {
                    L[(6 * i + 0) * n + 6 * j + 4] = L[(6 * j + 4) * n + 6 * i + 0] = sc.I1 * mij[i][j];
                    L[(6 * i + 1) * n + 6 * j + 3] = L[(6 * j + 3) * n + 6 * i + 1] = -sc.I1 * mij[i][j];
                }
            }
        to_global(&f, nn, L, M);
    }
    return 0;
}

int fea_shell_weights(const double (*x)[3], int nn, double *w)
{
    fea_frame f;
    for (int i = 0; i < nn; i++) w[i] = 0;
    if (fea_shell_frame(x, nn, &f)) return -1;
    double mij[4][4];
    mass_integrals(&f, nn, mij);
    for (int i = 0; i < nn; i++)
        for (int j = 0; j < nn; j++) w[i] += mij[i][j];   /* int N_i N_j summed over j: int N_i dA */
    return 0;
}

void fea_shell_pressure(const double (*x)[3], int nn, double p, double *fv)
{
    fea_frame f;
    double w[4];
    memset(fv, 0, sizeof(double) * 6 * (size_t)nn);
    if (fea_shell_weights(x, nn, w) || fea_shell_frame(x, nn, &f)) return;
    for (int i = 0; i < nn; i++)
        for (int k = 0; k < 3; k++) fv[6 * i + k] = p * w[i] * f.e[2][k];
}
