#include "stamp.h"
#include <assert.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"


void ms_pattern_init(ms_pattern *p, int n)
{
    memset(p, 0, sizeof *p);
    p->n = n;
}

void ms_pattern_free(ms_pattern *p)
{
    ms_free(p->rrow); ms_free(p->rcol); ms_free(p->Ap); ms_free(p->Ai); ms_free(p->pos);
    ms_free(p->Rp); ms_free(p->Rj); ms_free(p->Rq);
    memset(p, 0, sizeof *p);
}

int ms_stamp_reserve(ms_stamp *s, int row, int col)
{
    ms_pattern *p = s->pat;
    if (row < 0 || col < 0) return -1;
    assert(row < p->n && col < p->n && !p->Ap);   /* an unknown of the pattern, before ms_pattern_finish */
    if (p->nres == p->capres) {
        p->capres = p->capres ? 2 * p->capres : 1024;
        p->rrow = ms_xrealloc(p->rrow, (size_t)p->capres * sizeof(int));
        p->rcol = ms_xrealloc(p->rcol, (size_t)p->capres * sizeof(int));
    }
    p->rrow[p->nres] = row;
    p->rcol[p->nres] = col;
    return p->nres++;
}

void ms_stamp_reserve4(ms_stamp *s, int a, int b, int *slots)
{
    ms_stamp_reserve_cross(s, a, b, a, b, slots);
}

void ms_stamp_reserve_cross(ms_stamp *s, int a, int b, int c, int d, int *slots)
{
    slots[0] = ms_stamp_reserve(s, a, c);
    slots[1] = ms_stamp_reserve(s, a, d);
    slots[2] = ms_stamp_reserve(s, b, c);
    slots[3] = ms_stamp_reserve(s, b, d);
}

void ms_stamp_y4(ms_stamp *s, const int *slots, double complex y)
{
    ms_stamp_add(s, slots[0], y);
    ms_stamp_add(s, slots[1], -y);
    ms_stamp_add(s, slots[2], -y);
    ms_stamp_add(s, slots[3], y);
}

/* Counting sort by column, then by row within each column; duplicates merge. */
void ms_pattern_finish(ms_pattern *p)
{
    int n = p->n, m = p->nres + n;
    int *row = ms_xrealloc(NULL, (size_t)m * sizeof(int)), *col = ms_xrealloc(NULL, (size_t)m * sizeof(int));
    memcpy(row, p->rrow, (size_t)p->nres * sizeof(int));
    memcpy(col, p->rcol, (size_t)p->nres * sizeof(int));
    for (int i = 0; i < n; i++) { row[p->nres + i] = i; col[p->nres + i] = i; }
    /* order entries by (col, row) with two stable counting passes */
    int *cnt = ms_xcalloc((size_t)n + 1, sizeof(int)), *ord = ms_xmalloc((size_t)m * sizeof(int)),
        *tmp = ms_xmalloc((size_t)m * sizeof(int));
    for (int k = 0; k < m; k++) cnt[row[k] + 1]++;
    for (int i = 0; i < n; i++) cnt[i + 1] += cnt[i];
    for (int k = 0; k < m; k++) tmp[cnt[row[k]]++] = k;
    memset(cnt, 0, ((size_t)n + 1) * sizeof(int));
    for (int k = 0; k < m; k++) cnt[col[k] + 1]++;
    for (int i = 0; i < n; i++) cnt[i + 1] += cnt[i];
    for (int k = 0; k < m; k++) { int e = tmp[k]; ord[cnt[col[e]]++] = e; }
    p->Ap = ms_xrealloc(p->Ap, ((size_t)n + 1) * sizeof(int));
    p->Ai = ms_xrealloc(p->Ai, (size_t)m * sizeof(int));
    p->pos = ms_xrealloc(p->pos, (size_t)(p->nres ? p->nres : 1) * sizeof(int));
    int nz = 0, c = -1;
    for (int k = 0; k < m; k++) {
        int e = ord[k];
        if (col[e] != c) {
            while (c < col[e]) p->Ap[++c] = nz;
            p->Ai[nz++] = row[e];
        } else if (p->Ai[nz - 1] != row[e])
            p->Ai[nz++] = row[e];
        if (e < p->nres) p->pos[e] = nz - 1;
    }
    while (c < n) p->Ap[++c] = nz;
    assert(c == n && nz >= n && nz <= m);   /* every column, the diagonal in each, no slot lost */
    p->nnz = nz;
    /* the transpose: a column-major walk fills each row in column order */
    p->Rp = ms_xrealloc(p->Rp, ((size_t)n + 1) * sizeof(int));
    p->Rj = ms_xrealloc(p->Rj, (size_t)(nz ? nz : 1) * sizeof(int));
    p->Rq = ms_xrealloc(p->Rq, (size_t)(nz ? nz : 1) * sizeof(int));
    memset(cnt, 0, ((size_t)n + 1) * sizeof(int));
    for (int q = 0; q < nz; q++) cnt[p->Ai[q] + 1]++;
    for (int i = 0; i < n; i++) cnt[i + 1] += cnt[i];
    memcpy(p->Rp, cnt, ((size_t)n + 1) * sizeof(int));
    for (int j = 0; j < n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++) {
            int u = cnt[p->Ai[q]]++;
            p->Rj[u] = j;
            p->Rq[u] = q;
        }
    ms_free(row); ms_free(col); ms_free(cnt); ms_free(ord); ms_free(tmp);
}

void ms_stamp_alloc(ms_stamp *s, ms_pattern *p)
{
    assert(p->Ap);   /* the pattern finished */
    s->pat = p;
    s->Ax = ms_xcalloc((size_t)(p->nnz ? p->nnz : 1), sizeof(double complex));
    s->b = ms_xcalloc((size_t)(p->n ? p->n : 1), sizeof(double complex));
    s->scratch = NULL;
}

void ms_stamp_release(ms_stamp *s)
{
    ms_free(s->Ax);
    ms_free(s->b);
    s->Ax = s->b = NULL;
}

void ms_stamp_clear(ms_stamp *s)
{
    memset(s->Ax, 0, (size_t)s->pat->nnz * sizeof(double complex));
    memset(s->b, 0, (size_t)s->pat->n * sizeof(double complex));
}
