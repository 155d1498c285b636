/* WinISD's driver file (.wdr): "Key=Value" lines (an INI file: [section]
 * lines and ; comments may stand between them), every value in SI units:
 * Re ohm, Le H, BL T m, Sd m^2, Cms m/N, Mms kg (the moving mass with its
 * air load, as Thiele-Small parameters are stated: YDRIVER's mms=), Rms
 * N s/m, Xmax m, Pe W; fs Hz, Qms, Qes, Qts and Vas m^3 are checked against
 * the rest. Keys are read without regard to case; text fields (the maker,
 * the model, a comment) and fields without a YDRIVER value are listed as
 * ignored. A zero is a field left blank. A decimal comma reads as a point.
 * The format has no mark of its own: a file is read as WinISD's by its
 * extension .wdr, or by Mms= and BL= lines. */
#include <string.h>
#include <strings.h>
#include "driverfile_fmt.h"

static const df_field fields[] = {
    {"Re", MS_DF_RE, 1, "ohm"},   {"Le", MS_DF_LE, 1, "H"},        {"BL", MS_DF_BL, 1, "T m"},
    {"Sd", MS_DF_SD, 1, "m^2"},   {"Cms", MS_DF_CMS, 1, "m/N"},    {"Mms", MS_DF_MMS, 1, "kg"},
    {"Rms", MS_DF_RMS, 1, "N s/m"}, {"Xmax", MS_DF_XMAX, 1, "m"},  {"Pe", MS_DF_PE, 1, "W"},
    {"Fs", MS_DF_FS, 1, "Hz"},    {"Qms", MS_DF_QMS, 1, ""},       {"Qes", MS_DF_QES, 1, ""},
    {"Qts", MS_DF_QTS, 1, ""},    {"Vas", MS_DF_VAS, 1, "m^3"},    {0},
};
static const char *const text_keys[] = {"Manufacturer", "Brand", "Model", "Comment", "Name", NULL};

static int sniff(const df_text *t)
{
    size_t n = strlen(t->path);
    if (n > 4 && !strcasecmp(t->path + n - 4, ".wdr")) return 1;
    int mms = 0, bl = 0;
    for (int i = 0; i < t->n; i++) {
        const char *s = t->line[i];
        s += strspn(s, " \t");
        mms |= !strncasecmp(s, "Mms", 3) && s[3 + strspn(s + 3, " \t")] == '=';
        bl |= !strncasecmp(s, "BL", 2) && s[2 + strspn(s + 2, " \t")] == '=';
    }
    return mms && bl;
}

static int read(ms_driverfile *df, const df_text *t, ms_diag *dg)
{
    for (int i = 0; i < t->n; i++) {
        char *s = df_trim(t->line[i]);
        if (!*s || *s == ';' || *s == '#' || *s == '[') continue;
        char *eq = strchr(s, '=');
        if (!eq) {
            ms_loc at = df_at(t, i + 1, (int)(s - t->line[i]) + 1);
            ms_error(dg, &at, "expected Key=Value, found '%.40s'", s);
            return -1;
        }
        *eq = 0;
        char *key = df_trim(s), *val = df_trim(eq + 1);
        int text = 0;
        for (int k = 0; text_keys[k]; k++) text |= !strcasecmp(key, text_keys[k]);
        if (text) continue;
        const df_field *f = df_find(fields, key);
        if (!f) { df_ignore(df, key); continue; }
        double x;
        if (df_number(t, i + 1, (int)(val - t->line[i]) + 1, key, val, &x, dg) || df_set(df, t, i + 1, f, x, dg))
            return -1;
    }
    return df_require(df, t, 1, fields, NULL, dg);
}

const df_format ms_df_winisd = {"WinISD file", sniff, read};
