/* The table of util/numlib.h from the libraries this object is linked with:
 * in libmsspice, and alone as msspice-numeric.so, which the command opens. */
#define MS_NUMLIB_DIRECT
#include "numlib.h"
#include <stdio.h>

int ms_numlib_fill(ms_numlib_t *t, size_t size, char *why, size_t whylen)
{
    if (size != sizeof *t) {
        snprintf(why, whylen, "msspice-numeric.so is of another version (a table of %zu bytes, not %zu)",
                 sizeof *t, size);
        return -1;
    }
#define MS_NUMLIB_SET(f) t->f = f;
    MS_NUMLIB_NAMES(MS_NUMLIB_SET)
#undef MS_NUMLIB_SET
    return 0;
}
