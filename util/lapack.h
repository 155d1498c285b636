/* Calls into LAPACK and BLAS from code that may run on several threads at
 * once (a sweep's frequencies, several library calls). Debian's serial
 * OpenBLAS, which provides them, keeps its work buffers in one table
 * without a lock: two threads inside it at once may share a buffer and get
 * wrong answers now and then. MS_LAPACK(call) makes the call one thread at
 * a time. Each call is locked alone, with nothing of msspice's allocated
 * inside, so that an out-of-memory unwinding (util/xalloc.h) never leaves
 * the lock held. */
#ifndef MS_LAPACK_H
#define MS_LAPACK_H

#define MS_LAPACK(call)                           \
    do {                                          \
        _Pragma("omp critical(ms_lapack)") { call; } \
    } while (0)

#endif
