/* The .sdrv driver file: one JSON object whose members are the driver's
 * values in SI units, "Re" ohm, "Le" H, "Bl" T m, "Sd" m^2, "Cms" m/N,
 * "Mms" kg (with the air load: YDRIVER's mms=), "Rms" N s/m, "Xmax" m,
 * "Pe" W; "Fs" Hz, "Qms", "Qes", "Qts" and "Vas" m^3 are checked against
 * the rest. Names are read without regard to case; strings (a name, the
 * maker), nested objects and arrays, and members without a YDRIVER value
 * are passed over (the latter listed as ignored). The JSON is read
 * strictly (RFC 8259), errors at their line and column. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "driverfile_fmt.h"

static const df_field fields[] = {
    {"Re", MS_DF_RE, 1, "ohm"},     {"Le", MS_DF_LE, 1, "H"},       {"Bl", MS_DF_BL, 1, "T m"},
    {"Sd", MS_DF_SD, 1, "m^2"},     {"Cms", MS_DF_CMS, 1, "m/N"},   {"Mms", MS_DF_MMS, 1, "kg"},
    {"Rms", MS_DF_RMS, 1, "N s/m"}, {"Xmax", MS_DF_XMAX, 1, "m"},   {"Pe", MS_DF_PE, 1, "W"},
    {"Fs", MS_DF_FS, 1, "Hz"},      {"Qms", MS_DF_QMS, 1, ""},      {"Qes", MS_DF_QES, 1, ""},
    {"Qts", MS_DF_QTS, 1, ""},      {"Vas", MS_DF_VAS, 1, "m^3"},   {0},
};

typedef struct js {
    const df_text *t;
    ms_diag *d;
    int ln, col;                 /* 0-based line, 0-based byte in it */
} js;

static int peek(js *j)
{
    for (;;) {
        if (j->ln >= j->t->n) return -1;
        const char *s = j->t->line[j->ln];
        while (s[j->col] == ' ' || s[j->col] == '\t' || s[j->col] == '\r') j->col++;
        if (s[j->col]) return (unsigned char)s[j->col];
        j->ln++, j->col = 0;
    }
}

static int fail(js *j, const char *what)
{
    ms_loc at = df_at(j->t, j->ln + 1, j->col + 1);
    if (j->ln >= j->t->n) {      /* at the end: the last line */
        at.line = j->t->n ? j->t->n : 1, at.col = 1;
        what = "the file ends inside its object";
    }
    ms_error(j->d, &at, "%s", what);
    return -1;
}

/* A string (the cursor on its quote) into buf, cut to cap - 1 bytes. */
static int string(js *j, char *buf, size_t cap)
{
    const char *s = j->t->line[j->ln];
    size_t n = 0;
    for (int c = j->col + 1;; c++) {
        unsigned char ch = (unsigned char)s[c];
        if (!ch) { j->col = c; return fail(j, "a string that does not end on its line"); }
        if (ch < 0x20) { j->col = c; return fail(j, "a control character inside a string"); }
        if (ch == '"') { j->col = c + 1; break; }
        if (ch == '\\') {
            c++;
            if (!s[c] || !strchr("\"\\/bfnrtu", s[c])) { j->col = c; return fail(j, "a bad escape in a string"); }
            if (s[c] == 'u') {
                for (int k = 1; k <= 4; k++)
                    if (!isxdigit((unsigned char)s[c + k])) { j->col = c; return fail(j, "a bad \\u escape in a string"); }
                c += 4;
                ch = '?';
            } else ch = (unsigned char)s[c];
        }
        if (n + 1 < cap) buf[n++] = (char)ch;
    }
    buf[n] = 0;
    return 0;
}

/* A JSON number (strict form) at the cursor: 0 and *x, or -1. */
static int number(js *j, double *x)
{
    const char *s = j->t->line[j->ln], *p = s + j->col, *q = p;
    if (*q == '-') q++;
    if (*q == '0') q++;
    else if (isdigit((unsigned char)*q)) while (isdigit((unsigned char)*q)) q++;
    else return fail(j, "expected a value");
    if (*q == '.') {
        q++;
        if (!isdigit((unsigned char)*q)) return fail(j, "a number with no digit after its point");
        while (isdigit((unsigned char)*q)) q++;
    }
    if (*q == 'e' || *q == 'E') {
        q++;
        if (*q == '+' || *q == '-') q++;
        if (!isdigit((unsigned char)*q)) return fail(j, "a number with no digit in its exponent");
        while (isdigit((unsigned char)*q)) q++;
    }
    *x = strtod(p, NULL);
    j->col = (int)(q - s);
    return 0;
}

static int value(js *j, int depth);

static int word(js *j, const char *w)
{
    size_t n = strlen(w);
    if (strncmp(j->t->line[j->ln] + j->col, w, n)) return fail(j, "expected a value");
    j->col += (int)n;
    return 0;
}

/* Any value, passed over. */
static int value(js *j, int depth)
{
    if (depth > 64) return fail(j, "nesting deeper than 64 levels");
    int c = peek(j);
    char buf[8];
    double x;
    if (c == '"') return string(j, buf, sizeof buf);
    if (c == 't') return word(j, "true");
    if (c == 'f') return word(j, "false");
    if (c == 'n') return word(j, "null");
    if (c == '{' || c == '[') {
        int close = c == '{' ? '}' : ']';
        j->col++;
        if (peek(j) == close) { j->col++; return 0; }
        for (;;) {
            if (close == '}') {
                if (peek(j) != '"') return fail(j, "expected a member name in quotes");
                char key[8];
                if (string(j, key, sizeof key)) return -1;
                if (peek(j) != ':') return fail(j, "expected ':' after a member name");
                j->col++;
            }
            if (value(j, depth + 1)) return -1;
            c = peek(j);
            if (c == close) { j->col++; return 0; }
            if (c != ',') return fail(j, close == '}' ? "expected ',' or '}'" : "expected ',' or ']'");
            j->col++;
        }
    }
    if (c < 0) return fail(j, "");       /* the end: fail says so */
    return number(j, &x);
}

static int sniff(const df_text *t)
{
    for (int i = 0; i < t->n; i++) {
        const char *s = t->line[i] + strspn(t->line[i], " \t\r");
        if (!strncmp(s, "\xef\xbb\xbf", 3)) s += 3;            /* a UTF-8 byte-order mark */
        if (*s) return *s == '{';
    }
    return 0;
}

static int read(ms_driverfile *df, const df_text *t, ms_diag *dg)
{
    js j = {t, dg, 0, 0};
    peek(&j);
    if (j.ln < t->n && !strncmp(t->line[j.ln] + j.col, "\xef\xbb\xbf", 3)) j.col += 3;
    if (peek(&j) != '{') return fail(&j, "expected '{': a .sdrv file is one JSON object");
    j.col++;
    int c = peek(&j);
    if (c == '}') j.col++;
    else
        for (;;) {
            if (peek(&j) != '"') return fail(&j, "expected a member name in quotes");
            char key[64];
            if (string(&j, key, sizeof key)) return -1;
            if (peek(&j) != ':') return fail(&j, "expected ':' after a member name");
            j.col++;
            const df_field *f = df_find(fields, key);
            c = peek(&j);
            if (f) {
                double x;
                int vl = j.ln, vc = j.col;
                if (c < 0) return fail(&j, "");
                if (c != '-' && !isdigit(c)) {
                    ms_loc at = df_at(t, vl + 1, vc + 1);
                    ms_error(dg, &at, "\"%s\" must be a number (%s%s)", key, *f->unit ? "SI: " : "",
                             *f->unit ? f->unit : "no unit");
                    return -1;
                }
                if (number(&j, &x) || df_set(df, t, vl + 1, f, x, dg)) return -1;
            } else {
                if (c != '"' && c != '{' && c != '[') df_ignore(df, key);
                if (value(&j, 1)) return -1;
            }
            c = peek(&j);
            if (c == '}') { j.col++; break; }
            if (c != ',') return fail(&j, "expected ',' or '}'");
            j.col++;
        }
    if (peek(&j) >= 0) return fail(&j, "text after the object");
    return df_require(df, t, 1, fields, NULL, dg);
}

const df_format ms_df_sdrv = {".sdrv file", sniff, read};
