/* Edit distance for "did you mean" hints: insertions, deletions,
 * substitutions and transpositions of neighbours ("raer" is one from
 * "rear"), case-insensitive. */
#ifndef MS_STRDIST_H
#define MS_STRDIST_H

int ms_strdist(const char *a, const char *b);
/* Whether b is close enough to a to suggest: distance 1 for names of up to
 * 4 characters, 2 for longer ones, and never a name equal to a. */
int ms_strclose(const char *a, const char *b);

/* The candidate nearest to a among n names (ms_strclose), NULL if none. */
const char *ms_nearest(const char *a, const char *const *names, int n);

#endif
