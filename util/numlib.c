#include "numlib.h"
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

static ms_numlib_t table;
static char why[4 * 4096 + 256];
static int failed;
static pthread_once_t once = PTHREAD_ONCE_INIT;

static void fill(void)
{
    failed = ms_numlib_fill(&table, sizeof table, why, sizeof why) != 0;
}

const ms_numlib_t *ms_numlib(void)
{
    pthread_once(&once, fill);
    if (failed) {
        fprintf(stderr, "msspice: error: %s\n", why);
        exit(2);
    }
    return &table;
}
