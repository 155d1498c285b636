/* Allocation that never returns NULL. Out of memory ends the process with
 * exit status 3 (the command), or, inside a guarded library call, unwinds
 * to the call's entry: every allocation made through these functions while
 * a guard is current is tracked, and released on unwinding, so the call
 * returns its out-of-memory status and leaks nothing. */
#ifndef MS_XALLOC_H
#define MS_XALLOC_H
#include <setjmp.h>
#include <stddef.h>

void *ms_xmalloc(size_t n);                  /* n = 0 allocates 1 byte */
void *ms_xcalloc(size_t n, size_t size);
void *ms_xrealloc(void *p, size_t n);
char *ms_xstrdup(const char *s);
/* ms_free() for everything the library allocates (tracked or not). */
void ms_free(void *p);
/* getline, whose failed allocation is out of memory as above rather than
 * the end of the file: -1 only at the end or on a read error (ferror). */
#include <stdio.h>
#include <sys/types.h>
ssize_t ms_xgetline(char **line, size_t *cap, FILE *f);
/* fopen, whose failed allocation (ENOMEM) is out of memory as above: NULL
 * only for the file's own reasons (errno set). */
FILE *ms_xfopen(const char *path, const char *mode);
/* Out of memory: unwinds to the current guard's jump target (a library
 * call's); else calls the program's fallback, which must not return (the
 * command's: "msspice: error: out of memory" and exit status 3, without
 * allocating, from any thread); else, in a process the library forked (a
 * worker, a solver: no guard there), ends it with status 3, which is how
 * its parent learns why. */
_Noreturn void ms_oom(void);
/* The program's end for out of memory outside a guard (see ms_oom). */
void ms_oom_set_fallback(void (*fn)(void));

/* A library call's guard: the live allocations of the call, released at
 * once if it runs out of memory. The call's work runs on its own thread and
 * enters no OpenMP region (a run of one thread), so an unwinding crosses
 * only the call's own frames: see docs/architecture.md for what else it
 * covers (SuiteSparse's allocations, the solver processes) and what not. */
typedef struct ms_guard ms_guard;
/* This thread's guard and jump target, to restore after the call. */
typedef struct ms_guard_frame {
    ms_guard *g;
    jmp_buf *jb;
} ms_guard_frame;
ms_guard *ms_guard_new(void);                /* NULL if that fails */
/* Makes g and jb this thread's guard and out-of-memory target. */
ms_guard_frame ms_guard_push(ms_guard *g, jmp_buf *jb);
void ms_guard_pop(ms_guard_frame saved);
/* 1 while this thread runs under a guard (a library call): work that must
 * not be cut short by an unwinding (a second thread's) stays out of it. */
int ms_guarded(void);
/* In a forked child: no guard and no program's fallback: its out of memory
 * is its exit status 3, which its parent reads, and so is a runtime
 * library's exit() after an allocation that failed. */
void ms_guard_leave(void);
/* After the guard's call: ownership of what it allocated passes to what
 * the call returns; the guard is freed. */
void ms_guard_end(ms_guard **g);
/* After an unwinding: every live allocation of the call freed, and the guard. */
void ms_guard_unwind(ms_guard **g);
/* Memory for other libraries' allocators (SuiteSparse's), tracked in the
 * current guard as above but returning NULL when it fails. */
void *ms_tracked_malloc(size_t n);
void *ms_tracked_calloc(size_t n, size_t size);
void *ms_tracked_realloc(void *p, size_t n);

#endif
