#include "store.h"
#include <pthread.h>
#include <stdlib.h>
#include "../util/xalloc.h"

typedef struct entry {
    int cls;
    uint64_t key;
    void *obj;
    void (*destroy)(void *);
    unsigned long used;          /* last use, for the least-recently-used rule */
} entry;

struct ms_store {
    entry *e;
    int n, cap;
    unsigned long clock;
    pthread_mutex_t lock;
};

ms_store *ms_store_new(void)
{
    ms_store *s = ms_xcalloc(1, sizeof(ms_store));
    pthread_mutex_init(&s->lock, NULL);
    return s;
}

void ms_store_free(ms_store **s)
{
    if (!s || !*s) return;
    for (int i = 0; i < (*s)->n; i++)
        if ((*s)->e[i].destroy) (*s)->e[i].destroy((*s)->e[i].obj);
    ms_free((*s)->e);
    pthread_mutex_destroy(&(*s)->lock);
    ms_free(*s);
    *s = NULL;
}

void *ms_store_get(ms_store *s, int cls, uint64_t key)
{
    void *obj = NULL;
    pthread_mutex_lock(&s->lock);
    for (int i = 0; i < s->n && !obj; i++)
        if (s->e[i].cls == cls && s->e[i].key == key) {
            s->e[i].used = ++s->clock;
            obj = s->e[i].obj;
        }
    pthread_mutex_unlock(&s->lock);
    return obj;
}

int ms_store_has(ms_store *s, int cls, uint64_t key)
{
    int has = 0;
    pthread_mutex_lock(&s->lock);
    for (int i = 0; i < s->n && !has; i++) has = s->e[i].cls == cls && s->e[i].key == key;
    pthread_mutex_unlock(&s->lock);
    return has;
}

void ms_store_put(ms_store *s, int cls, uint64_t key, void *obj, void (*destroy)(void *), int cap)
{
    pthread_mutex_lock(&s->lock);
    if (cap > 0) {
        int count = 0, oldest = -1;
        for (int i = 0; i < s->n; i++)
            if (s->e[i].cls == cls) {
                count++;
                if (oldest < 0 || s->e[i].used < s->e[oldest].used) oldest = i;
            }
        if (count >= cap) {
            if (s->e[oldest].destroy) s->e[oldest].destroy(s->e[oldest].obj);
            s->e[oldest] = s->e[--s->n];
        }
    }
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 16;
        s->e = ms_xrealloc(s->e, (size_t)s->cap * sizeof *s->e);
    }
    s->e[s->n++] = (entry){cls, key, obj, destroy, ++s->clock};
    pthread_mutex_unlock(&s->lock);
}
