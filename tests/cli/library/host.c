/* A host of the library for tests/cli/library.sh. host DECK OUT [THREADS]:
 * runs DECK once (its status on standard output, whatever it is: out of
 * memory under the failing-malloc shim included), then again on THREADS
 * threads at once (default 1) over one deck object, and writes the first
 * of those runs' numbers to OUT (%.17g, a line a value); exit 1 if the
 * threads' numbers differ bit for bit or a rerun fails. The shim fails one
 * allocation a process: a call after one that ran out of memory is retried
 * once. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <msspice.h>

static msspice_deck *deck;
static msspice_result *res[8];

static void *job(void *arg)
{
    int st;
    res[(long)arg] = msspice_run(deck, 0, NULL, NULL, &st);
    if (st == MSSPICE_ERR_NOMEM) {   /* a failing allocation of the shim's: once a process */
        msspice_result_free(res[(long)arg]);
        res[(long)arg] = msspice_run(deck, 0, NULL, NULL, &st);
    }
    return NULL;
}

static int same(const msspice_result *a, const msspice_result *b)
{
    if (msspice_result_variants(a) != msspice_result_variants(b) || msspice_result_columns(a) != msspice_result_columns(b))
        return 0;
    for (int v = 0; v < msspice_result_variants(a); v++) {
        int n = msspice_result_points(a, v);
        if (n != msspice_result_points(b, v) || memcmp(msspice_result_freq(a, v), msspice_result_freq(b, v), sizeof(double) * n))
            return 0;
        for (int c = 0; c < msspice_result_columns(a); c++)
            if (memcmp(msspice_result_column(a, v, c), msspice_result_column(b, v, c), sizeof(double) * n)) return 0;
        for (int m = 0; m < msspice_result_measures(a); m++) {
            double x = msspice_result_measure(a, v, m), y = msspice_result_measure(b, v, m);
            if (memcmp(&x, &y, sizeof x)) return 0;
        }
    }
    return 1;
}

int main(int argc, char **argv)
{
    int nt = argc > 3 ? atoi(argv[3]) : 1, st = -1, st2 = -1;
    msspice_deck *d = msspice_deck_open(argv[1], &st);
    msspice_result *r = d ? msspice_run(d, 0, NULL, NULL, &st2) : NULL;
    const char *said = st == MSSPICE_ERR_NOMEM ? msspice_deck_diagnostics(d) : msspice_result_diagnostics(r);
    int oom = st == MSSPICE_ERR_NOMEM || (r && msspice_result_status(r) == MSSPICE_ERR_NOMEM);
    printf("open %d run %d%s\n", st, r ? msspice_result_status(r) : st2,
           d && oom && !strstr(said, "msspice: error: out of memory\n") ? " (no message)" : "");
    msspice_result_free(r);
    msspice_deck_free(d);
    deck = msspice_deck_open(argv[1], &st);   /* the host goes on */
    if (st == MSSPICE_ERR_NOMEM) { msspice_deck_free(deck); deck = msspice_deck_open(argv[1], &st); }
    if (!deck || st) { printf("reopen: %s\n", msspice_status_string(st)); return 1; }
    pthread_t t[8];
    int made[8] = {0};
    for (long i = 0; i < nt; i++)
        if (!(made[i] = !pthread_create(&t[i], NULL, job, (void *)i))) job((void *)i);   /* the shim's failure */
    for (int i = 0; i < nt; i++)
        if (made[i]) pthread_join(t[i], NULL);
    int bad = 0;
    for (int i = 0; i < nt; i++) {
        if (!res[i] || msspice_result_status(res[i])) { printf("rerun %d: %s\n", i, msspice_status_string(msspice_result_status(res[i]))); bad = 1; }
        else if (!same(res[0], res[i])) { printf("thread %d differs\n", i); bad = 1; }
    }
    FILE *f = fopen(argv[2], "w");
    if (!f) f = fopen(argv[2], "w");   /* the shim's one failure */
    for (int v = 0; !bad && v < msspice_result_variants(res[0]); v++)
        for (int c = 0; c < msspice_result_columns(res[0]); c++)
            for (int k = 0; k < msspice_result_points(res[0], v); k++) fprintf(f, "%.17g\n", msspice_result_column(res[0], v, c)[k]);
    fclose(f);
    for (int i = 0; i < nt; i++) msspice_result_free(res[i]);
    msspice_deck_free(deck);
    return bad;
}
