#include "arena.h"
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "xalloc.h"

typedef struct block { struct block *next; size_t used, cap; double data[]; } block;
struct ms_arena { block *head; };


ms_arena *ms_arena_new(void)
{
    ms_arena *a = ms_xmalloc(sizeof *a);
    a->head = NULL;
    return a;
}

void ms_arena_free(ms_arena **a)
{
    if (!a || !*a) return;
    block *b = (*a)->head;
    while (b) { block *n = b->next; ms_free(b); b = n; }
    ms_free(*a);
    *a = NULL;
}

void *ms_alloc(ms_arena *a, size_t n)
{
    const size_t al = 8;   /* enough for every type the project stores (no long double) */
    n = (n + al - 1) / al * al;
    if (!a->head || a->head->cap - a->head->used < n) {
        size_t cap = n > 65536 ? n : 65536;
        block *b = ms_xmalloc(sizeof *b + cap);
        b->cap = cap; b->used = 0; b->next = a->head;
        a->head = b;
    }
    void *p = (char *)a->head->data + a->head->used;
    a->head->used += n;
    memset(p, 0, n);
    return p;
}

char *ms_strndup(ms_arena *a, const char *s, size_t n)
{
    char *p = ms_alloc(a, n + 1);
    memcpy(p, s, n);
    p[n] = 0;
    return p;
}

char *ms_strdup(ms_arena *a, const char *s) { return ms_strndup(a, s, strlen(s)); }

char *ms_strlower(ms_arena *a, const char *s)
{
    char *p = ms_strdup(a, s);
    for (char *q = p; *q; q++) *q = (char)tolower((unsigned char)*q);
    return p;
}

char *ms_sprintf(ms_arena *a, const char *fmt, ...)
{
    va_list ap, ap2;
    va_start(ap, fmt);
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *p = ms_alloc(a, (size_t)n + 1);
    vsnprintf(p, (size_t)n + 1, fmt, ap2);
    va_end(ap2);
    return p;
}

void ms_vec_push(ms_arena *a, ms_vec *v, void *p)
{
    if (v->n == v->cap && !a) {
        v->cap = v->cap ? 2 * v->cap : 8;
        v->v = ms_xrealloc(v->v, (size_t)v->cap * sizeof *v->v);
    } else if (v->n == v->cap) {
        int cap = v->cap ? 2 * v->cap : 8;
        void **nv = ms_alloc(a, (size_t)cap * sizeof *nv);
        if (v->n) memcpy(nv, v->v, (size_t)v->n * sizeof *nv);
        v->v = nv; v->cap = cap;
    }
    v->v[v->n++] = p;
}

void ms_vec_free(ms_vec *v)
{
    ms_free(v->v);
    *v = (ms_vec){0};
}
