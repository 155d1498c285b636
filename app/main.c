/* msspice: the command dispatch. Exit status: 0 success, 1 simulation or
 * comparison failure, 2 bad usage or bad input, 3 out of memory. */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "mpi.h"

static int command(int argc, char **argv)
{
    static const struct { const char *name; int (*run)(int, char **); } cmds[] = {
        {"run", ms_cmd_run}, {"diff", ms_cmd_diff}, {"ts", ms_cmd_ts}, {"spin", ms_cmd_spin}, {"modes", ms_cmd_modes}, {"plot", ms_cmd_plot},
        {"elements", ms_cmd_elements}, {"fit", ms_cmd_fit}, {"driver", ms_cmd_driver}, {"merge", ms_cmd_merge},
        {"align", ms_cmd_align},
    };
    if (argc < 2) return ms_usage(stderr, 2);
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) return ms_usage(stdout, 0);
    if (!strcmp(argv[1], "--version")) { puts("msspice " MS_VERSION); return 0; }
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        if (strcmp(argv[1], cmds[i].name)) continue;
        for (int k = 2; k < argc; k++)   /* msspice CMD --help: that command's usage */
            if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h")) return ms_cmd_usage(stdout, cmds[i].name);
        return cmds[i].run(argc - 2, argv + 2);
    }
    fprintf(stderr, "msspice: error: unknown command '%s'\n", argv[1]);
    return ms_usage(stderr, 2);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();   /* GSL reports through return values, which are checked, never by abort() */
    ms_mpi_start(&argc, &argv);    /* a no-op unless built with MPI=1 */
    int rc = command(argc, argv);
    ms_mpi_end();
    return rc;
}
