/* Everything msspice does with MPI (make MPI=1; without it one rank, and
 * these are no-ops): the process's place among the ranks, the two
 * collectives an optimiser's batches need, and a study's variants spread
 * over the ranks in chunks handed out dynamically (a rank that finishes
 * early takes the next), each chunk's output bytes sent to rank 0, which
 * writes them in chunk order, so that the files are the serial run's. */
#ifndef MS_UTIL_MPI_H
#define MS_UTIL_MPI_H
#include <stddef.h>

void ms_mpi_start(int *argc, char ***argv);
void ms_mpi_end(void);
int ms_mpi_rank(void);
int ms_mpi_size(void);
/* rank 0's n bytes at buf, to every rank's buf */
void ms_mpi_bcast(void *buf, size_t n);
/* every rank's n bytes at mine, to rank 0's all (size x n bytes, rank order) */
void ms_mpi_gather(const void *mine, size_t n, void *all);

/* What a chunk made: two output streams, its singular points, its status. */
typedef struct ms_chunk_out { char *s[2]; size_t n[2]; long nfail; int rc, rank; } ms_chunk_out;
/* Computes items first .. first+count-1 (any rank); the streams malloc'ed. */
typedef int (*ms_chunk_work)(void *ctx, int first, int count, ms_chunk_out *out);
/* Writes a chunk's output (rank 0, in chunk order); nonzero stops the writing. */
typedef int (*ms_chunk_write)(void *ctx, const ms_chunk_out *out);
/* Every rank calls it, with more than one rank (a build without MPI has
 * one: it returns -1); returns on rank 0 the first nonzero status of a
 * chunk or of a write, -1 (reported) for a chunk whose output is past 2 GB,
 * what one MPI message holds (0 on the other ranks). */
int ms_mpi_run(int n, ms_chunk_work work, ms_chunk_write write, void *ctx);


#endif
