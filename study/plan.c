#include "plan.h"
#include <stdio.h>
#include <string.h>
#include "../util/xalloc.h"

static char *variant_label(const ms_variants *V, int i)
{
    size_t cap = 64 * (size_t)V->nstep + 1, n = 0;
    char *s = ms_xmalloc(cap);
    s[0] = 0;
    for (int j = 0; j < V->nstep; j++)
        n += (size_t)snprintf(s + n, cap - n, "%s%s=%.6g", j ? ", " : "", V->name[j], V->val[(size_t)i * V->nstep + j]);
    return s;
}

void ms_plan_make(ms_plan *p, const ms_variants *V, const ms_override *base, int nbase)
{
    int ns = V->nstep, nov = nbase + ns;
    p->n = V->n;
    p->runs = ms_xcalloc((size_t)V->n, sizeof *p->runs);
    p->ovs = ms_xcalloc((size_t)V->n * (size_t)(nov ? nov : 1), sizeof *p->ovs);
    p->label = ns ? ms_xcalloc((size_t)V->n, sizeof *p->label) : NULL;
    for (int i = 0; i < V->n; i++) {
        ms_override *o = p->ovs + (size_t)i * nov;
        memcpy(o, base, (size_t)nbase * sizeof *o);
        int k = nbase;
        for (int j = 0; j < ns; j++)
            if (V->slot[j] >= 0) o[k++] = (ms_override){V->slot[j], NULL, V->val[(size_t)i * ns + j]};
        p->runs[i] = (ms_run){o, k, ns ? (p->label[i] = variant_label(V, i)) : NULL};
    }
}

void ms_plan_free(ms_plan *p)
{
    if (p->label)
        for (int i = 0; i < p->n; i++) ms_free(p->label[i]);
    ms_free(p->label);
    ms_free(p->runs);
    ms_free(p->ovs);
    memset(p, 0, sizeof *p);
}
