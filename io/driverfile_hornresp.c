/* Hornresp's driver data, in its two text layouts.
 *
 * The record (what Hornresp saves): "ID = ..." first, sections "|NAME:",
 * lines "Key = value"; the driver is the section |TRADITIONAL DRIVER
 * PARAMETER VALUES:, and |STATUS FLAGS: holds "Semi-Inductance Model Flag".
 * The parameter file (what manufacturers publish for Hornresp to import):
 * the driver's name on the first line, then "Key=value" lines, the
 * traditional block first; the line "Re'=" opens the semi-inductance
 * block (Re', Leb, Le, Ke, Rss, Rms, Ams), whose keys repeat some of the
 * first block's; the flags LossyLe=, SemiInductance=, Damping= follow.
 * Units: Sd cm^2, Bl T m, Cms m/N, Rms N s/m, Mmd g (the diaphragm and coil
 * without the air load, which Hornresp adds itself: YDRIVER's mmd=), Le mH,
 * Re ohm, Xmax mm, Pmax W (as YDRIVER's pe=), Nd the number of drivers (1).
 * Hornresp's own semi-inductance and lossy-Le coil models are none of
 * YDRIVER's and are refused; a decimal comma reads as a point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "driverfile_fmt.h"

static const df_field fields[] = {
    {"Sd", MS_DF_SD, 1e-4, "cm^2"},  {"Bl", MS_DF_BL, 1, "T m"},     {"Cms", MS_DF_CMS, 1, "m/N"},
    {"Rms", MS_DF_RMS, 1, "N s/m"},  {"Mmd", MS_DF_MMD, 1e-3, "g"},  {"Le", MS_DF_LE, 1e-3, "mH"},
    {"Re", MS_DF_RE, 1, "ohm"},      {"Xmax", MS_DF_XMAX, 1e-3, "mm"}, {"Pmax", MS_DF_PE, 1, "W"},
    {"Nd", MS_DF_ND, 1, ""},         {0},
};

static const char TRAD[] = "TRADITIONAL DRIVER PARAMETER VALUES:";

/* "Key = value" split in place: 1 with key and value set, 0 for another line */
static int keyval(char *s, char **key, char **val)
{
    char *eq = strchr(s, '=');
    if (!eq) return 0;
    *eq = 0;
    *key = df_trim(s);
    *val = df_trim(eq + 1);
    return 1;
}

static int is_record(const df_text *t)
{
    for (int i = 0; i < t->n; i++) {
        const char *s = t->line[i];
        while (*s == ' ' || *s == '\t') s++;
        if (!*s) continue;
        return !strncmp(s, "ID", 2) && s[2 + strspn(s + 2, " \t")] == '=';
    }
    return 0;
}

/* The parameter file: no '|' sections, and Mmd= and Sd= lines. */
static int is_param_file(const df_text *t)
{
    int mmd = 0, sd = 0;
    for (int i = 0; i < t->n; i++) {
        const char *s = t->line[i];
        while (*s == ' ' || *s == '\t') s++;
        if (*s == '|' || *s == '[' || *s == '{') return 0;
        size_t k = strcspn(s, "= \t");
        if (s[k + strspn(s + k, " \t")] != '=') continue;
        mmd |= k == 3 && !strncmp(s, "Mmd", 3);
        sd |= k == 2 && !strncmp(s, "Sd", 2);
    }
    return mmd && sd;
}

static int sniff(const df_text *t) { return is_record(t) || is_param_file(t); }

/* A flag line: a coil model YDRIVER does not have is refused. */
static int flag(const df_text *t, int line, const char *key, const char *val, ms_diag *dg)
{
    int semi = !strcasecmp(key, "Semi-Inductance Model Flag") || !strcasecmp(key, "SemiInductance");
    int lossy = !strcasecmp(key, "LossyLe");
    if ((semi || lossy) && atof(val) != 0) {
        ms_loc at = df_at(t, line, 1);
        ms_error(dg, &at, "Hornresp's %s model (%s = %s) is not one of YDRIVER's coil models (rle, lr2, semi): "
                 "clear the flag to import Le", semi ? "semi-inductance" : "lossy Le", key, val);
        return -1;
    }
    return 0;
}

static int read(ms_driverfile *df, const df_text *t, ms_diag *dg)
{
    int record = is_record(t), in_trad = !record, tline = 0, rc = 0;
    char section[128] = "";
    df->format = record ? "Hornresp record" : "Hornresp parameter file";
    for (int i = record ? 0 : 1; i < t->n && !rc; i++) {
        char *s = df_trim(t->line[i]), *key, *val;
        if (!*s) continue;
        if (record && *s == '|') {
            snprintf(section, sizeof section, "%s", df_trim(s + 1));
            in_trad = !strcmp(section, TRAD);
            if (in_trad) tline = i + 1;
            continue;
        }
        if (!keyval(s, &key, &val)) continue;    /* the record's comment lines */
        if (!record && !strcmp(key, "Re'")) in_trad = 0;
        if (!in_trad) {
            /* the record's other sections are the horn's and the source's, not the driver's */
            if (record && strcmp(section, "STATUS FLAGS:") && strncmp(section, "ADVANCED DRIVER", 15)) continue;
            if (flag(t, i + 1, key, val, dg)) rc = -1;
            else if (atof(val) != 0) df_ignore(df, key);
            continue;
        }
        const df_field *f = NULL;
        for (const df_field *q = fields; q->key && !f; q++)
            if (!strcmp(q->key, key)) f = q;     /* Hornresp's keys are case sensitive: Re and Re' */
        if (!f) { df_ignore(df, key); continue; }
        double x;
        if (df_number(t, i + 1, (int)(val - t->line[i]) + 1, key, val, &x, dg) || df_set(df, t, i + 1, f, x, dg)) rc = -1;
    }
    if (rc) return rc;
    if (record && !tline) {
        ms_loc at = df_at(t, 1, 1);
        ms_error(dg, &at, "no section |%s in the Hornresp record", TRAD);
        return -1;
    }
    if (df_require(df, t, record ? tline : 1, fields, record ? "|" "TRADITIONAL DRIVER PARAMETER VALUES:" : NULL, dg))
        return -1;
    if (!isnan(df->v[MS_DF_ND]) && df->v[MS_DF_ND] != 1) {
        ms_loc at = df_at(t, df->line[MS_DF_ND], 1);
        ms_error(dg, &at, "Nd = %g: one driver is imported; place several with X", df->v[MS_DF_ND]);
        return -1;
    }
    return 0;
}

const df_format ms_df_hornresp = {"Hornresp record", sniff, read};
