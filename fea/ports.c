#include "ports.h"
#include <math.h>
#include <stdlib.h>
#include "harmonic.h"
#include "../util/xalloc.h"

void fea_coil_weights(const fea_system *s, double *wc)
{
    for (int i = 0; i < s->n; i++) wc[i] = s->F != 0 ? s->f[i] / s->F : 0;
}

void fea_static_ports(const fea_system *s, const double *const *L, double X0[4])
{
    size_t n = (size_t)(s->n ? s->n : 1);
    double *x[2] = {ms_xmalloc(sizeof(double) * n), ms_xmalloc(sizeof(double) * n)};
    int bad = fea_static_loads(s, 2, L, x);
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            double v = 0;
            for (int k = 0; k < s->n && !bad; k++) v += L[i][k] * x[j][k];
            X0[2 * i + j] = bad ? NAN : v;
        }
    ms_free(x[0]);
    ms_free(x[1]);
}

double *fea_mass_z(const fea_system *s)
{
    double *dz = ms_xcalloc((size_t)(s->n ? s->n : 1), sizeof(double)), *mdz = ms_xcalloc((size_t)(s->n ? s->n : 1), sizeof(double));
    for (int i = 0; i < s->nn; i++) if (s->map[6 * i + 2] >= 0) dz[s->map[6 * i + 2]] = 1;
    fea_symv(s->M, dz, mdz);
    ms_free(dz);
    return mdz;
}
