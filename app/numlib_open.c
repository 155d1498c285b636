/* The command's ms_numlib_fill (util/numlib.h): the table from
 * msspice-numeric.so, opened on the first call that needs it, so that a run
 * that does no FEA, BEM or reduced-basis solve neither loads nor relocates
 * LAPACK, OpenBLAS, gfortran, ARPACK, MUMPS and CHOLMOD. Linked into the
 * program alone, in place of util/numlib_fill.c. */
#include "../util/numlib.h"
#include "../util/solib.h"
#include <dlfcn.h>
#include <stdio.h>

int ms_numlib_fill(ms_numlib_t *t, size_t size, char *why, size_t whylen)
{
    void *so = ms_solib_open("msspice-numeric.so", "MSSPICE_NUMERIC", why, whylen);
    if (!so) return -1;
    int (*fill)(ms_numlib_t *, size_t, char *, size_t);
    *(void **)&fill = dlsym(so, "ms_numlib_fill");
    if (!fill) {
        snprintf(why, whylen, "msspice-numeric.so lacks its entry point (it is of another version)");
        return -1;
    }
    return fill(t, size, why, whylen);
}
