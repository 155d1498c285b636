/* The orthogonal arrays of .doe: L9 is thesis Table 4's array row for row;
 * every array is orthogonal (in any two columns every pair of levels occurs
 * equally often) and balanced (every level of a column equally often); the
 * first row is all ones and the arrays' sizes and level counts are
 * Taguchi's; an unknown name is refused. */
#include <stdlib.h>
#include <string.h>
#include "../../analyses/doe.h"
#include "unit.h"

static int orthogonal(const int *t, int nrun, int ncol, const int *lev, char *why, size_t cap)
{
    for (int a = 0; a < ncol; a++) {
        for (int l = 1; l <= lev[a]; l++) {
            int n = 0;
            for (int r = 0; r < nrun; r++) n += t[r * ncol + a] == l;
            if (n * lev[a] != nrun) { snprintf(why, cap, "column %d level %d occurs %d times", a + 1, l, n); return 0; }
        }
        for (int b = a + 1; b < ncol; b++)
            for (int la = 1; la <= lev[a]; la++)
                for (int lb = 1; lb <= lev[b]; lb++) {
                    int n = 0;
                    for (int r = 0; r < nrun; r++) n += t[r * ncol + a] == la && t[r * ncol + b] == lb;
                    if (n * lev[a] * lev[b] != nrun) {
                        snprintf(why, cap, "columns %d, %d: levels (%d, %d) occur %d times", a + 1, b + 1, la, lb, n);
                        return 0;
                    }
                }
    }
    return 1;
}

int main(void)
{
    /* thesis Table 4: runs x (H, h, d, t) */
    static const int table4[9][4] = {{1, 1, 1, 1}, {1, 2, 2, 2}, {1, 3, 3, 3}, {2, 1, 2, 3}, {2, 2, 3, 1},
                                     {2, 3, 1, 2}, {3, 1, 3, 2}, {3, 2, 1, 3}, {3, 3, 2, 1}};
    int nrun, ncol, lev[16], *t = NULL;
    CHECK("doe.l9.exists", !ms_doe_array("L9", &nrun, &ncol, lev, &t) && nrun == 9 && ncol == 4, "L9: %d x %d", nrun, ncol);
    int same = t != NULL;
    for (int r = 0; r < 9 && same; r++)
        for (int c = 0; c < 4; c++) same &= t[r * 4 + c] == table4[r][c];
    CHECK("doe.l9.table4", same, "L9 differs from thesis Table 4");
    free(t);

    static const struct { const char *name; int nrun, ncol, lev0, lev1; } want[] = {
        {"L4", 4, 3, 2, 2}, {"L8", 8, 7, 2, 2}, {"L9", 9, 4, 3, 3}, {"L16", 16, 5, 4, 4}, {"L18", 18, 8, 2, 3},
        {"L27", 27, 13, 3, 3},
    };
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        char id[64], why[128] = "";
        t = NULL;
        int r = ms_doe_array(want[i].name, &nrun, &ncol, lev, &t);
        snprintf(id, sizeof id, "doe.%s.shape", want[i].name);
        CHECK(id, !r && nrun == want[i].nrun && ncol == want[i].ncol && lev[0] == want[i].lev0 && lev[ncol - 1] == want[i].lev1,
              "%d runs, %d columns, levels %d..%d", nrun, ncol, lev[0], lev[ncol - 1]);
        if (r) continue;
        snprintf(id, sizeof id, "doe.%s.orthogonal", want[i].name);
        CHECK(id, orthogonal(t, nrun, ncol, lev, why, sizeof why), "%s", why);
        int ones = 1;
        for (int c = 0; c < ncol; c++) ones &= t[c] == 1;
        snprintf(id, sizeof id, "doe.%s.first-row", want[i].name);
        CHECK(id, ones, "first row not all ones");
        free(t);
    }
    /* Taguchi's L27 rows 4 and 10 (as printed in his tables) */
    t = NULL;
    ms_doe_array("l27", &nrun, &ncol, lev, &t);
    static const int r4[13] = {1, 2, 2, 2, 1, 1, 1, 2, 2, 2, 3, 3, 3}, r10[13] = {2, 1, 2, 3, 1, 2, 3, 1, 2, 3, 1, 2, 3};
    CHECK("doe.L27.rows", t && !memcmp(t + 3 * 13, r4, sizeof r4) && !memcmp(t + 9 * 13, r10, sizeof r10),
          "row 4 or 10 differs");
    free(t);
    t = NULL;
    CHECK("doe.unknown", ms_doe_array("L12", &nrun, &ncol, lev, &t) == -1 && t == NULL, "L12 accepted");
    return unit_failures ? 1 : 0;
}
