/* msspice merge PART... [-o FILE]: the files of `msspice run --shard K/N`
 * (sweeps or measures) put together into exactly the serial run's file.
 * Each shard opens with its record, "# msspice shard K/N deck=DIGEST
 * first=F count=C total=T", and ends with "# msspice shard K/N end rows=R
 * points=P" once complete (P: each variant's rows, "mixed" where stepped
 * sweep bounds make them differ); shards of other decks (or -D values, or
 * --digits), of another count, missing, repeated or incomplete are errors,
 * and so is a shard that does not hold what its record says (a slice past
 * the total, another number of rows or of variants). */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"
#include "cli.h"

typedef struct part {
    const char *path;
    long long k, n, first, count, total, rows, points;   /* points -1: mixed */
    unsigned long long deck;
    char *text;                  /* the whole file */
    size_t len;
    const char *header, *rows_at;   /* its header line, its first row */
    size_t hlen, rlen;
} part;

static int held(const part *p);

static int load(part *p, const char *path)
{
    memset(p, 0, sizeof *p);
    p->path = path;
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "msspice: error: cannot open '%s': %s\n", path, strerror(errno)); return -1; }
    size_t cap = 1 << 16;
    p->text = ms_xmalloc(cap);
    size_t got;
    while ((got = fread(p->text + p->len, 1, cap - p->len - 1, f)) > 0) {
        p->len += got;
        if (p->len + 1 == cap) p->text = ms_xrealloc(p->text, cap *= 2);
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) { fprintf(stderr, "msspice: error: cannot read '%s'\n", path); return -1; }
    p->text[p->len] = 0;
    char *nl = strchr(p->text, '\n');
    int used = 0;
    if (!nl || sscanf(p->text, "# msspice shard %lld/%lld deck=%llx first=%lld count=%lld total=%lld%n", &p->k, &p->n,
                      &p->deck, &p->first, &p->count, &p->total, &used) != 6 || p->text + used != nl) {
        fprintf(stderr, "%s:1:1: error: not a shard of msspice run --shard (no '# msspice shard K/N ...' line)\n", path);
        return -1;
    }
    if (!(p->k >= 1 && p->k <= p->n && p->n <= 1000000 && p->total >= 0 && p->total < 100000000 && p->first >= 0 &&
          p->count >= 0 && p->first + p->count <= p->total)) {
        fprintf(stderr, "%s:1:1: error: its record is not a slice of a run: shard %lld/%lld of variants %lld to %lld of "
                "%lld\n", path, p->k, p->n, p->first, p->first + p->count - 1, p->total);
        return -1;
    }
    /* the last line: "# msspice shard K/N end rows=R points=P" */
    const char *last = p->len >= 2 ? p->text + p->len - 2 : p->text;
    while (last > p->text && last[-1] != '\n') last--;
    char pts[16] = "";
    long long k = 0, n = 0;
    used = 0;
    if (p->text[p->len - 1] != '\n' || last <= nl ||
        sscanf(last, "# msspice shard %lld/%lld end rows=%lld points=%15[a-z0-9]%n", &k, &n, &p->rows, pts, &used) != 4 ||
        last + used != p->text + p->len - 1 || k != p->k || n != p->n) {
        fprintf(stderr, "%s: error: shard %lld/%lld is incomplete (its run was interrupted?): run it again with --shard "
                "%lld/%lld\n", path, p->k, p->n, p->k, p->n);
        return -1;
    }
    p->points = !strcmp(pts, "mixed") ? -1 : atoll(pts);
    p->header = nl + 1;
    const char *hn = strchr(p->header, '\n');
    if (!hn || hn >= last) {
        fprintf(stderr, "%s:2:1: error: no header line after the shard's record\n", path);
        return -1;
    }
    p->hlen = (size_t)(hn + 1 - p->header);
    p->rows_at = hn + 1;
    p->rlen = (size_t)(last - p->rows_at);
    return held(p);
}

/* The shard holds what its end line and its record say: R rows, and C
 * variants of P rows each (a measure file: one row a variant); where the
 * point counts are mixed, C runs of rows with equal keys (the columns before
 * freq: the stepped values). */
static int held(const part *p)
{
    long long rows = 0, groups = 0;
    int nkeys = -1, col = 0;
    for (const char *q = p->header; q < p->header + p->hlen; q++) {   /* the keys: the columns before freq */
        if (col == 0 || q[-1] == ',') {
            if (!strncmp(q, "freq,", 5) || !strncmp(q, "freq\n", 5)) { nkeys = col; break; }
        }
        if (*q == ',') col++;
    }
    const char *prev = NULL;
    size_t plen = 0;
    for (const char *q = p->rows_at; q < p->rows_at + p->rlen; q = strchr(q, '\n') + 1) {
        rows++;
        size_t klen = 0;
        for (int c = 0; nkeys > 0 && c < nkeys; c++) {
            const char *comma = memchr(q + klen, ',', (size_t)(p->rows_at + p->rlen - q) - klen);
            if (!comma) break;
            klen = (size_t)(comma - q) + 1;
        }
        if (!prev || klen != plen || memcmp(prev, q, klen) || nkeys == 0) groups++;
        prev = q, plen = klen;
    }
    const char *why = NULL;
    char a[160];
    if (rows != p->rows) snprintf(a, sizeof a, "it holds %lld rows, its end line says %lld", rows, p->rows), why = a;
    else if (nkeys < 0 && rows != p->count)
        snprintf(a, sizeof a, "it holds %lld rows of measures, its record says %lld variants", rows, p->count), why = a;
    else if (nkeys >= 0 && p->points >= 0 && rows != p->count * p->points)
        snprintf(a, sizeof a, "it holds %lld rows, not %lld variants of %lld points", rows, p->count, p->points), why = a;
    else if (nkeys >= 0 && p->points < 0 && groups != p->count)
        snprintf(a, sizeof a, "it holds %lld variants, its record says %lld", groups, p->count), why = a;
    if (!why) return 0;
    fprintf(stderr, "%s: error: shard %lld/%lld does not hold what it says: %s\n", p->path, p->k, p->n, why);
    return -1;
}

static int by_k(const void *a, const void *b)
{
    long long x = ((const part *)a)->k, y = ((const part *)b)->k;
    return (x > y) - (x < y);
}

ms_status ms_cmd_merge(int argc, char **argv)
{
    const char *out = NULL;
    part *p = ms_xcalloc((size_t)argc + 1, sizeof *p);
    int np = 0;
    ms_status rc = MS_OK;
    for (int i = 0; i < argc && !rc; i++) {
        if (!strcmp(argv[i], "-o")) {
            if (i + 1 >= argc) { fprintf(stderr, "msspice: error: -o needs a value\n"); rc = MS_ERR_INPUT; }
            else out = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1]) rc = ms_bad_option("merge", argv[i]);
        else if (load(&p[np++], argv[i])) rc = MS_ERR_INPUT;
    }
    if (!rc && !np) { fprintf(stderr, "msspice: error: merge needs the shards' files\n"); rc = MS_ERR_INPUT; }
    if (!rc) {
        qsort(p, (size_t)np, sizeof *p, by_k);
        for (int i = 0; i < np && !rc; i++) {
            const part *a = &p[i], *z = &p[0];
            if (a->n != z->n || a->deck != z->deck || a->total != z->total) {
                fprintf(stderr, "msspice merge: error: %s and %s are shards of different runs (%s)\n", z->path, a->path,
                        a->n != z->n ? "shard counts differ" : a->deck != z->deck ?
                        "decks, -D values or --digits differ" : "variant counts differ");
                rc = MS_ERR_INPUT;
            } else if (i && a->k == p[i - 1].k) {
                fprintf(stderr, "msspice merge: error: shard %lld/%lld is given twice: %s and %s\n", a->k, a->n,
                        p[i - 1].path, a->path);
                rc = MS_ERR_INPUT;
            } else if (a->hlen != z->hlen || memcmp(a->header, z->header, a->hlen)) {
                fprintf(stderr, "%s:2:1: error: its header differs from %s's: a sweep and a measure file, or another "
                        "deck\n", a->path, z->path);
                rc = MS_ERR_INPUT;
            } else if (a->points >= 0 && z->points >= 0 && a->count && z->count && a->points != z->points) {
                fprintf(stderr, "msspice merge: error: %s and %s are shards of different runs (their variants have %lld "
                        "and %lld points)\n", z->path, a->path, z->points, a->points);
                rc = MS_ERR_INPUT;
            }
        }
        long long next = 0;
        for (long long k = 1, i = 0; !rc && k <= p[0].n; k++) {
            if (i < np && p[i].k == k) {
                if (p[i].first != next) {
                    fprintf(stderr, "%s:1:1: error: shard %lld/%lld starts at variant %lld, not %lld\n", p[i].path, k,
                            p[i].n, p[i].first, next);
                    rc = MS_ERR_INPUT;
                }
                next += p[i++].count;
            } else {
                fprintf(stderr, "msspice merge: error: shard %lld/%lld is missing\n", k, p[0].n);
                rc = MS_ERR_INPUT;
            }
        }
        if (!rc && next != p[0].total) {
            fprintf(stderr, "msspice merge: error: the shards hold %lld of the run's %lld variants\n", next, p[0].total);
            rc = MS_ERR_INPUT;
        }
    }
    if (!rc) {
        FILE *f = ms_open_out(out);
        if (!f) rc = MS_ERR_INPUT;
        else {
            fwrite(p[0].header, 1, p[0].hlen, f);
            for (int i = 0; i < np; i++) fwrite(p[i].rows_at, 1, p[i].rlen, f);
            if (ms_close_out(f, out)) rc = MS_ERR_IO;
        }
    }
    for (int i = 0; i < np; i++) free(p[i].text);
    free(p);
    return rc;
}
