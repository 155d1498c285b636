/* ns and instructions per number of ms_fmt_e (the util/numfmt.c it is
 * compiled with) and of snprintf("%.*e"), on three sets of 1,000,000 values:
 * numbers of the size output tables hold (1e-20 .. 1e20), random bit
 * patterns (every exponent, subnormals included) and the stepped bench's
 * kind (1e-8 .. 1e5). One line per set and digit count:
 *   set digits ns_fast ns_snprintf instructions_fast instructions_snprintf
 * (medians of REPEATS passes; instructions counted by perf_event_open,
 * which load disturbs less than time: "-" where the kernel refuses).
 *   fmtbench [REPEATS [SET]]   (default 5, every set) */
#include <linux/perf_event.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>
#include "numfmt.h"

#define N 1000000
static uint64_t state = 0x9e3779b97f4a7c15ull;
static uint64_t next(void) { state ^= state << 13; state ^= state >> 7; state ^= state << 17; return state; }
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static int cmp(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }

static volatile size_t sink;
static int counter = -1;

static long long instructions(void)
{
    long long c = 0;
    if (counter < 0 || read(counter, &c, sizeof c) != sizeof c) return -1;
    return c;
}

/* ns per number; *ins the instructions per number (-1: not counted) */
static double pass(const double *v, int digits, int use_printf, double *ins)
{
    char buf[64];
    size_t s = 0;
    long long c0 = instructions();
    double t0 = now();
    for (int i = 0; i < N; i++)
        s += use_printf ? (size_t)snprintf(buf, sizeof buf, "%.*e", digits - 1, v[i]) : (size_t)ms_fmt_e(buf, v[i], digits);
    double t = now() - t0;
    long long c1 = instructions();
    *ins = c0 < 0 || c1 < 0 ? -1 : (double)(c1 - c0) / N;
    sink += s;
    return t / N * 1e9;
}

static double median(double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp);
    return t[n / 2];
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 5;
    if (reps < 1 || reps > 101) reps = 5;
    double *v = malloc(N * sizeof *v), *t = malloc((size_t)reps * sizeof *t), *c = malloc((size_t)reps * sizeof *c);
    struct perf_event_attr pa = {.type = PERF_TYPE_HARDWARE, .size = sizeof pa, .config = PERF_COUNT_HW_INSTRUCTIONS,
                                 .exclude_kernel = 1, .exclude_hv = 1};
    counter = (int)syscall(SYS_perf_event_open, &pa, 0, -1, -1, 0);
    static const char *name[3] = {"tables", "randombits", "stepped"};
    static const int dg[3] = {16, 10, 6};
    for (int set = 0; set < 3; set++) {
        if (argc > 2 && strcmp(argv[2], name[set])) continue;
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
            double ns[2], in[2];
            for (int w = 0; w < 2; w++) {
                for (int r = 0; r < reps; r++) t[r] = pass(v, dg[d], w, &c[r]);
                ns[w] = median(t, reps);
                in[w] = median(c, reps);
            }
            printf("%s %d %.1f %.1f", name[set], dg[d], ns[0], ns[1]);
            if (in[0] < 0) printf(" - -\n");
            else printf(" %.0f %.0f\n", in[0], in[1]);
        }
    }
    free(v), free(t), free(c);
    return 0;
}
