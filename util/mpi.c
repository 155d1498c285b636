#include "mpi.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "xalloc.h"
#ifdef MS_MPI
#include <mpi.h>
#endif

static int rank, size = 1;

void ms_mpi_start(int *argc, char ***argv)
{
#ifdef MS_MPI
    int provided;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);   /* MPI from the main thread, OpenMP inside */
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    /* rank 0 speaks for the run: the others parse the same deck and would repeat its messages */
    if (rank && !freopen("/dev/null", "w", stderr)) return;
#else
    (void)argc, (void)argv;
#endif
}

void ms_mpi_end(void)
{
#ifdef MS_MPI
    MPI_Finalize();
#endif
}

int ms_mpi_rank(void) { return rank; }
int ms_mpi_size(void) { return size; }

void ms_mpi_bcast(void *buf, size_t n)
{
#ifdef MS_MPI
    MPI_Bcast(buf, (int)n, MPI_BYTE, 0, MPI_COMM_WORLD);
#else
    (void)buf, (void)n;
#endif
}

void ms_mpi_gather(const void *mine, size_t n, void *all)
{
#ifdef MS_MPI
    MPI_Gather(mine, (int)n, MPI_BYTE, all, (int)n, MPI_BYTE, 0, MPI_COMM_WORLD);
#else
    memcpy(all, mine, n);
#endif
}

#ifdef MS_MPI
static void chunk_free(ms_chunk_out *o) { free(o->s[0]); free(o->s[1]); memset(o, 0, sizeof *o); }

enum { TAG_CHUNK = 7 };
/* a chunk on the wire: its number, then the header, then the two streams */
typedef struct wire { int c, rc, rank; long nfail; size_t n[2]; } wire;

enum { TOO_LARGE = -1 };   /* a chunk's status: its output is past what one message holds */

static void send_chunk(int c, const ms_chunk_out *o)
{
    wire w = {c, o->rc, o->rank, o->nfail, {o->n[0], o->n[1]}};
    size_t len = sizeof w + o->n[0] + o->n[1];
    if (len > (size_t)0x7fffffff) {   /* rank 0 reports it and stops writing, as for a chunk that failed */
        w.rc = TOO_LARGE, w.n[0] = w.n[1] = 0;
        len = sizeof w;
    }
    char *buf = ms_xmalloc(len);
    memcpy(buf, &w, sizeof w);
    if (w.n[0]) memcpy(buf + sizeof w, o->s[0], o->n[0]);
    if (w.n[1]) memcpy(buf + sizeof w + o->n[0], o->s[1], o->n[1]);
    MPI_Send(buf, (int)len, MPI_BYTE, 0, TAG_CHUNK, MPI_COMM_WORLD);
    free(buf);
}

/* One message into its chunk's slot; the chunk's number. */
static int recv_chunk(ms_chunk_out *slots)
{
    MPI_Status st;
    int len;
    MPI_Probe(MPI_ANY_SOURCE, TAG_CHUNK, MPI_COMM_WORLD, &st);
    MPI_Get_count(&st, MPI_BYTE, &len);
    char *buf = ms_xmalloc((size_t)len);
    MPI_Recv(buf, len, MPI_BYTE, st.MPI_SOURCE, TAG_CHUNK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    wire w;
    memcpy(&w, buf, sizeof w);
    ms_chunk_out *o = &slots[w.c];
    *o = (ms_chunk_out){{NULL, NULL}, {w.n[0], w.n[1]}, w.nfail, w.rc, w.rank};
    for (int k = 0; k < 2; k++) {
        o->s[k] = ms_xmalloc(w.n[k] + 1);
        memcpy(o->s[k], buf + sizeof w + (k ? w.n[0] : 0), w.n[k]);
    }
    free(buf);
    return w.c;
}

/* Rank 0's turn for chunk c: written unless a chunk or a write failed
 * before; the status so far. A rank other than 0 speaks only through this
 * (its standard error is closed). */
static int take(ms_chunk_out *o, int c, int chunk, int rc, ms_chunk_write write, void *ctx)
{
    if (!rc && o->rc == TOO_LARGE)
        fprintf(stderr, "msspice: error: the output of variants %d to %d (rank %d) is past 2 GB, more than one MPI "
                "message holds: run more ranks, or shards (--shard)\n", c * chunk + 1, (c + 1) * chunk, o->rank);
    else if (!rc && o->rc && o->rank)
        fprintf(stderr, "msspice: error: rank %d failed (status %d) on variants %d to %d; run them alone (--shard or "
                "-D) to see why\n", o->rank, o->rc, c * chunk + 1, (c + 1) * chunk);
    if (!rc) rc = o->rc ? o->rc : write(ctx, o);
    chunk_free(o);
    return rc;
}
#endif

int ms_mpi_run(int n, ms_chunk_work work, ms_chunk_write write, void *ctx)
{
#ifdef MS_MPI
    int rank = ms_mpi_rank(), size = ms_mpi_size();
    /* chunks of about a sixteenth of a rank's share: small enough to balance, large enough to batch */
    int chunk = n / (16 * size);
    if (chunk < 1) chunk = 1;
    int nchunks = (n + chunk - 1) / chunk, rc = 0;
    /* each rank's first chunk is its own number, so that every rank works
     * however late it starts (rank 0's passive-target lock can keep a
     * slower rank from the counter for a short sweep); then the next
     * chunk's number: a counter in rank 0's memory, fetched and
     * incremented by any rank */
    int *counter;
    MPI_Win win;
    MPI_Win_allocate(rank ? 0 : (MPI_Aint)sizeof(int), sizeof(int), MPI_INFO_NULL, MPI_COMM_WORLD, &counter, &win);
    if (!rank) *counter = size;
    MPI_Barrier(MPI_COMM_WORLD);
    ms_chunk_out *slots = rank ? NULL : ms_xcalloc((size_t)nchunks, sizeof *slots);
    char *have = rank ? NULL : ms_xcalloc((size_t)nchunks, 1);
    int next = 0, one = 1;
    for (int turn = 0;; turn++) {
        int c = rank;
        if (turn) {
            MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
            MPI_Fetch_and_op(&one, &c, MPI_INT, 0, 0, MPI_SUM, win);
            MPI_Win_unlock(0, win);
        }
        if (c >= nchunks) break;
        ms_chunk_out o = {0};
        int first = c * chunk, count = first + chunk > n ? n - first : chunk;
        o.rc = work(ctx, first, count, &o);
        o.rank = rank;
        if (rank) { send_chunk(c, &o); chunk_free(&o); continue; }   /* o.rank set above */
        slots[c] = o, have[c] = 1;
        /* what the others sent meanwhile, and what can be written now */
        for (int flag = 1; flag;) {
            MPI_Iprobe(MPI_ANY_SOURCE, TAG_CHUNK, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
            if (flag) have[recv_chunk(slots)] = 1;
        }
        for (; next < nchunks && have[next]; next++) rc = take(&slots[next], next, chunk, rc, write, ctx);
    }
    if (!rank) {
        for (; next < nchunks; next++) {
            while (!have[next]) have[recv_chunk(slots)] = 1;
            rc = take(&slots[next], next, chunk, rc, write, ctx);
        }
        free(slots);
        free(have);
    }
    MPI_Win_free(&win);
    return rank ? 0 : rc;
#else
    (void)n, (void)work, (void)write, (void)ctx;   /* one rank: the caller runs the batch itself */
    return -1;
#endif
}
