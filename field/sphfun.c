#include "sphfun.h"
#include <math.h>

void fld_hankel_start(fld_hankel *h, double x)
{
    h->x = x;
    h->n = 0;
    h->rho = 1 / x + I;                 /* h_1/h_0, kept for n = 0 */
    h->inv_h = -I * x * cexp(I * x);    /* 1/(j e^{-jx}/x) */
    h->q = 1;
}

void fld_hankel_next(fld_hankel *h)
{
    if (h->n > 0) h->rho = (2 * h->n + 1) / h->x - 1 / h->rho;
    h->n++;
    h->inv_h /= h->rho;
    double r2 = creal(h->rho) * creal(h->rho) + cimag(h->rho) * cimag(h->rho);
    h->q /= r2;
}

double complex fld_hankel_h_over_dh(const fld_hankel *h)
{
    if (h->n == 0) return -1 / h->rho;     /* h_0' = -h_1 */
    return 1 / (1 / h->rho - (h->n + 1) / h->x);
}

void fld_legendre_start(fld_legendre *l, double mu)
{
    l->mu = mu;
    l->n = 0;
    l->p1 = 1;
    l->p = 1;
}

double fld_legendre_peek(const fld_legendre *l)
{
    if (l->n == 0) return l->mu;
    return ((2 * l->n + 1) * l->mu * l->p - l->n * l->p1) / (l->n + 1);
}

void fld_legendre_next(fld_legendre *l)
{
    double nx = fld_legendre_peek(l);
    l->p1 = l->p;
    l->p = nx;
    l->n++;
}
