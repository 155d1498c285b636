#include "doe.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/csv.h"
#include "../util/xalloc.h"
#include "dots.h"
#include "meas.h"
#include "step.h"

#define MAXFACTORS 13            /* L27's columns */
#define MAXRUNS 100000           /* a full factorial */

/* ---- the arrays ---------------------------------------------------------
 * L4, L8 (2 levels) and L9, L27 (3 levels) are the linear forms over GF(p)
 * of Taguchi's column order: run r has digits (a, b, c) in base p, and a
 * column with coefficients (ka, kb, kc) has level (ka a + kb b + kc c) mod p,
 * plus 1. L16(4^5) and L18(2^1 3^7) are Taguchi's tables as printed. */
static const int gf2[7][3] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
static const int gf3[13][3] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1},
                               {0, 1, 1}, {1, 1, 1}, {2, 1, 1}, {0, 2, 1}, {1, 2, 1}, {2, 2, 1}};
static const char l16[16][6] = {"11111", "12222", "13333", "14444", "21234", "22143", "23412", "24321",
                                "31342", "32431", "33124", "34213", "41423", "42314", "43241", "44132"};
static const char l18[18][9] = {"11111111", "11222222", "11333333", "12112233", "12223311", "12331122",
                                "13121323", "13232131", "13313212", "21133221", "21211332", "21322113",
                                "22123132", "22231213", "22312321", "23132312", "23213123", "23321231"};

static void linear(int p, int ndig, const int (*coef)[3], int ncol, int *table)
{
    int nrun = ndig == 2 ? p * p : p * p * p;
    for (int r = 0; r < nrun; r++) {
        int dig[3] = {0, 0, 0};
        /* L4/L9: digits (a, b); L8/L27: (a, b, c), a slowest */
        if (ndig == 2) { dig[0] = r / p; dig[1] = r % p; }
        else { dig[0] = r / (p * p); dig[1] = (r / p) % p; dig[2] = r % p; }
        for (int c = 0; c < ncol; c++)
            table[r * ncol + c] = (coef[c][0] * dig[0] + coef[c][1] * dig[1] + coef[c][2] * dig[2]) % p + 1;
    }
}

int ms_doe_array(const char *name, int *nrun, int *ncol, int *levels, int **table)
{
    static const struct { const char *name; int nrun, ncol, p; } arrays[] = {
        {"l4", 4, 3, 2}, {"l8", 8, 7, 2}, {"l9", 9, 4, 3}, {"l16", 16, 5, 4}, {"l18", 18, 8, 3}, {"l27", 27, 13, 3},
    };
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        if (strcasecmp(arrays[i].name, name)) continue;
        *nrun = arrays[i].nrun;
        *ncol = arrays[i].ncol;
        int *t = ms_xmalloc((size_t)*nrun * (size_t)*ncol * sizeof *t);
        for (int c = 0; c < *ncol; c++) levels[c] = arrays[i].p;
        switch (i) {
        case 0: linear(2, 2, gf2, 3, t); break;   /* A, B, A+B: gf2's columns 1, 2, 3 */
        case 1: linear(2, 3, gf2, 7, t); break;
        case 2: linear(3, 2, gf3, 4, t); break;   /* A, B, A+B, 2A+B */
        case 3: for (int r = 0; r < 16; r++) for (int c = 0; c < 5; c++) t[r * 5 + c] = l16[r][c] - '0'; break;
        case 4:
            levels[0] = 2;
            for (int r = 0; r < 18; r++) for (int c = 0; c < 8; c++) t[r * 8 + c] = l18[r][c] - '0';
            break;
        default: linear(3, 3, gf3, 13, t); break;
        }
        *table = t;
        return 0;
    }
    return -1;
}

/* ---- the card -------------------------------------------------------- */

struct ms_doeplan {
    int nf, nrun;
    const char *name[MAXFACTORS];
    int slot[MAXFACTORS], nlev[MAXFACTORS];
    const ms_expr **lev[MAXFACTORS];
    ms_loc nameloc[MAXFACTORS];
    int *level;                  /* nrun x nf, 1-based */
    int sense;                   /* 0 larger, 1 smaller, 2 nominal: of every response ... */
    double target;
    int nsn;                     /* ... but those named by sn.NAME= */
    const char *snname[32];
    int snsense[32];
    double sntarget[32];
    ms_loc snloc[32];
    ms_loc loc;
};

/* "larger", "smaller", "nominal:T": 0 or -1 (reported) */
static int parse_sense(const nl_item *w, int *sense, double *target, ms_diag *dg)
{
    const char *s = w->text ? w->text : "";
    char *end;
    if (!strcasecmp(s, "larger")) *sense = 0;
    else if (!strcasecmp(s, "smaller")) *sense = 1;
    else if (!strncasecmp(s, "nominal:", 8) && s[8] && (*target = strtod(s + 8, &end), !*end)) *sense = 2;
    else if (!strncasecmp(s, "nominal:", 8)) {
        ms_error(dg, &w->loc, "sn=nominal:TARGET needs a number, found '%s'", s + 8);
        return -1;
    } else {
        ms_error(dg, &w->loc, "sn must be larger, smaller or nominal:TARGET, found '%s'", s);
        return -1;
    }
    return 0;
}

int ms_doe_given(const ms_design *dsn) { return dsn->doe != NULL; }

static void read_doe(ms_design *dsn, const nl_card *c, ms_diag *dg)
{
    ms_arena *A = dsn->arena;
    if (dsn->doe) { ms_error(dg, &c->loc, "one .doe line a deck"); return; }
    if (dsn->steps) { ms_error(dg, &c->loc, ".doe and .step do not go together: the .doe's runs are the variants"); return; }
    int i = 0;
    if (i >= c->nit || !nl_is_word(c->it[i])) { ms_error(dg, &c->loc, ".doe needs a kind: taguchi L4|L8|L9|L16|L18|L27, or full"); return; }
    const nl_item *kind = c->it[i++];
    int full = !strcasecmp(kind->text, "full"), nrun = 0, ncol = MAXFACTORS, levels[MAXFACTORS], *table = NULL;
    const nl_item *arr = NULL;
    if (!full) {
        if (strcasecmp(kind->text, "taguchi")) {
            ms_error(dg, &kind->loc, "unknown .doe kind '%s' (taguchi or full)", kind->text);
            return;
        }
        if (i >= c->nit || !nl_is_word(c->it[i]) || nl_is_key(c, i) ||
            ms_doe_array(c->it[i]->text, &nrun, &ncol, levels, &table)) {
            ms_error(dg, i < c->nit ? &c->it[i]->loc : &kind->loc,
                     ".doe taguchi needs an array: L4, L8, L9, L16, L18 or L27");
            return;
        }
        arr = c->it[i++];
    }
    struct ms_doeplan *p = ms_alloc(A, sizeof *p);
    p->loc = c->loc;
    int bad = 0;
    while (i < c->nit && !bad) {
        if (!nl_is_key(c, i) || i + 2 >= c->nit) {
            ms_error(dg, &c->it[i]->loc, ".doe factors are written NAME=LEVEL,LEVEL,..., found '%s'", nl_item_text(c->it[i]));
            bad = 1;
            break;
        }
        const nl_item *key = c->it[i];
        const char *name = ms_strlower(A, key->text);
        i += 2;
        if (!strcmp(name, "sn")) {
            if (parse_sense(c->it[i++], &p->sense, &p->target, dg)) bad = 1;
            continue;
        }
        if (!strncmp(name, "sn.", 3) && name[3]) {   /* one response's own sense */
            if (p->nsn == 32) { ms_error(dg, &key->loc, "at most 32 sn.NAME= keys"); bad = 1; break; }
            int k = p->nsn;
            if (parse_sense(c->it[i++], &p->snsense[k], &p->sntarget[k], dg)) { bad = 1; break; }
            p->snname[k] = name + 3;
            p->snloc[k] = key->loc;
            p->nsn++;
            continue;
        }
        if (p->nf == (full ? MAXFACTORS : ncol)) {
            ms_error(dg, &key->loc, "%s has %d columns: factor '%s' has none", full ? "a full factorial" : arr->text,
                     full ? MAXFACTORS : ncol, name);
            bad = 1;
            break;
        }
        /* levels: values separated by commas */
        const ms_expr *lv[16];
        int n = 0;
        while (i < c->nit && !nl_is_key(c, i) && (nl_is_value(c->it[i]) || c->it[i]->k == NL_I_COMMA)) {
            if (c->it[i]->k == NL_I_COMMA) { i++; continue; }
            if (n == 16) { ms_error(dg, &c->it[i]->loc, "at most 16 levels a factor"); bad = 1; break; }
            if (!(lv[n++] = nl_item_expr(c->it[i], A, dg))) bad = 1;
            i++;
        }
        if (bad) break;
        int f = p->nf;
        if (n < 2) { ms_error(dg, &key->loc, "factor '%s' needs at least two levels", name); bad = 1; break; }
        if (!full && n != levels[f]) {
            ms_error(dg, &key->loc, "factor '%s' is column %d of %s, which has %d levels; %d given", name, f + 1,
                     arr->text, levels[f], n);
            bad = 1;
            break;
        }
        for (int g = 0; g < f; g++)
            if (!strcmp(p->name[g], name)) { ms_error(dg, &key->loc, "factor '%s' is given twice", name); bad = 1; }
        if (bad) break;
        int slot = ms_scope_find_local(dsn->global, name);
        if (slot < 0) slot = ms_scope_param(dsn->global, name, lv[0], dsn->global, key->loc);
        p->name[f] = name;
        p->slot[f] = slot;
        p->nlev[f] = n;
        p->nameloc[f] = key->loc;
        p->lev[f] = ms_alloc(A, (size_t)n * sizeof *p->lev[f]);
        memcpy(p->lev[f], lv, (size_t)n * sizeof *lv);
        p->nf++;
    }
    if (!bad && p->nf == 0) { ms_error(dg, &c->loc, ".doe needs at least one factor"); bad = 1; }
    if (bad) { ms_free(table); return; }
    if (full) {
        double total = 1;
        for (int f = 0; f < p->nf; f++) total *= p->nlev[f];
        if (total > MAXRUNS) { ms_error(dg, &c->loc, "the full factorial has %.0f runs: too many (at most %d)", total, MAXRUNS); return; }
        nrun = (int)total;
        p->level = ms_alloc(A, (size_t)nrun * (size_t)p->nf * sizeof *p->level);
        for (int r = 0; r < nrun; r++) {   /* the first factor slowest */
            int rest = r;
            for (int f = p->nf - 1; f >= 0; f--) { p->level[r * p->nf + f] = rest % p->nlev[f] + 1; rest /= p->nlev[f]; }
        }
    } else {
        p->level = ms_alloc(A, (size_t)nrun * (size_t)p->nf * sizeof *p->level);
        for (int r = 0; r < nrun; r++)
            for (int f = 0; f < p->nf; f++) p->level[r * p->nf + f] = table[r * ncol + f];
        ms_free(table);
    }
    p->nrun = nrun;
    dsn->doe = p;
}

static void finish_doe(ms_design *dsn, ms_diag *dg)
{
    const struct ms_doeplan *p = dsn->doe;
    for (int f = 0; p && f < p->nf; f++)
        if (!ms_design_reads(dsn, p->slot[f]) && !ms_meas_reads(dsn, p->slot[f]))
            ms_warning(dg, &p->nameloc[f], "factor '%s' is read by nothing in the deck: its levels change nothing", p->name[f]);
    if (p && !ms_meas_count(dsn))
        ms_warning(dg, &p->loc, ".doe without .meas lines: there is no response to analyse");
    for (int k = 0; p && k < p->nsn; k++) {
        int found = 0;
        for (int j = 0; j < ms_meas_count(dsn); j++) found |= !strcmp(ms_meas_name(dsn, j), p->snname[k]);
        if (!found) ms_error(dg, &p->snloc[k], "sn.%s: the deck has no measure '%s'", p->snname[k], p->snname[k]);
    }
}

/* .doe ... NAME=LEVEL,...: each factor NAME that no .param defines */
static void define_doe(ms_design *dsn, const nl_card *c)
{
    static const char *const skip[] = {"sn", "sn.", NULL};
    ms_define_keys(dsn, c, skip);
}

const ms_dot ms_dot_doe = {".doe", MS_DOT_AFTER_ELEMENTS, 2, 0, read_doe, finish_doe, define_doe};

/* ---- the runs -------------------------------------------------------- */

/* the level values, evaluated once (with the command line's overrides) */
static int level_values(const ms_design *dsn, const ms_override *base, int nbase, ms_common *cm, double **val)
{
    const struct ms_doeplan *p = dsn->doe;
    ms_values *bv = ms_design_eval(dsn, base, nbase, cm);
    if (bv->nerr) { ms_values_free(&bv); return -1; }
    ms_eval ev;
    ms_values_evaluator(bv, &ev, cm->d);
    int rc = 0;
    for (int f = 0; f < p->nf; f++) {
        val[f] = ms_xmalloc((size_t)p->nlev[f] * sizeof **val);
        for (int l = 0; l < p->nlev[f] && !rc; l++)
            if (ms_expr_eval(p->lev[f][l], dsn->global, &ev, &val[f][l])) rc = -1;
    }
    ms_values_free(&bv);
    return rc;
}

int ms_doe_variants(const ms_design *dsn, const ms_override *base, int nbase, ms_variants *out, ms_common *cm)
{
    const struct ms_doeplan *p = dsn->doe;
    if (!p) return 0;
    double *val[MAXFACTORS] = {0};
    int rc = level_values(dsn, base, nbase, cm, val);
    if (!rc) {
        int ns = p->nf + 1;
        out->n = p->nrun;
        out->nstep = ns;
        out->name[0] = "run";
        out->slot[0] = -1;
        for (int f = 0; f < p->nf; f++) { out->name[f + 1] = p->name[f]; out->slot[f + 1] = p->slot[f]; }
        out->val = ms_xmalloc((size_t)p->nrun * (size_t)ns * sizeof *out->val);
        for (int r = 0; r < p->nrun; r++) {
            out->val[(size_t)r * ns] = r + 1;
            for (int f = 0; f < p->nf; f++) out->val[(size_t)r * ns + f + 1] = val[f][p->level[r * p->nf + f] - 1];
        }
    }
    for (int f = 0; f < p->nf; f++) ms_free(val[f]);
    return rc ? -1 : 1;
}

/* ---- the analysis ---------------------------------------------------- */

/* S/N of one run, in dB, larger the better in every sense; NaN where undefined */
static double sn_of(double y, int sense, double target)
{
    if (sense == 0) return y > 0 ? 20 * log10(y) : NAN;           /* -10 log10(1/y^2) */
    if (sense == 1) return y != 0 ? -20 * log10(fabs(y)) : NAN;   /* -10 log10(y^2) */
    double e = y - target;
    return e != 0 ? -20 * log10(fabs(e)) : NAN;                   /* -10 log10((y - T)^2) */
}

int ms_doe_analyze(const ms_design *dsn, const double *y, const unsigned char *ok, int nm, ms_doe_analysis *a)
{
    const struct ms_doeplan *p = dsn->doe;
    memset(a, 0, sizeof *a);
    int nf = p->nf, N = p->nrun, L = 0;
    for (int f = 0; f < nf; f++) if (p->nlev[f] > L) L = p->nlev[f];
    a->nm = nm, a->nf = nf, a->nrun = N, a->maxlev = L;
    a->sense = ms_xcalloc((size_t)nm + 1, sizeof *a->sense);
    a->target = ms_xcalloc((size_t)nm + 1, sizeof *a->target);
    for (int j = 0; j < nm; j++) {
        a->sense[j] = p->sense, a->target[j] = p->target;
        for (int k = 0; k < p->nsn; k++)
            if (!strcmp(p->snname[k], ms_meas_name(dsn, j))) a->sense[j] = p->snsense[k], a->target[j] = p->sntarget[k];
    }
    a->best = ms_xcalloc((size_t)nm * nf, sizeof *a->best);
    a->rank = ms_xcalloc((size_t)nm * nf, sizeof *a->rank);
    a->predicted = ms_xcalloc((size_t)nm, sizeof *a->predicted);
    a->predicted_sn = ms_xcalloc((size_t)nm, sizeof *a->predicted_sn);
    a->mean = ms_xcalloc((size_t)nm * nf * L, sizeof *a->mean);
    a->sn = ms_xcalloc((size_t)nm * nf * L, sizeof *a->sn);
    a->delta = ms_xcalloc((size_t)nm * nf, sizeof *a->delta);
    for (int j = 0; j < nm; j++) {
        const int sense = a->sense[j];
        const double target = a->target[j];
        double gm = 0, gs = 0;
        int missing = 0, snok = 1;
        for (int r = 0; r < N; r++) {
            if (!ok[(size_t)r * nm + j]) missing = 1;
            double s = sn_of(y[(size_t)r * nm + j], sense, target);
            if (isnan(s)) snok = 0;
            gm += y[(size_t)r * nm + j];
            gs += s;
        }
        gm /= N, gs /= N;
        if (missing) {   /* a run without this measure: no analysis of it */
            for (int k = 0; k < nf * L; k++) a->mean[(size_t)j * nf * L + k] = a->sn[(size_t)j * nf * L + k] = NAN;
            for (int f = 0; f < nf; f++) a->delta[j * nf + f] = NAN, a->best[j * nf + f] = -1;
            a->predicted[j] = a->predicted_sn[j] = NAN;
            continue;
        }
        double pred = gm, preds = gs;
        for (int f = 0; f < nf; f++) {
            double *m = a->mean + ((size_t)j * nf + f) * L, *s = a->sn + ((size_t)j * nf + f) * L;
            int cnt[16] = {0};
            for (int l = 0; l < L; l++) m[l] = s[l] = 0;
            for (int r = 0; r < N; r++) {
                int l = p->level[r * nf + f] - 1;
                m[l] += y[(size_t)r * nm + j];
                s[l] += sn_of(y[(size_t)r * nm + j], sense, target);
                cnt[l]++;
            }
            int b = 0;
            double lo = INFINITY, hi = -INFINITY;
            for (int l = 0; l < p->nlev[f]; l++) {
                m[l] /= cnt[l], s[l] /= cnt[l];
                /* the best level by S/N where it is defined, else by the mean in the sense asked for */
                double key = snok ? s[l] : sense == 0 ? m[l] : sense == 1 ? -m[l] : -fabs(m[l] - target);
                double bkey = snok ? s[b] : sense == 0 ? m[b] : sense == 1 ? -m[b] : -fabs(m[b] - target);
                if (key > bkey) b = l;
                double v = snok ? s[l] : m[l];
                if (v < lo) lo = v;
                if (v > hi) hi = v;
            }
            for (int l = p->nlev[f]; l < L; l++) m[l] = s[l] = NAN;
            a->best[j * nf + f] = b;
            a->delta[j * nf + f] = hi - lo;
            pred += m[b] - gm;
            preds += s[b] - gs;
        }
        a->predicted[j] = pred;
        a->predicted_sn[j] = snok ? preds : NAN;
        for (int f = 0; f < nf; f++) {   /* rank 1: the largest range; ties in the order written */
            int rk = 1;
            for (int g = 0; g < nf; g++)
                if (a->delta[j * nf + g] > a->delta[j * nf + f] || (a->delta[j * nf + g] == a->delta[j * nf + f] && g < f))
                    rk++;
            a->rank[j * nf + f] = rk;
        }
    }
    return 0;
}

void ms_doe_optimum(const ms_design *dsn, const ms_variants *V, const ms_doe_analysis *a, int j, ms_override *ov)
{
    const struct ms_doeplan *p = dsn->doe;
    for (int f = 0; f < p->nf; f++) {
        int b = a->best[j * p->nf + f];
        double v = NAN;
        /* the level's value: that of a run at that level */
        for (int r = 0; r < p->nrun && isnan(v); r++)
            if (p->level[r * p->nf + f] == b + 1) v = V->val[(size_t)r * V->nstep + f + 1];
        ov[f] = (ms_override){p->slot[f], NULL, v};
    }
}

static void put(FILE *f, double v, int digits) { if (isnan(v)) fputs("nan", f); else ms_csv_put_number(f, v, digits); }

void ms_doe_write(FILE *f, const ms_design *dsn, const ms_variants *V, const ms_doe_analysis *a, const double *confirmed,
                  const unsigned char *cok, int digits)
{
    const struct ms_doeplan *p = dsn->doe;
    static const char *const sense[] = {"larger-the-better", "smaller-the-better", "nominal-the-best"};
    int nf = p->nf, L = a->maxlev;
    fputs("# the responses' S/N ratios (dB, larger the better in every sense)\nresponse,sense,target\n", f);
    for (int j = 0; j < a->nm; j++) {
        ms_csv_put_field(f, ms_meas_name(dsn, j));
        fprintf(f, ",%s,", sense[a->sense[j]]);
        if (a->sense[j] == 2) put(f, a->target[j], digits);
        fputc('\n', f);
    }
    fputs("\n# main effects: the mean of each response and of its S/N ratio at each level of each factor\n"
          "response,factor,level,value,mean,sn\n", f);
    for (int j = 0; j < a->nm; j++)
        for (int k = 0; k < nf; k++)
            for (int l = 0; l < p->nlev[k]; l++) {
                double v = NAN;
                for (int r = 0; r < p->nrun && isnan(v); r++)
                    if (p->level[r * nf + k] == l + 1) v = V->val[(size_t)r * V->nstep + k + 1];
                ms_csv_put_field(f, ms_meas_name(dsn, j));
                fputc(',', f);
                ms_csv_put_field(f, p->name[k]);
                fprintf(f, ",%d,", l + 1);
                put(f, v, digits);
                fputc(',', f);
                put(f, a->mean[((size_t)j * nf + k) * L + l], digits);
                fputc(',', f);
                put(f, a->sn[((size_t)j * nf + k) * L + l], digits);
                fputc('\n', f);
            }
    fputs("\n# factors ranked by the range of their S/N level means (of the means where an S/N is undefined); rank 1 "
          "is the largest effect\nresponse,factor,range,rank,best_level\n", f);
    for (int j = 0; j < a->nm; j++)
        for (int k = 0; k < nf; k++) {
            ms_csv_put_field(f, ms_meas_name(dsn, j));
            fputc(',', f);
            ms_csv_put_field(f, p->name[k]);
            fputc(',', f);
            put(f, a->delta[j * nf + k], digits);
            fprintf(f, ",%d,%d\n", a->rank[j * nf + k], a->best[j * nf + k] + 1);
        }
    fputs("\n# the predicted optimum of each response (the additive model of the level means) and its confirmation "
          "run\nresponse", f);
    for (int k = 0; k < nf; k++) { fputc(',', f); ms_csv_put_field(f, p->name[k]); }
    fputs(",predicted,predicted_sn,confirmed\n", f);
    ms_override ov[MAXFACTORS];
    for (int j = 0; j < a->nm; j++) {
        ms_csv_put_field(f, ms_meas_name(dsn, j));
        ms_doe_optimum(dsn, V, a, j, ov);
        for (int k = 0; k < nf; k++) { fputc(',', f); put(f, ov[k].v, digits); }
        fputc(',', f);
        put(f, a->predicted[j], digits);
        fputc(',', f);
        put(f, a->predicted_sn[j], digits);
        fputc(',', f);
        if (cok[j]) put(f, confirmed[j], digits);
        fputc('\n', f);
    }
}

void ms_doe_analysis_free(ms_doe_analysis *a)
{
    ms_free(a->best); ms_free(a->rank); ms_free(a->predicted); ms_free(a->predicted_sn);
    ms_free(a->mean); ms_free(a->sn); ms_free(a->delta); ms_free(a->sense); ms_free(a->target);
    memset(a, 0, sizeof *a);
}
