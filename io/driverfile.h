/* Driver files of other programs, read into one driver's values in SI.
 *
 * Formats (each reader in its own file, io/driverfile_*.c; the layouts,
 * units and mass conventions are in docs/measured.md):
 *   - Hornresp: the record (ID = ..., "|TRADITIONAL DRIVER PARAMETER
 *     VALUES:") and the parameter file manufacturers publish for it (a
 *     name line, then Sd=, Bl=, Cms=, Rms=, Mmd=, Le=, Re=, ...);
 *   - WinISD .wdr: Key=Value lines in SI units;
 *   - Klippel LPM: the linear parameter table ("Electrical Parameters"
 *     first, then name, value, unit, description on each line);
 *   - .sdrv: a JSON object of SI values.
 * The format is told by the content (the extension only for .wdr, which
 * has no mark of its own). Every value the file states twice (fs, Qms, Qes,
 * Qts, Vas, Kms and Klippel's electrical equivalents beside the masses,
 * compliance and force factor) is checked against the others: a unit slip
 * in a file is an error, not a plausible wrong driver. */
#ifndef MS_DRIVERFILE_H
#define MS_DRIVERFILE_H
#include "../util/diag.h"

/* The values: those of YDRIVER's names first, then the ones only checked. */
enum {
    MS_DF_RE, MS_DF_LE, MS_DF_BL, MS_DF_MMS, MS_DF_MMD, MS_DF_CMS, MS_DF_RMS, MS_DF_SD, MS_DF_L2, MS_DF_R2,
    MS_DF_XMAX, MS_DF_PE, MS_DF_NYD,
    MS_DF_FS = MS_DF_NYD, MS_DF_QMS, MS_DF_QES, MS_DF_QTS, MS_DF_VAS, MS_DF_KMS, MS_DF_CMES, MS_DF_LCES, MS_DF_RES,
    MS_DF_ND, MS_DF_N
};
/* YDRIVER's parameter name of each of the first MS_DF_NYD values. */
extern const char *const ms_df_name[MS_DF_NYD];

typedef struct ms_driverfile {
    const char *format;          /* "Hornresp record", "WinISD file", ... */
    double v[MS_DF_N];           /* SI; NaN where the file has none */
    int line[MS_DF_N];           /* where each was read */
    char ignored[512];           /* the file's fields that give no value here, comma separated */
} ms_driverfile;

/* The air the checks of Vas assume (rho c^2, Pa): files compute Vas with
 * their own constants, so Vas is held to 10 %. */
#define MS_DF_RHOC2 (1.2 * 343.0 * 343.0)

/* Reads path. Errors point into it ("path:line:col: error: ..."), followed
 * by "included from" the location `from` (the card naming the file; NULL:
 * none); a value the file states twice that disagrees by 3 to 10 % is a
 * warning. Afterwards the driver has re, bl, cms, rms, sd, and mms or mmd
 * (Mms if the file gives both), all positive, le >= 0; l2 and r2 both or
 * neither. 0, or -1 after reporting. */
int ms_driverfile_read(ms_driverfile *df, const char *path, ms_diag *dg, const ms_loc *from);

#endif
