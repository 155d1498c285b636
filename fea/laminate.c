/* Classical laminate theory for the shell's sections (fea/shell.h). */
#include "shell.h"
#include <math.h>
#include <string.h>

int fea_material_plies(const fea_material *m, fea_layer *out)
{
    if (m->nlayer > 0) {
        memcpy(out, m->layer, sizeof *out * (size_t)m->nlayer);
        return m->nlayer;
    }
    if (m->ortho) out[0] = (fea_layer){m->t, m->E, m->ey, m->nu, m->gxy, m->rho, m->theta};
    else out[0] = (fea_layer){m->t, m->E, m->E, m->nu, m->E / (2 * (1 + m->nu)), m->rho, 0};
    return 1;
}

/* The reduced stiffness of a ply in its own axes, rotated by th (radians:
 * the ply's axis 1 from the frame's x), Voigt order xx yy xy. */
static void ply_qbar(const fea_layer *p, double th, double Q[3][3])
{
    double nu21 = p->nu12 * p->e2 / p->e1, den = 1 - p->nu12 * nu21;
    double q11 = p->e1 / den, q22 = p->e2 / den, q12 = p->nu12 * p->e2 / den, q66 = p->g12;
    double c = cos(th), s = sin(th), c2 = c * c, s2 = s * s;
    Q[0][0] = q11 * c2 * c2 + 2 * (q12 + 2 * q66) * s2 * c2 + q22 * s2 * s2;
    Q[1][1] = q11 * s2 * s2 + 2 * (q12 + 2 * q66) * s2 * c2 + q22 * c2 * c2;
    Q[0][1] = Q[1][0] = (q11 + q22 - 4 * q66) * s2 * c2 + q12 * (s2 * s2 + c2 * c2);
    Q[0][2] = Q[2][0] = (q11 - q12 - 2 * q66) * s * c2 * c + (q12 - q22 + 2 * q66) * s2 * s * c;
    Q[1][2] = Q[2][1] = (q11 - q12 - 2 * q66) * s2 * s * c + (q12 - q22 + 2 * q66) * s * c2 * c;
    Q[2][2] = (q11 + q22 - 2 * q12 - 2 * q66) * s2 * c2 + q66 * (s2 * s2 + c2 * c2);
}

void fea_section_of(const fea_material *m, double psi, fea_section *s)
{
    fea_layer L[FEA_MAX_LAYERS];
    int n = fea_material_plies(m, L);
    memset(s, 0, sizeof *s);
    for (int k = 0; k < n; k++) s->t += L[k].t;
    double z0 = -s->t / 2;
    for (int k = 0; k < n; k++) {
        double z1 = z0 + L[k].t, d1 = z1 - z0, d2 = (z1 * z1 - z0 * z0) / 2, d3 = (z1 * z1 * z1 - z0 * z0 * z0) / 3;
        double Q[3][3];
        ply_qbar(&L[k], psi + L[k].theta * M_PI / 180, Q);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                s->A[i][j] += Q[i][j] * d1;
                s->B[i][j] += Q[i][j] * d2;
                s->D[i][j] += Q[i][j] * d3;
            }
        s->I0 += L[k].rho * d1;
        s->I1 += L[k].rho * d2;
        s->I2 += L[k].rho * d3;
        z0 = z1;
    }
}

void fea_material_bending(const fea_material *m, double *dmin, double *mu)
{
    fea_section s;
    *dmin = INFINITY;
    for (int k = 0; k < 12; k++) {   /* D11 along directions 15 degrees apart */
        fea_section_of(m, k * M_PI / 12, &s);
        if (s.D[0][0] < *dmin) *dmin = s.D[0][0];
    }
    *mu = s.I0;
}
