/* Region allocator: everything a deck and its circuit own lives in one arena
 * and is released at once, so error paths (bison recovery included) cannot
 * leak. */
#ifndef MS_ARENA_H
#define MS_ARENA_H
#include <stddef.h>

typedef struct ms_arena ms_arena;

ms_arena *ms_arena_new(void);
void ms_arena_free(ms_arena **a);                    /* in/out: NULLed */
void *ms_alloc(ms_arena *a, size_t n);               /* zeroed, never NULL (aborts on OOM) */
char *ms_strdup(ms_arena *a, const char *s);
char *ms_strndup(ms_arena *a, const char *s, size_t n);
char *ms_strlower(ms_arena *a, const char *s);       /* lower-cased copy */
char *ms_sprintf(ms_arena *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Growable array of pointers allocated in the arena. */
typedef struct { void **v; int n, cap; } ms_vec;
void ms_vec_push(ms_arena *a, ms_vec *v, void *p);
/* a NULL: the array on the heap, grown in place (a long vector leaves no
 * outgrown copies behind in an arena); ms_vec_free frees it */
void ms_vec_free(ms_vec *v);

#endif
