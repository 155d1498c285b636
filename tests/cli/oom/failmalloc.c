/* LD_PRELOAD shim for tests/cli/oom.sh: the FAILMALLOC_AT-th call (from 1)
 * of malloc, calloc and realloc together returns NULL with ENOMEM, as KLU's
 * own tests fail their Nth allocation; with FAILMALLOC_COUNT=FILE the number
 * of calls is appended there at exit, a line per process (a forked child
 * counts on from its parent's count and ends with _exit). With
 * FAILMALLOC_CHILD=1 only forked children fail, each counting from its
 * fork (tests/cli/oom-child.sh). glibc's own entry points do the work, so
 * the shim itself never allocates. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/syscall.h>
#include <unistd.h>

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);

static long at = -2, calls, child_calls;
static int child_only = -1, in_child;

static void forked(void) { in_child = 1, child_calls = 0; }

static int fail(void)
{
    if (at == -2) {
        const char *s = getenv("FAILMALLOC_AT"), *c = getenv("FAILMALLOC_CHILD");
        at = s ? atol(s) : -1;
        child_only = c && *c == '1';
        if (child_only) pthread_atfork(NULL, NULL, forked);
    }
    long n = __atomic_add_fetch(&calls, 1, __ATOMIC_RELAXED);
    if (child_only) {
        if (!in_child) return 0;
        n = __atomic_add_fetch(&child_calls, 1, __ATOMIC_RELAXED);
    }
    if (n != at) return 0;
    errno = ENOMEM;
    return 1;
}

void *malloc(size_t n) { return fail() ? NULL : __libc_malloc(n); }
void *calloc(size_t n, size_t s) { return fail() ? NULL : __libc_calloc(n, s); }
void *realloc(void *p, size_t n) { return fail() ? NULL : __libc_realloc(p, n); }

__attribute__((destructor)) static void report(void)
{
    const char *f = getenv("FAILMALLOC_COUNT");
    if (child_only == 1 && !in_child) return;   /* FAILMALLOC_CHILD: the children's own counts alone */
    int fd = f ? open(f, O_WRONLY | O_APPEND | O_CREAT, 0644) : -1;
    if (fd < 0) return;
    char b[24];
    int len = snprintf(b, sizeof b, "%ld\n", child_only == 1 ? child_calls : calls);
    if (write(fd, b, (size_t)len) != len) { /* a short count only narrows the test */ }
    close(fd);
}

void _exit(int status)
{
    report();
    syscall(SYS_exit_group, status);
    for (;;) {}
}
