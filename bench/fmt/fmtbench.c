/* ns per number of ms_fmt_e (the util/numfmt.c it is compiled with) and of
 * snprintf("%.*e"), on three sets of 1,000,000 values: numbers of the size
 * output tables hold (1e-20 .. 1e20), random bit patterns (every exponent,
 * subnormals included) and the stepped bench's kind (1e-8 .. 1e5).
 * Prints one line per set and digit count: set digits ns_fast ns_snprintf.
 *   fmtbench [REPEATS]   (the median of REPEATS passes, default 5) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "numfmt.h"

#define N 1000000
static uint64_t state = 0x9e3779b97f4a7c15ull;
static uint64_t next(void) { state ^= state << 13; state ^= state >> 7; state ^= state << 17; return state; }
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static int cmp(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }

static volatile size_t sink;

static double pass(const double *v, int digits, int use_printf)
{
    char buf[64];
    size_t s = 0;
    double t0 = now();
    for (int i = 0; i < N; i++)
        s += use_printf ? (size_t)snprintf(buf, sizeof buf, "%.*e", digits - 1, v[i]) : (size_t)ms_fmt_e(buf, v[i], digits);
    double t = now() - t0;
    sink += s;
    return t / N * 1e9;
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 5;
    if (reps < 1 || reps > 101) reps = 5;
    double *v = malloc(N * sizeof *v), *t = malloc((size_t)reps * sizeof *t);
    static const char *name[3] = {"tables", "randombits", "stepped"};
    static const int dg[3] = {16, 10, 6};
    for (int set = 0; set < 3; set++) {
        for (int i = 0; i < N; i++) {
            if (set == 0) v[i] = ldexp((double)(next() >> 11), -53) * pow(10, (double)(next() % 40) - 20);
            else if (set == 1) {
                uint64_t u;
                do u = next(); while (((u >> 52) & 0x7ff) == 0x7ff);
                memcpy(&v[i], &u, sizeof u);
            } else v[i] = ldexp((double)(next() >> 11), -53) * pow(10, (double)(next() % 13) - 8);
            if (set != 1 && next() & 1) v[i] = -v[i];
        }
        for (int d = 0; d < 3; d++) {
            double fast, slow;
            for (int r = 0; r < reps; r++) t[r] = pass(v, dg[d], 0);
            qsort(t, (size_t)reps, sizeof *t, cmp);
            fast = t[reps / 2];
            for (int r = 0; r < reps; r++) t[r] = pass(v, dg[d], 1);
            qsort(t, (size_t)reps, sizeof *t, cmp);
            slow = t[reps / 2];
            printf("%s %d %.1f %.1f\n", name[set], dg[d], fast, slow);
        }
    }
    free(v), free(t);
    return 0;
}
