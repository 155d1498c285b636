#include "ptable.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include "strdist.h"

const ms_ptable *ms_ptable_find(const ms_ptable *t, const char *name)
{
    for (; t && t->name; t++)
        if (!strcmp(t->name, name)) return t;
    return NULL;
}

const char *ms_ptable_nearest(const ms_ptable *const *tabs, int ntab, const char *name)
{
    const char *best = NULL;
    int bd = 1 << 30;
    for (int k = 0; k < ntab; k++)
        for (const ms_ptable *p = tabs[k]; p && p->name; p++) {
            if ((p->flags & MS_PF_PATTERN) || !ms_strclose(name, p->name)) continue;
            int dist = ms_strdist(name, p->name);
            if (dist < bd) bd = dist, best = p->name;
        }
    return best;
}

const char *ms_ptable_hint(const ms_ptable *const *tabs, int ntab, const char *name, char *buf, size_t n)
{
    const char *near = ms_ptable_nearest(tabs, ntab, name);
    if (near) snprintf(buf, n, ": did you mean '%s'?", near);
    else if (n) buf[0] = 0;
    return buf;
}

void ms_ptable_list(const ms_ptable *t, char *buf, size_t n)
{
    if (n) buf[0] = 0;
    for (const ms_ptable *p = t; p && p->name; p++) {
        size_t l = strlen(buf);
        snprintf(buf + l, n - l, "%s%s", p == t ? "" : ", ", p->name);
    }
}

int ms_ptable_word_index(const ms_ptable *p, const char *text)
{
    for (int i = 0; p->words && p->words[i]; i++)
        if (!strcasecmp(text, p->words[i])) return i;
    return -1;
}

const char *ms_ptable_word_near(const ms_ptable *p, const char *text)
{
    int n = 0;
    while (p->words && p->words[n]) n++;
    return ms_nearest(text, p->words, n);
}

int ms_ptable_word(ms_diag *dg, const ms_loc *loc, const ms_ptable *p, const char *text, const char *also)
{
    int i = ms_ptable_word_index(p, text);
    if (i >= 0) return i;
    char list[256] = "";
    for (int j = 0; p->words && p->words[j]; j++) {
        size_t l = strlen(list);
        snprintf(list + l, sizeof list - l, "%s%s", j ? ", " : "", p->words[j]);
    }
    const char *near = ms_ptable_word_near(p, text);
    if (near) ms_error(dg, loc, "unknown %s '%s' (%s%s): did you mean '%s'?", p->name, text, list, also ? also : "", near);
    else ms_error(dg, loc, "unknown %s '%s' (%s%s)", p->name, text, list, also ? also : "");
    return -1;
}

static ms_prule bound_rule(const ms_ptable *p)
{
    if (p->flags & MS_PF_GT0) return MS_PR_GT0;
    if (p->flags & MS_PF_GE0) return MS_PR_GE0;
    if (p->flags & MS_PF_ABOVE) return MS_PR_ABOVE;
    return MS_PR_FINITE;
}

ms_prule ms_ptable_rule(const ms_ptable *p, double v)
{
    if ((p->flags & MS_PF_GT0) && !(v > 0)) return MS_PR_GT0;
    if ((p->flags & MS_PF_GE0) && !(v >= 0)) return MS_PR_GE0;
    if ((p->flags & MS_PF_NZ) && v == 0) return MS_PR_NZ;
    if ((p->flags & MS_PF_ABOVE) && !(v > p->above)) return MS_PR_ABOVE;
    if ((p->flags & MS_PF_FINITE) && !isfinite(v)) return bound_rule(p);
    if (p->type == MS_P_INT && (v != floor(v) || v > 1e6)) return MS_PR_INT;
    return MS_PR_OK;
}

const char *ms_ptable_rule_text(const ms_ptable *p, ms_prule r, char *buf, size_t n)
{
    switch (r) {
    case MS_PR_OK: snprintf(buf, n, "valid"); break;
    case MS_PR_FINITE: snprintf(buf, n, "a finite number"); break;
    case MS_PR_GT0: snprintf(buf, n, "positive"); break;
    case MS_PR_GE0: snprintf(buf, n, "0 or more"); break;
    case MS_PR_NZ: snprintf(buf, n, "nonzero"); break;
    case MS_PR_ABOVE: snprintf(buf, n, "larger than %g", p->above); break;
    case MS_PR_INT: snprintf(buf, n, "an integer"); break;
    }
    return buf;
}

void ms_ptable_row(const char *owner, const ms_ptable *p)
{
    char range[48] = "-";
    if (p->lo || p->hi) snprintf(range, sizeof range, "%g to %g", p->lo, p->hi);
    printf("%-14s %-11s %-8s %-16s %s\n", owner, p->name, p->unit && *p->unit ? p->unit : "-", range, p->help);
}

void ms_ptable_rows(const char *owner, const ms_ptable *t, int numeric)
{
    for (const ms_ptable *p = t; p && p->name; p++) {
        if (p->flags & MS_PF_UNLISTED) continue;
        int num = p->type == MS_P_REAL || p->type == MS_P_INT;
        if (num || (!numeric && p->type == MS_P_WORD)) ms_ptable_row(owner, p);
    }
}
