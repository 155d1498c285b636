/* A second thread that takes a share of short, repeated jobs, each cut into
 * chunks: the caller and the helper claim chunks one at a time from a
 * common counter, and the caller waits only for a chunk the helper has
 * claimed and not finished. A helper the scheduler keeps waiting (a loaded
 * machine) takes nothing, and costs nothing: there is no team to gather and
 * no spinning while idle (it sleeps between jobs). Which thread runs a
 * chunk changes nothing: each chunk writes its own outputs, so results are
 * the same with or without the helper. */
#ifndef MS_SHARE_H
#define MS_SHARE_H

typedef struct ms_share ms_share;
typedef void (*ms_share_fn)(void *ctx, int chunk);

/* A helper, or NULL where there is no second CPU to give it, OpenMP's
 * thread count is 1 (OMP_NUM_THREADS=1, or a worker process of -j N), or
 * the thread cannot be made, or under a library call's guard
 * (util/xalloc.h: an unwinding would free the helper's state beneath it):
 * ms_share_run then runs every chunk itself. */
ms_share *ms_share_start(void);
/* fn(ctx, c) for c = 0 .. nchunks - 1, all done on return. */
void ms_share_run(ms_share *sh, ms_share_fn fn, void *ctx, int nchunks);
void ms_share_stop(ms_share *sh);

#endif
