/* util/share.c: every chunk of every job runs exactly once, with the helper
 * thread and without it, over many short jobs of every size (a helper that
 * wakes late must claim nothing of a job that has moved on), and a job's
 * results do not depend on which thread ran its chunks. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include "../../util/share.h"
#include "unit.h"

#define MAXC 64

typedef struct job { atomic_int hits[MAXC]; int gen; atomic_int wrong; } job;

static void count(void *ctx, int c)
{
    job *j = ctx;
    if (c < 0 || c >= MAXC) { atomic_fetch_add(&j->wrong, 1); return; }
    atomic_fetch_add(&j->hits[c], 1);
}

typedef struct sums { const double *x; double *out; int len; } sums;

static void partial(void *ctx, int c)
{
    sums *s = ctx;
    double t = 0;
    for (int i = 0; i < s->len; i++) t += s->x[(size_t)c * s->len + i] * (1 + 1e-3 * i);
    s->out[c] = t;
}

static int run_jobs(ms_share *sh, int njobs, char *why, size_t n)
{
    job *j = malloc(sizeof *j);
    for (int k = 0; k < njobs; k++) {
        int nc = k % (MAXC + 1);
        for (int c = 0; c < MAXC; c++) atomic_init(&j->hits[c], 0);
        atomic_init(&j->wrong, 0);
        ms_share_run(sh, count, j, nc);
        for (int c = 0; c < MAXC; c++) {
            int h = atomic_load(&j->hits[c]);
            if (h != (c < nc) || atomic_load(&j->wrong)) {
                snprintf(why, n, "job %d of %d chunks: chunk %d ran %d times", k, nc, c, h);
                free(j);
                return 0;
            }
        }
    }
    free(j);
    return 1;
}

int main(void)
{
    char why[128] = "";
    ms_share *sh = ms_share_start();
    CHECK("share.helper.all_once", run_jobs(sh, 20000, why, sizeof why), "%s", why);
    CHECK("share.serial.all_once", run_jobs(NULL, 2000, why, sizeof why), "%s", why);
    /* the same sums whoever runs the chunks */
    enum { NCH = 37, LEN = 5000 };
    double *x = malloc(sizeof(double) * NCH * LEN), a[NCH], b[NCH];
    for (int i = 0; i < NCH * LEN; i++) x[i] = sin(0.37 * i);
    sums s1 = {x, a, LEN}, s2 = {x, b, LEN};
    int same = 1;
    for (int r = 0; r < 200 && same; r++) {
        ms_share_run(sh, partial, &s1, NCH);
        ms_share_run(NULL, partial, &s2, NCH);
        same = !memcmp(a, b, sizeof a);
    }
    CHECK("share.same_bytes", same, "a chunk's sum depends on the thread that ran it");
    free(x);
    ms_share_stop(sh);
    ms_share_stop(NULL);
    return unit_failures != 0;
}
