/* A run's memo of expensive derived data, shared by its variants: built FEA
 * models and their impedance tables, found again by a hash of everything
 * they depend on. Objects of a class with a capacity are dropped least
 * recently used first; the others live as long as the store. Getting and
 * putting are thread safe (evaluations on the threads memoise area() here);
 * an object of a class with a capacity may be released by a later put, so
 * only one thread at a time uses those (variants are prepared one after
 * another). */
#ifndef MS_STORE_H
#define MS_STORE_H
#include <stdint.h>

typedef struct ms_store ms_store;
/* The classes of stored objects, one per kind of memo. */
enum { MS_STORE_FEA_MODEL = 1, MS_STORE_FEA_Z, MS_STORE_CURVE, MS_STORE_AREA,
       MS_STORE_FIELD /* an enclosure's sound field over a sweep (elements/body.c) */,
       MS_STORE_AHEAD /* a job done in a worker process before the variants are prepared (core/ahead.h) */ };

ms_store *ms_store_new(void);
void ms_store_free(ms_store **s);
/* The object kept under (cls, key), or NULL. */
void *ms_store_get(ms_store *s, int cls, uint64_t key);
/* Whether an object is kept under (cls, key), without counting as a use. */
int ms_store_has(ms_store *s, int cls, uint64_t key);
/* Keeps obj under (cls, key); destroy(obj) releases it. cap > 0: at most cap
 * objects of the class (an older one may be released now). */
void ms_store_put(ms_store *s, int cls, uint64_t key, void *obj, void (*destroy)(void *), int cap);

#endif
