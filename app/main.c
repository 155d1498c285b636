/* msspice: the command dispatch, and the one place where a status
 * (core/status.h) becomes the exit status: 0 success, 1 simulation or
 * comparison failure (and a write that failed, or a fault of msspice),
 * 2 bad usage or bad input (a file that cannot be read or made among it),
 * 3 out of memory. */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "../util/mpi.h"
#include "../util/xalloc.h"
#include "cli.h"

static int exit_status(ms_status st)
{
    switch (st) {
    case MS_OK: return 0;
    case MS_ERR_INPUT: return 2;
    case MS_ERR_NOMEM: return 3;
    case MS_ERR_SOLVE: case MS_ERR_IO: case MS_ERR_INTERNAL: break;
    }
    return 1;
}

/* Out of memory where no library call's guard unwinds it (the command's
 * OpenMP threads, a worker process): the command's end, status 3. write and
 * _exit: no stdio buffer, no atexit handler racing other threads. */
static void out_of_memory(void)
{
    static const char msg[] = "msspice: error: out of memory\n";
    if (write(2, msg, sizeof msg - 1) < 0) _exit(3);
    _exit(3);
}

static ms_status command(int argc, char **argv)
{
    static const struct { const char *name; ms_status (*run)(int, char **); } cmds[] = {
        {"run", ms_cmd_run}, {"diff", ms_cmd_diff}, {"ts", ms_cmd_ts}, {"spin", ms_cmd_spin}, {"modes", ms_cmd_modes}, {"plot", ms_cmd_plot},
        {"elements", ms_cmd_elements}, {"fit", ms_cmd_fit}, {"driver", ms_cmd_driver}, {"merge", ms_cmd_merge},
        {"align", ms_cmd_align},
    };
    if (argc < 2) return ms_usage(stderr, MS_ERR_INPUT);
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) return ms_usage(stdout, MS_OK);
    if (!strcmp(argv[1], "--version")) { puts("msspice " MS_VERSION); return MS_OK; }
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        if (strcmp(argv[1], cmds[i].name)) continue;
        for (int k = 2; k < argc; k++)   /* msspice CMD --help: that command's usage */
            if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h")) return ms_cmd_usage(stdout, cmds[i].name);
        return cmds[i].run(argc - 2, argv + 2);
    }
    fprintf(stderr, "msspice: error: unknown command '%s'\n", argv[1]);
    return ms_usage(stderr, MS_ERR_INPUT);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();   /* GSL reports through return values, which are checked, never by abort() */
    ms_oom_set_fallback(out_of_memory);
    ms_mpi_start(&argc, &argv);    /* a no-op unless built with MPI=1 */
    int rc = exit_status(command(argc, argv));
    ms_mpi_end();
    return rc;
}
