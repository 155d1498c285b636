#include "sivalue.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "units.h"

/* Unit words users write after numbers, by the SI unit of the parameters
 * they belong to (the spellings of the parameter tables) and their value
 * in that unit. */
typedef struct unitword { const char *word, *unit; double si; } unitword;
static const unitword words[] = {
    {"l", "m^3", 1e-3}, {"litre", "m^3", 1e-3}, {"liter", "m^3", 1e-3}, {"litres", "m^3", 1e-3},
    {"liters", "m^3", 1e-3}, {"ltr", "m^3", 1e-3}, {"dm3", "m^3", 1e-3}, {"ml", "m^3", 1e-6},
    {"cc", "m^3", 1e-6}, {"ccm", "m^3", 1e-6}, {"cm3", "m^3", 1e-6}, {"cm^3", "m^3", 1e-6},
    {"mm3", "m^3", 1e-9}, {"mm^3", "m^3", 1e-9}, {"m3", "m^3", 1}, {"m^3", "m^3", 1},
    {"ft3", "m^3", 0.028316846592}, {"in3", "m^3", 1.6387064e-5},
    {"m", "m", 1}, {"mm", "m", 1e-3}, {"cm", "m", 1e-2}, {"dm", "m", 0.1}, {"um", "m", 1e-6}, {"km", "m", 1e3},
    {"in", "m", 0.0254}, {"inch", "m", 0.0254}, {"inches", "m", 0.0254}, {"ft", "m", 0.3048},
    {"m2", "m^2", 1}, {"m^2", "m^2", 1}, {"cm2", "m^2", 1e-4}, {"cm^2", "m^2", 1e-4},
    {"mm2", "m^2", 1e-6}, {"mm^2", "m^2", 1e-6}, {"in2", "m^2", 6.4516e-4}, {"sqcm", "m^2", 1e-4},
    {"kg", "kg", 1}, {"g", "kg", 1e-3}, {"gr", "kg", 1e-3}, {"gram", "kg", 1e-3}, {"grams", "kg", 1e-3},
    {"mg", "kg", 1e-6},
    {"m/n", "m/N", 1}, {"mm/n", "m/N", 1e-3}, {"um/n", "m/N", 1e-6},
    {"tm", "T m", 1}, {"n/a", "T m", 1},
    {"kg/s", "N s/m", 1}, {"ns/m", "N s/m", 1},
    {"ohm", "ohm", 1}, {"ohms", "ohm", 1}, {"kohm", "ohm", 1e3},
    {"h", "H", 1}, {"mh", "H", 1e-3}, {"uh", "H", 1e-6},
    {"hz", "Hz", 1}, {"khz", "Hz", 1e3},
    {"pa", "Pa", 1}, {"kpa", "Pa", 1e3}, {"mpa", "Pa", 1e6}, {"gpa", "Pa", 1e9},
    {"kg/m3", "kg/m^3", 1}, {"kg/m^3", "kg/m^3", 1}, {"g/cm3", "kg/m^3", 1e3}, {"g/cm^3", "kg/m^3", 1e3},
    {"g/cc", "kg/m^3", 1e3},
    {"n", "N", 1}, {"s", "s", 1}, {"ms", "s", 1e-3}, {"w", "W", 1}, {"v", "V", 1}, {"a", "A", 1},
    {"m/s", "m/s", 1}, {"deg", "deg", 1}, {"rad", "rad", 1}, {"db", "dB", 1},
    {"us", "s", 1e-6}, {"ns", "s", 1e-9}, {"f", "F", 1}, {"farad", "F", 1}, {"ma", "A", 1e-3}, {"mv", "V", 1e-3},
    {"mw", "W", 1e-3}, {"kw", "W", 1e3},
};

static const unitword *lookup(const char *w)
{
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (!strcasecmp(words[i].word, w)) return &words[i];
    return NULL;
}

void ms_fmt_suffix(char *buf, size_t cap, double v)
{
    static const char *const suf[] = {"f", "p", "n", "u", "m", "", "k", "meg", "g", "t"};
    if (v == 0 || !isfinite(v)) { snprintf(buf, cap, "%g", v); return; }
    int e = (int)floor(log10(fabs(v)) / 3);
    if (e < -5) e = -5;
    if (e > 4) e = 4;
    double m = v / pow(10, 3 * e);
    char t[32];
    snprintf(t, sizeof t, "%.6g", m);
    if (fabs(atof(t)) >= 1000 && e < 4) { e++; snprintf(t, sizeof t, "%.6g", v / pow(10, 3 * e)); }
    snprintf(buf, cap, "%s%s", t, suf[e + 5]);
}

/* "20m or 0.02", or one of them when they are spelled alike */
static void fmt_both(char *buf, size_t cap, double v)
{
    char a[40], b[40];
    ms_fmt_suffix(a, sizeof a, v);
    snprintf(b, sizeof b, "%.6g", v);
    if (!strcmp(a, b)) snprintf(buf, cap, "%s", a);
    else snprintf(buf, cap, "%s or %s", a, b);
}

static const char *unit_or(const char *unit) { return unit && *unit ? unit : "dimensionless"; }

int ms_si_text(ms_diag *dg, const ms_loc *loc, const char *pname, const char *text, const char *unit)
{
    double num;
    int n = ms_number_prefix(text, &num);
    if (!n || !text[n]) return 0;
    const char *t = text + n;
    for (const char *q = t; *q; q++)
        if (!isalnum((unsigned char)*q) && *q != '_' && *q != '/' && *q != '^') return 0;
    const char *slash = strchr(t, '/');
    int len;
    double scale = ms_scale_suffix(t, &len);
    if (!slash && !t[len]) return 0;       /* a plain SPICE suffix: the range check reads it */
    const char *what = t;
    const unitword *w = lookup(t);
    if (!w && !slash && t[len]) { w = lookup(t + len); if (w) what = t + len; }
    if (!unit) {   /* no unit to hold it to (an expression): a unit word that makes the text no number */
        char sp[160];
        if (!w || ms_parse_number(text, &num, &(const char *){NULL}) || !ms_si_spelling(text, sp, sizeof sp)) return 0;
        ms_error(dg, loc, "'%s' is not a number (SPICE reads no unit after a number): in SI, %s", text, sp);
        return -1;
    }
    if (!w) {
        if (slash && !lookup(slash + 1)) return 0;   /* "2/n": an expression */
        if (len && !slash)
            ms_error(dg, loc, "'%s': '%.*s' is the %s suffix, and the trailing '%s' is not read: values are SI numbers "
                     "(%s) with SPICE scale suffixes (f p n u m k meg g t)", text, len, t, ms_scale_name(t), t + len,
                     unit_or(unit));
        else
            ms_error(dg, loc, "'%s': trailing '%s' is not read: values are SI numbers (%s) with SPICE scale suffixes "
                     "(f p n u m k meg g t)", text, t, unit_or(unit));
        return -1;
    }
    if (strcmp(w->unit, unit ? unit : "")) {
        ms_error(dg, loc, "'%s': '%s' is a unit of %s, but '%s' is %s%s (values are SI numbers with SPICE scale "
                 "suffixes)", text, what, w->unit, pname, unit && *unit ? "in " : "", unit_or(unit));
        return -1;
    }
    /* what SPICE's reading gives: the suffix, the rest ignored (a '/' makes it no number at all) */
    double intended = num * (what == t ? 1 : scale) * w->si;
    char hint[96];
    fmt_both(hint, sizeof hint, intended);
    if (slash) {
        ms_error(dg, loc, "'%s' is not a number (a unit after a number is not read): values are SI numbers (%s); "
                 "%.*s %s is %s", text, unit, n, text, t, hint);
        return -1;
    }
    double read = num * scale;
    if (fabs(read - intended) <= 1e-12 * fabs(intended)) {
        ms_note(dg, loc, "'%s' reads as %g %s", text, read, unit);
        return 0;
    }
    const char *sname = len ? ms_scale_name(t) : NULL;
    char as[64] = "";
    if (sname) snprintf(as, sizeof as, " (%.*s is %s)", len, t, sname);
    ms_error(dg, loc, "'%s' reads as %g %s%s, not as %.*s %s: values are SI numbers (%s); %.*s %s is %s", text, read,
             unit, as, n, text, t, unit, n, text, t, hint);
    return -1;
}

const char *ms_si_unit_of(const char *word)
{
    const unitword *w = lookup(word);
    return w ? w->unit : NULL;
}

int ms_si_spelling(const char *text, char *buf, size_t cap)
{
    double num;
    int n = ms_number_prefix(text, &num), len;
    if (!n || !text[n]) return 0;
    const char *t = text + n, *what = t;
    double scale = ms_scale_suffix(t, &len);
    const unitword *w = lookup(t);
    if (!w && t[len]) { w = lookup(t + len); if (w) what = t + len; }
    if (!w) return 0;
    char s[96];
    fmt_both(s, sizeof s, num * (what == t ? 1 : scale) * w->si);
    snprintf(buf, cap, "%.*s %s is %s (%s)", n, text, t, s, w->unit);
    return 1;
}

int ms_si_unitless(ms_diag *dg, const ms_loc *loc, const char *where, const char *text)
{
    double num, read;
    const char *trap;
    int n = ms_number_prefix(text, &num), len;
    if (!n || !text[n] || ms_parse_number(text, &read, &trap) != 1) return 0;
    const char *t = text + n;
    double scale = ms_scale_suffix(t, &len);
    if (!t[len]) return 0;                  /* a plain suffix: 10k, 2.2u */
    const char *what = t;
    const unitword *w = lookup(t);
    if (!w) { w = lookup(t + len); if (w) what = t + len; }
    double intended = w ? num * (what == t ? 1 : scale) * w->si : read;
    if (w && fabs(read - intended) <= 1e-12 * fabs(intended)) return 0;   /* 1kHz, 8ohm, 35mm: read right */
    char as[96] = "", hint[160] = "";
    const char *sname = len ? ms_scale_name(t) : NULL;
    if (sname) snprintf(as, sizeof as, "%.*s is %s; ", len, t, sname);
    char sp[128];
    if (w && ms_si_spelling(text, sp, sizeof sp))
        snprintf(hint, sizeof hint, ", not %.*s %s: in SI, %s", n, text, what == t ? t : what, sp);
    ms_warning(dg, loc, "%s: '%s' reads as %g (%sthe letters '%s' after it are ignored)%s", where, text, read, as,
               t + len, hint);
    return 1;
}

int ms_si_implausible(double v, double lo, double hi)
{
    double a = fabs(v);
    return !((lo == 0 && hi == 0) || v == 0 || !isfinite(v) || (a >= lo && (hi == 0 || a <= hi)));
}

void ms_si_plausible(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text, double v,
                     const char *unit, double lo, double hi)
{
    ms_si_plausible_via(dg, loc, pname, owner, text, NULL, v, unit, lo, hi);
}

static void plausible(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                      const char *via, double v, const char *unit, double lo, double hi, const char *keyed,
                      double typ);

void ms_si_plausible_via(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                         const char *via, double v, const char *unit, double lo, double hi)
{
    plausible(dg, loc, pname, owner, text, via, v, unit, lo, hi, NULL, 0);
}

void ms_si_plausible_typ(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                         const char *via, double v, const char *unit, double lo, double hi, double typ)
{
    plausible(dg, loc, pname, owner, text, via, v, unit, lo, hi, NULL, typ);
}

void ms_si_plausible_arg(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *what,
                         const char *text, double v, const char *unit, double lo, double hi)
{
    plausible(dg, loc, pname, owner, text, NULL, v, unit, lo, hi, what, 0);
}

/* keyed: the hint as "a WHAT of 2 m is r=2" (an argument's value); typ: see ms_si_plausible_typ */
static void plausible(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                      const char *via, double v, const char *unit, double lo, double hi, const char *keyed,
                      double typ)
{
    if (!ms_si_implausible(v, lo, hi)) return;
    double a = fabs(v);
    const char *u = unit && *unit ? unit : "";
    const char *sp = *u ? " " : "";
    char as[160], range[96], hint[128] = "";
    if (text) {
        double num;
        int n = ms_number_prefix(text, &num), len = 0;
        const char *sname = n ? (ms_scale_suffix(text + n, &len), len ? ms_scale_name(text + n) : NULL) : NULL;
        if (via) snprintf(as, sizeof as, "%s={%s} of %s reads as %g%s%s (parameter %s=%s", pname, via, owner, v, sp, u,
                          via, text);
        else snprintf(as, sizeof as, "%s=%s of %s reads as %g%s%s", pname, text, owner, v, sp, u);
        if (sname || via) {
            size_t k = strlen(as);
            if (sname) snprintf(as + k, sizeof as - k, "%s%.*s is %s)", via ? ", " : " (", len, text + n, sname);
            else snprintf(as + k, sizeof as - k, ")");
            /* the suffix letter is also a unit of this quantity ("15g" for a mass) */
            char sw[8];
            snprintf(sw, sizeof sw, "%.*s", len, text + n);
            const unitword *w = lookup(sw);
            if (w && !strcmp(w->unit, u)) {
                char s[40];
                ms_fmt_suffix(s, sizeof s, num * w->si);
                if (keyed) snprintf(hint, sizeof hint, ": a %s of %.*s %s is %s=%s", keyed, n, text, w->word, pname, s);
                else snprintf(hint, sizeof hint, ": %.*s %s is %s", n, text, w->word, s);
            }
        }
    } else snprintf(as, sizeof as, "%s of %s is %g%s%s", pname, owner, v, sp, u);
    if (hi == 0) snprintf(range, sizeof range, "below the plausible minimum of %g%s%s", lo, sp, u);
    else snprintf(range, sizeof range, "%s the plausible %g to %g%s%s", a < lo ? "below" : "above", lo, hi, sp, u);
    if (!*hint) {
        /* a slipped suffix: the nearest power of 1000 that makes it plausible,
         * or, with a typical value, the plausible one nearest to it (a film's
         * 4g Pa for e=4000, not a rubber's 4meg) */
        static const int ks[] = {1, -1, 2, -2, 3, -3, 4, -4, 5, -5};
        double best = 0, dist = INFINITY;
        for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++) {
            double c = v * pow(1000, ks[i]);
            if (!(fabs(c) >= lo && (hi == 0 || fabs(c) <= hi))) continue;
            double dc = typ > 0 ? fabs(log(fabs(c) / typ)) : (double)i;
            if (dc < dist) { dist = dc; best = c; }
        }
        if (best != 0) {
            char s[40];
            ms_fmt_suffix(s, sizeof s, best);
            snprintf(hint, sizeof hint, ": did you mean %s (%g%s%s)?", s, best, sp, u);
        }
    }
    ms_warning(dg, loc, "%s, %s%s", as, range, hint);
}
