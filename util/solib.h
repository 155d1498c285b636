/* The shared objects msspice opens when a run first needs them (pagmo's shim,
 * the numerical libraries): looked for beside the file holding this code
 * (the program, or libmsspice.so) and in the places make install puts them. */
#ifndef MS_SOLIB_H
#define MS_SOLIB_H
#include <stddef.h>

/* file (a name such as "msspice-pagmo.so") opened RTLD_NOW | RTLD_LOCAL: from
 * the path in the environment variable env when it is set, else from the
 * first of DIR, DIR/.., DIR/../lib/msspice and DIR/msspice that has it, DIR
 * the directory of this code's file. NULL and why (the loader's message, or
 * where it was looked for) when none opened. */
void *ms_solib_open(const char *file, const char *env, char *why, size_t whylen);

#endif
