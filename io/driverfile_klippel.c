/* Klippel's LPM (linear parameter measurement) table, as exported as
 * text: "Electrical Parameters" on the first line, then one parameter a
 * line, "name value unit description", separated by tabs (or by blanks:
 * the name is then the words before the first number), with heading lines
 * between ("Mechanical Parameters", "(using laser)", "Loss factors").
 * The unit of each line is read and converted (Ohm, mH, uF, Hz, g, kg/s,
 * mm/N, N/mm, N/A, l, cm^2 as Klippel writes them, and the other SI
 * prefixes of the same quantity; the micro and superscript signs in UTF-8
 * or Latin-1). Le, L2 and R2 are Klippel's LR-2 coil model, Re + j w Le +
 * (j w L2 || R2): YDRIVER's model=lr2. Mms includes the air load
 * (YDRIVER's mms=); "Mmd (Sd)", the mass without it, is then not used.
 * fs, Kms, Qms, Qes, Qts, Vas and the electrical equivalents Cmes = Mms/Bl^2,
 * Lces = Cms Bl^2, Res = Bl^2/Rms are checked against the rest. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "driverfile_fmt.h"

typedef enum { K_NONE, K_RES, K_IND, K_CAP, K_FREQ, K_MASS, K_RMECH, K_COMPL, K_STIFF, K_BL, K_AREA, K_VOL } kind;
/* the names and units as Klippel writes them (scale: the unit is read from each line) */
static const df_field fields[] = {
    {"Re", MS_DF_RE, 1, "Ohm"},       {"Le", MS_DF_LE, 1, "mH"},       {"L2", MS_DF_L2, 1, "mH"},
    {"R2", MS_DF_R2, 1, "Ohm"},       {"Cmes", MS_DF_CMES, 1, "uF"},   {"Lces", MS_DF_LCES, 1, "mH"},
    {"Res", MS_DF_RES, 1, "Ohm"},     {"fs", MS_DF_FS, 1, "Hz"},       {"Mms", MS_DF_MMS, 1, "g"},
    {"Mmd (Sd)", MS_DF_MMD, 1, "g"},  {"Rms", MS_DF_RMS, 1, "kg/s"},   {"Cms", MS_DF_CMS, 1, "mm/N"},
    {"Kms", MS_DF_KMS, 1, "N/mm"},    {"Bl", MS_DF_BL, 1, "N/A"},      {"Qms", MS_DF_QMS, 1, ""},
    {"Qes", MS_DF_QES, 1, ""},        {"Qts", MS_DF_QTS, 1, ""},       {"Vas", MS_DF_VAS, 1, "l"},
    {"Sd", MS_DF_SD, 1, "cm^2"},      {0},
};
static const kind kinds[] = {K_RES,  K_IND,   K_IND,   K_RES,  K_CAP,  K_IND,  K_RES,  K_FREQ, K_MASS, K_MASS,
                             K_RMECH, K_COMPL, K_STIFF, K_BL,  K_NONE, K_NONE, K_NONE, K_VOL,  K_AREA};
static const char *const kind_name[] = {"", "resistance", "inductance", "capacitance", "frequency", "mass",
                                        "mechanical resistance", "compliance", "stiffness", "force factor",
                                        "area", "volume"};

/* Units by kind, normalised (lower case, no blanks, '*' or '^'; micro as
 * u, superscripts as digits), with their factor to SI. */
typedef struct unit { kind k; const char *u; double f; } unit;
static const unit units[] = {
    {K_RES, "ohm", 1},      {K_RES, "mohm", 1e-3},  {K_RES, "kohm", 1e3},     {K_IND, "h", 1},
    {K_IND, "mh", 1e-3},    {K_IND, "uh", 1e-6},    {K_CAP, "f", 1},          {K_CAP, "mf", 1e-3},
    {K_CAP, "uf", 1e-6},    {K_CAP, "nf", 1e-9},    {K_FREQ, "hz", 1},        {K_FREQ, "khz", 1e3},
    {K_MASS, "kg", 1},      {K_MASS, "g", 1e-3},    {K_MASS, "mg", 1e-6},     {K_RMECH, "kg/s", 1},
    {K_RMECH, "ns/m", 1},   {K_COMPL, "m/n", 1},    {K_COMPL, "mm/n", 1e-3},  {K_COMPL, "um/n", 1e-6},
    {K_STIFF, "n/m", 1},    {K_STIFF, "n/mm", 1e3}, {K_BL, "n/a", 1},         {K_BL, "tm", 1},
    {K_AREA, "m2", 1},      {K_AREA, "cm2", 1e-4},  {K_AREA, "mm2", 1e-6},    {K_VOL, "m3", 1},
    {K_VOL, "l", 1e-3},     {K_VOL, "liter", 1e-3}, {K_VOL, "litre", 1e-3},   {K_VOL, "dm3", 1e-3},
    {K_VOL, "cm3", 1e-6},   {0, NULL, 0},
};

static void norm_unit(const char *s, char *out, size_t cap)
{
    size_t n = 0;
#define PUT(str) do { for (const char *q_ = (str); *q_ && n + 1 < cap; q_++) out[n++] = *q_; } while (0)
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (p[0] == 0xc2 && (p[1] == 0xb5 || p[1] == 0xb2 || p[1] == 0xb3)) p++;  /* UTF-8 micro, two, three */
        if (p[0] == 0xce && p[1] == 0xbc) { p++; PUT("u"); }                    /* UTF-8 Greek mu */
        else if (p[0] == 0xce && p[1] == 0xa9) { p++; PUT("ohm"); }              /* UTF-8 Omega */
        else if (*p == 0xb5) PUT("u");                                           /* Latin-1 */
        else if (*p == 0xb2) PUT("2");
        else if (*p == 0xb3) PUT("3");
        else if (*p != ' ' && *p != '*' && *p != '^' && *p != '.') { char c[2] = {(char)tolower(*p), 0}; PUT(c); }
    }
#undef PUT
    out[n] = 0;
}

static int sniff(const df_text *t)
{
    for (int i = 0; i < t->n; i++) {
        const char *s = t->line[i];
        s += strspn(s, " \t\"");
        if (!*s) continue;
        return !strncasecmp(s, "Electrical Parameters", 21);
    }
    return 0;
}

/* 1 if the whole of s (up to end) is a number */
static int numeric(const char *s, const char *end)
{
    double x;
    return df_parse(s, (size_t)(end - s), &x);
}

/* The line's name, value and unit (in place): 0 for a line without a value. */
static int split(char *s, char **key, char **val, int *vcol, char **unit)
{
    char *line = s;
    *unit = "";
    if (strchr(s, '\t')) {
        char *f[4] = {s, NULL, NULL, NULL};
        int n = 1;
        for (char *p = s; *p && n < 4; p++)
            if (*p == '\t') { *p = 0; f[n++] = p + 1; }
        if (n < 2) return 0;
        *key = df_trim(f[0]);
        *val = df_trim(f[1]);
        *vcol = (int)(*val - line) + 1;
        if (n > 2) *unit = df_trim(f[2]);
        return **val && numeric(*val, *val + strlen(*val));
    }
    /* blanks: the words up to the first number are the name */
    char *p = s;
    while (*p) {
        p += strspn(p, " ");
        char *e = p + strcspn(p, " ");
        if (e > p && numeric(p, e) && p > s) {
            *key = s;
            p[-1] = 0;
            *key = df_trim(*key);
            *val = p;
            *vcol = (int)(p - line) + 1;
            if (*e) {
                *e = 0;
                char *u = e + 1;
                u += strspn(u, " ");
                u[strcspn(u, " ")] = 0;
                *unit = u;
            }
            return 1;
        }
        p = e;
    }
    return 0;
}

static int read(ms_driverfile *df, const df_text *t, ms_diag *dg)
{
    int first = 0;
    while (first < t->n && !*df_trim(t->line[first])) first++;
    for (int i = first + 1; i < t->n; i++) {
        char *key, *val, *u;
        int vcol;
        if (!split(t->line[i], &key, &val, &vcol, &u)) continue;    /* a heading */
        char kn[64];
        size_t n = 0;
        for (const char *p = key; *p && n + 1 < sizeof kn; p++)   /* blanks collapsed: "Mmd  (Sd)" */
            if (*p != ' ' || (n && kn[n - 1] != ' ')) kn[n++] = *p;
        kn[n] = 0;
        const df_field *f = df_find(fields, kn);
        if (!f) { df_ignore(df, kn); continue; }
        double x, scale = 1;
        if (df_number(t, i + 1, vcol, f->key, val, &x, dg)) return -1;
        kind k = kinds[f - fields];
        if (k != K_NONE) {
            char nu[32];
            norm_unit(u, nu, sizeof nu);
            const unit *m = NULL;
            for (const unit *q = units; q->u && !m; q++)
                if (q->k == k && !strcmp(q->u, nu)) m = q;
            if (!m) {
                ms_loc at = df_at(t, i + 1, *u ? (int)(u - t->line[i]) + 1 : vcol);
                if (*u) ms_error(dg, &at, "%s: '%.20s' is not a unit of %s (Klippel writes %s)", f->key, u,
                                 kind_name[k], f->unit);
                else ms_error(dg, &at, "%s has no unit: Klippel's table gives one on each line (%s)", f->key, f->unit);
                return -1;
            }
            scale = m->f;
        }
        df_field one = {f->key, f->id, scale, f->unit};
        if (df_set(df, t, i + 1, &one, x, dg)) return -1;
    }
    if (!isnan(df->v[MS_DF_MMS]) && !isnan(df->v[MS_DF_MMD])) {
        df->v[MS_DF_MMD] = NAN;      /* Mms, the fitted mass, is used */
        df_ignore(df, "Mmd (Sd)");
    }
    return df_require(df, t, first + 1, fields, NULL, dg);
}

const df_format ms_df_klippel = {"Klippel LPM table", sniff, read};
