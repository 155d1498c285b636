/* What the commands share: usage, option values, output files, and
 * loading a deck into its design. */
#ifndef MS_CLI_H
#define MS_CLI_H
#include <stdio.h>
#include "../lib/load.h"
#include "../util/ptable.h"

#include "../lib/msspice.h"
#define MS_VERSION MSSPICE_VERSION

/* The usage on f; returns rc. */
ms_status ms_usage(FILE *f, ms_status rc);
/* One command's usage (msspice CMD --help), MS_OK. */
ms_status ms_cmd_usage(FILE *f, const char *cmd);
/* The part of s before end ("20" of "20:2k") as a SPICE number in unit into
 * *v (buf holds the part); 0, or -1 after reporting. */
int ms_parse_range_end(const char *s, const char *end, const char *unit, char *buf, double *v);
/* A number option's value, a SPICE number as in a deck ("10m", "2.5k",
 * "1e-3"); 0, or -1 after reporting. */
int ms_parse_num(const char *opt, const char *s, double *v);
/* Where temporary files go: $TMPDIR if set and not empty, else /tmp. */
const char *ms_tmpdir(void);
/* The value of argv[*i] as -j N or -jN (advancing *i past N), NULL if
 * argv[*i] is not that option or N is missing. */
const char *ms_opt_threads(int argc, char **argv, int *i);
/* -j's value: a positive integer into *threads; 0, or -1 after reporting. */
int ms_parse_threads(const char *s, int *threads);
/* The same for a value in the SI unit unit ("kg", "m^3"): a unit word after
 * the number is an error with the SI spelling ("10g" of a mass is giga),
 * as on a Y-device. */
int ms_parse_si(const char *opt, const char *s, const char *unit, double *v);
/* path for writing; standard output for NULL or "-". NULL after reporting. */
FILE *ms_open_out(const char *path);
/* Closes what ms_open_out opened; nonzero (reported) if writing failed. */
int ms_close_out(FILE *f, const char *path);
/* A command's options ("run": -o, --format, ...), NULL for none. */
const ms_ptable *ms_cli_options(const char *cmd);
/* Reports an unknown option of command cmd the same way in every command,
 * with a did-you-mean among its options; returns
 * MS_ERR_INPUT. */
ms_status ms_bad_option(const char *cmd, const char *opt);

/* -D NAME=VALUE: an override of the design's top-level .param NAME, the
 * value an expression of the deck's parameters (kept in a). 0, or -1 after
 * reporting. */
int ms_parse_define(const char *arg, const ms_design *dsn, ms_arena *a, ms_diag *dg, ms_override *ov);

/* s as a gnuplot single-quoted string (' doubled). */
void ms_gnuplot_quoted(FILE *g, const char *s);

/* Each command: MS_OK, or the status after reporting; app/main.c makes it
 * the exit status. */
ms_status ms_cmd_run(int argc, char **argv);
ms_status ms_cmd_diff(int argc, char **argv);
ms_status ms_cmd_plot(int argc, char **argv);
ms_status ms_cmd_ts(int argc, char **argv);
ms_status ms_cmd_spin(int argc, char **argv);
ms_status ms_cmd_modes(int argc, char **argv);
ms_status ms_cmd_elements(int argc, char **argv);
ms_status ms_cmd_fit(int argc, char **argv);
ms_status ms_cmd_driver(int argc, char **argv);
ms_status ms_cmd_merge(int argc, char **argv);
ms_status ms_cmd_align(int argc, char **argv);

#endif
