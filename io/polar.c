#include "polar.h"
#include <ctype.h>
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/xalloc.h"

void ms_polar_free(ms_polar_set *set)
{
    for (int i = 0; i < set->n; i++) ms_free(set->file[i].path);
    ms_free(set->file);
    set->n = 0;
    set->file = NULL;
}

/* The length of name without its extension (a last '.' and up to five
 * letters or digits, not all digits: "7.5" is a number). */
static size_t stem_len(const char *name)
{
    const char *dot = strrchr(name, '.');
    if (!dot || dot == name) return strlen(name);
    size_t n = strlen(dot + 1), digits = 0;
    if (n == 0 || n > 5) return strlen(name);
    for (const char *c = dot + 1; *c; c++) {
        if (!isalnum((unsigned char)*c)) return strlen(name);
        digits += isdigit((unsigned char)*c) != 0;
    }
    return digits == n ? strlen(name) : (size_t)(dot - name);
}

/* The last number in s[from..to): its value with sign and where it starts
 * (the sign or "m" included). -1 if none. */
static int last_number(const char *s, size_t from, size_t to, double *v, size_t *start)
{
    int found = 0;
    for (size_t i = from; i < to; i++) {
        if (!isdigit((unsigned char)s[i]) || (i > from && isdigit((unsigned char)s[i - 1]))) continue;
        if (i >= from + 2 && (s[i - 1] == '.' || s[i - 1] == ',') && isdigit((unsigned char)s[i - 2])) continue;
        size_t j = i;
        double x = 0;
        while (j < to && isdigit((unsigned char)s[j])) x = 10 * x + (s[j++] - '0');
        if (j + 1 < to && (s[j] == '.' || s[j] == ',') && isdigit((unsigned char)s[j + 1])) {
            double scale = 0.1;
            for (j++; j < to && isdigit((unsigned char)s[j]); j++, scale /= 10) x += (s[j] - '0') * scale;
        }
        size_t b = i;
        /* a sign after anything but a digit; "m" (minus) after anything but a letter */
        if (i > from && (s[i - 1] == '-' || s[i - 1] == '+') && (i - 1 == 0 || !isdigit((unsigned char)s[i - 2]))) {
            if (s[i - 1] == '-') x = -x;
            b = i - 1;
        } else if (i > from && (s[i - 1] == 'm' || s[i - 1] == 'M') && (i - 1 == 0 || !isalpha((unsigned char)s[i - 2]))) {
            x = -x;
            b = i - 1;
        }
        *v = x;
        *start = b;
        found = 1;
        i = j;
    }
    return found ? 0 : -1;
}

static int word_plane(const char *w, size_t n)
{
    static const char *const hor[] = {"hor", "hori", "horiz", "horz", "horizontal", NULL};
    static const char *const ver[] = {"ver", "vert", "verti", "vertical", NULL};
    for (int i = 0; hor[i]; i++)
        if (strlen(hor[i]) == n && !strncasecmp(w, hor[i], n)) return MS_PLANE_H;
    for (int i = 0; ver[i]; i++)
        if (strlen(ver[i]) == n && !strncasecmp(w, ver[i], n)) return MS_PLANE_V;
    return -1;
}

/* The plane the words of s[0..n) name: -1 none, -2 both; a single h or v
 * counts only right before the angle at `angle` (separators between). */
static int plane_of(const char *s, size_t n, size_t angle)
{
    int plane = -1;
    for (size_t i = 0; i < n;) {
        if (!isalpha((unsigned char)s[i])) { i++; continue; }
        size_t j = i;
        while (j < n && isalpha((unsigned char)s[j])) j++;
        int p = word_plane(s + i, j - i);
        if (p < 0 && j - i == 1 && (s[i] == 'h' || s[i] == 'H' || s[i] == 'v' || s[i] == 'V')) {
            size_t k = j;
            while (k < angle && strchr(" _-.", s[k])) k++;
            if (k == angle) p = tolower((unsigned char)s[i]) == 'h' ? MS_PLANE_H : MS_PLANE_V;
        }
        if (p >= 0) {
            if (plane >= 0 && plane != p) return -2;
            plane = p;
        }
        i = j;
    }
    return plane;
}

static int parse(const char *name, size_t from, size_t to, double *angle, int *plane, const char **why, double *written)
{
    size_t n = stem_len(name), start = 0;
    if (to > n) to = n;
    if (from > to) from = to;
    double a;
    if (last_number(name, from, to, &a, &start)) { *why = "has no number for the angle in its name"; return -1; }
    if (written) *written = a;
    a = fmod(a, 360);
    if (a > 180) a -= 360;
    if (a <= -180) a += 360;
    *angle = a;
    *plane = plane_of(name, n, start);
    if (*plane == -2) { *why = "names both the horizontal and the vertical plane"; return -1; }
    return 0;
}

int ms_polar_name(const char *name, double *angle, int *plane, const char **why)
{
    return parse(name, 0, strlen(name), angle, plane, why, NULL);
}

static int by_plane_angle(const void *a, const void *b)
{
    const ms_polar_file *x = a, *y = b;
    if (x->plane != y->plane) return x->plane - y->plane;
    if (x->angle != y->angle) return (x->angle > y->angle) - (x->angle < y->angle);
    return strcmp(x->path, y->path);   /* one direction written twice: the first name, whatever the order found */
}

int ms_polar_find(ms_polar_set *set, const char *pattern, int plane, const char *who, ms_diag *dg, const ms_loc *from)
{
    glob_t g;
    int rc = glob(pattern, 0, NULL, &g);
    if (rc == GLOB_NOMATCH || (rc == 0 && g.gl_pathc == 0)) {
        ms_error(dg, from, "%s: no file matches '%s'", who, pattern);
        if (rc == 0) globfree(&g);
        return -1;
    }
    if (rc) { ms_error(dg, from, "%s: cannot read the files of '%s'", who, pattern); return -1; }
    /* the pattern's file name: its one '*', if it has one and no other wildcard */
    const char *pb = strrchr(pattern, '/');
    pb = pb ? pb + 1 : pattern;
    const char *star = strchr(pb, '*');
    int one = star && !strchr(star + 1, '*') && !strpbrk(pb, "?[");
    size_t pre = one ? (size_t)(star - pb) : 0, suf = one ? strlen(star + 1) : 0;
    int bad = 0;
    set->file = ms_xrealloc(set->file, ((size_t)set->n + g.gl_pathc) * sizeof *set->file);
    for (size_t i = 0; i < g.gl_pathc; i++) {
        const char *path = g.gl_pathv[i], *base = strrchr(path, '/');
        base = base ? base + 1 : path;
        size_t len = strlen(base);
        double a, w;
        int p;
        const char *why;
        if (parse(base, one ? pre : 0, one && len >= suf ? len - suf : len, &a, &p, &why, &w)) {
            ms_error(dg, from, "%s: '%s' of the set '%s' %s", who, path, pattern, why);
            bad = 1;
            continue;
        }
        set->file[set->n++] = (ms_polar_file){p >= 0 ? p : plane, a, w, ms_xstrdup(path)};
    }
    globfree(&g);
    qsort(set->file, (size_t)set->n, sizeof *set->file, by_plane_angle);
    for (int i = 1; i < set->n && !bad; i++)
        if (set->file[i].plane == set->file[i - 1].plane && set->file[i].angle == set->file[i - 1].angle &&
            fabs(set->file[i].written - set->file[i - 1].written) >= 359.5) {   /* one direction, written a turn apart */
            ms_free(set->file[i].path);
            memmove(set->file + i, set->file + i + 1, (size_t)(set->n - i - 1) * sizeof *set->file);
            set->n--;
            i--;
        } else if (set->file[i].plane == set->file[i - 1].plane && set->file[i].angle == set->file[i - 1].angle) {
            ms_error(dg, from, "%s: '%s' and '%s' are both the %s response at %g degrees", who, set->file[i - 1].path,
                     set->file[i].path, set->file[i].plane == MS_PLANE_H ? "horizontal" : "vertical", set->file[i].angle);
            bad = 1;
        }
    return bad ? -1 : 0;
}
