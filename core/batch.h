/* Many variants of one design: each run spec (a list of overrides) is
 * evaluated, prepared (FEA tables, through one store for the whole batch)
 * and solved over the design's one topology; the (variant, block) pieces of
 * a chunk of variants share the threads, so that a thousand small variants
 * keep two cores as busy as one large sweep does. Variants are handed to
 * the sink in order, whatever the thread count: the output is the same. */
#ifndef MS_BATCH_H
#define MS_BATCH_H
#include "solve.h"

/* One variant to run. */
typedef struct ms_run {
    const ms_override *ov;
    int nov;
    const char *label;           /* "vb=3e-06", for messages; NULL: the only variant */
} ms_run;

#define MS_BATCH_CHUNK 32        /* variants evaluated, solved and released together; the
                                  * chunks reuse the first one's result and row memory, new memory
                                  * whose page faults made 1,000 small variants 16 % slower at 256 */

/* Called for variant i once it is solved: `pre` on any thread, in any
 * order, and only for what is thread safe (formatting its output, into
 * storage of its own: i % MS_BATCH_CHUNK is free to use); then `sink`, for
 * i = 0, 1, ... in order, after the variant's messages are reported, on
 * the calling thread, while other threads go on solving the variants
 * after it. An error from either stops the batch with that status: the
 * variants before the one it came from have reached the sink, none after. */
typedef ms_status (*ms_sink)(void *ctx, int i, const ms_values *v, const ms_result *r);

/* MS_OK; MS_ERR_INPUT if a variant's values are bad or its models do not
 * build (reported); or the sink's status; kept as the run's (cm->status)
 * too. want_x keeps the unknowns in the results (raw output). pre may be
 * NULL. */
ms_status ms_batch(const ms_design *dsn, const ms_run *runs, int n, int want_x, ms_sink pre, ms_sink sink, void *ctx,
                   ms_common *cm);
/* The FEA models of runs (the first chunk of them), solved ahead in worker
 * processes into the run's store (cm->store) and reported nothing: for a
 * batch that will run them after another (the reference design a ref()
 * measure runs first, alone), so that its models are solved beside the
 * reference's. A run whose values are bad is left to its batch. */
void ms_batch_ahead(const ms_design *dsn, const ms_run *runs, int n, ms_common *cm);

#endif
