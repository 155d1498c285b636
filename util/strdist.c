#include "strdist.h"
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "xalloc.h"

int ms_strdist(const char *a, const char *b)
{
    int n = (int)strlen(a), m = (int)strlen(b);
    /* three rows of the optimal-string-alignment table */
    int *base = ms_xmalloc(3 * (size_t)(m + 1) * sizeof(int)), *r0 = base, *r1 = r0 + m + 1, *r2 = r1 + m + 1;
    for (int j = 0; j <= m; j++) r1[j] = j;
    for (int i = 1; i <= n; i++) {
        r2[0] = i;
        for (int j = 1; j <= m; j++) {
            int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
            int v = r1[j - 1] + (ca != cb);
            if (r1[j] + 1 < v) v = r1[j] + 1;
            if (r2[j - 1] + 1 < v) v = r2[j - 1] + 1;
            if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) && tolower((unsigned char)a[i - 2]) == cb &&
                r0[j - 2] + 1 < v)
                v = r0[j - 2] + 1;
            r2[j] = v;
        }
        int *t = r0; r0 = r1; r1 = r2; r2 = t;
    }
    int d = r1[m];
    ms_free(base);
    return d;
}

int ms_strclose(const char *a, const char *b)
{
    if (!strcasecmp(a, b)) return 0;
    int d = ms_strdist(a, b);
    return d <= (strlen(a) <= 4 ? 1 : 2);
}

const char *ms_nearest(const char *a, const char *const *names, int n)
{
    const char *best = NULL;
    int bd = 1 << 30;
    for (int i = 0; i < n; i++) {
        if (!names[i] || !ms_strclose(a, names[i])) continue;
        int d = ms_strdist(a, names[i]);
        if (d < bd) bd = d, best = names[i];
    }
    return best;
}
