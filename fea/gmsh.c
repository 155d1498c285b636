#include "gmsh.h"
#include "../util/xalloc.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Lines of any length (getline); every count and name is as long as the
 * file makes it. */
typedef struct rd { FILE *f; int line; char *buf; size_t cap; const char *path; char *err; size_t errlen; } rd;

static int next(rd *r)
{
    if (ms_xgetline(&r->buf, &r->cap, r->f) < 0) return -1;
    r->line++;
    return 0;
}

static int fail(rd *r, const char *what)
{
    snprintf(r->err, r->errlen, "%s:%d: %s", r->path, r->line, what);
    return -1;
}

typedef struct phys { int dim, tag; char *name; } phys;

/* Node tags can be sparse: map tag -> index. */
typedef struct tagmap { int *idx; int max; } tagmap;
static void tag_set(tagmap *t, int tag, int idx)
{
    if (tag >= t->max) {
        int nm = tag * 2 + 16;
        t->idx = ms_xrealloc(t->idx, sizeof(int) * (size_t)nm);
        for (int i = t->max; i < nm; i++) t->idx[i] = -1;
        t->max = nm;
    }
    t->idx[tag] = idx;
}
static int tag_get(const tagmap *t, int tag) { return tag >= 0 && tag < t->max ? t->idx[tag] : -1; }

/* MSH 4 entities: per dimension, entity tag -> its physical tags. */
typedef struct entity { int n; int *phys; } entity;
typedef struct entities { entity *e; int max; } entities;

static entity *entity_at(entities *es, int tag)
{
    if (tag >= es->max) {
        int nm = tag * 2 + 16;
        es->e = ms_xrealloc(es->e, sizeof *es->e * (size_t)nm);
        memset(es->e + es->max, 0, sizeof *es->e * (size_t)(nm - es->max));
        es->max = nm;
    }
    return &es->e[tag];
}

/* The set of physical group (dim, tag); NULL for one without a name in
 * $PhysicalNames (counted, for the messages that name the groups). */
static fea_set *group(fea_mesh *m, const phys *ph, int nph, int dim, int tag)
{
    for (int i = 0; i < nph; i++)
        if (ph[i].dim == dim && ph[i].tag == tag) {
            const fea_set *s = fea_mesh_find_set(m, ph[i].name);
            if (s) return (fea_set *)s;
            return fea_mesh_add_set(m, ph[i].name, dim == 2 ? FEA_SET_ELEMS : dim == 1 ? FEA_SET_EDGES : FEA_SET_NODES);
        }
    int k = 0;
    while (k < m->nunnamed && (m->unnamed[k].dim != dim || m->unnamed[k].tag != tag)) k++;
    if (k == m->nunnamed && k < 16) { m->unnamed[k].dim = dim; m->unnamed[k].tag = tag; m->unnamed[k].n = 0; m->nunnamed++; }
    if (k < m->nunnamed) m->unnamed[k].n++;
    return NULL;
}

/* Gmsh's element types that msspice reads: points, lines, triangles and
 * quadrangles of any order, by their corner nodes (the first ones listed):
 * its type, the nodes on the line, the corners, and the shape (1 line, 2
 * triangle, 3 quadrangle, 15 point). */
static const struct { int type, nodes, corners, shape; } kinds[] = {
    {1, 2, 2, 1},   {2, 3, 3, 2},   {3, 4, 4, 3},   {8, 3, 2, 1},   {9, 6, 3, 2},   {10, 9, 4, 3},
    {15, 1, 1, 15}, {16, 8, 4, 3},  {20, 9, 3, 2},  {21, 10, 3, 2}, {22, 12, 3, 2}, {23, 15, 3, 2},
    {24, 15, 3, 2}, {25, 21, 3, 2}, {26, 4, 2, 1},  {27, 5, 2, 1},  {28, 6, 2, 1},  {36, 16, 4, 3},
    {37, 25, 4, 3}, {38, 36, 4, 3},
};
static int kind_of(int type)
{
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) if (kinds[i].type == type) return (int)i;
    return -1;
}

/* Add one element of gmsh kind k with its corner nodes v, in the physical
 * groups g; its elementary entity's tag beside it. */
static void add(fea_mesh *m, int k, const int *v, fea_set *const *g, int ng, int ent, int **etag, int *cap)
{
    int e = -1, shape = kinds[k].shape;
    int is_coil = 0;
    for (int i = 0; i < ng; i++) is_coil |= g[i] && !strcmp(g[i]->name, "coil");
    if (shape == 2) e = fea_mesh_add_elem(m, v[0], v[1], v[2], -1, is_coil);
    else if (shape == 3) e = fea_mesh_add_elem(m, v[0], v[1], v[2], v[3], is_coil);
    if (e >= 0) {
        if (e >= *cap) { *cap = 2 * e + 64; *etag = ms_xrealloc(*etag, sizeof **etag * (size_t)*cap); }
        (*etag)[e] = ent;
        m->nhigh += kinds[k].nodes > kinds[k].corners;
    }
    for (int i = 0; i < ng; i++) {
        if (!g[i]) continue;
        if (shape == 1 && g[i]->kind == FEA_SET_EDGES) { fea_set_push(g[i], v[0]); fea_set_push(g[i], v[1]); }
        else if ((shape == 2 || shape == 3) && g[i]->kind == FEA_SET_ELEMS) fea_set_push(g[i], e);
        else if (shape == 15 && g[i]->kind == FEA_SET_NODES) fea_set_push(g[i], v[0]);
    }
}

/* Elements on the same corners and of one elementary entity are one
 * element that MSH 2 writes once for each physical group it is in: the
 * copies go, their groups' entries point at the first. (Copies from
 * different entities are two surfaces, left for fea_check_duplicates.) */
typedef struct dupkey { int v[4]; int ent, e; } dupkey;
static int cmp_dup(const void *a, const void *b)
{
    const dupkey *p = a, *q = b;
    for (int i = 0; i < 4; i++) if (p->v[i] != q->v[i]) return p->v[i] < q->v[i] ? -1 : 1;
    if (p->ent != q->ent) return p->ent < q->ent ? -1 : 1;
    return p->e - q->e;
}
static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }

static void merge_copies(fea_mesh *m, const int *etag)
{
    dupkey *k = ms_xmalloc(sizeof *k * (size_t)m->ne);
    for (int e = 0; e < m->ne; e++) {
        for (int i = 0; i < 4; i++) k[e].v[i] = m->conn[4 * e + i];
        qsort(k[e].v, 4, sizeof(int), cmp_int);
        k[e].ent = etag[e];
        k[e].e = e;
    }
    qsort(k, (size_t)m->ne, sizeof *k, cmp_dup);
    int *to = ms_xmalloc(sizeof(int) * (size_t)m->ne), ncopy = 0;
    for (int e = 0; e < m->ne; e++) to[e] = e;
    for (int i = 1; i < m->ne; i++)
        if (!memcmp(k[i].v, k[i - 1].v, sizeof k[i].v) && k[i].ent == k[i - 1].ent) {
            to[k[i].e] = to[k[i - 1].e];
            ncopy++;
        }
    ms_free(k);
    if (ncopy) {
        int *newid = ms_xmalloc(sizeof(int) * (size_t)m->ne), n = 0;
        for (int e = 0; e < m->ne; e++) {
            if (to[e] != e) { newid[e] = -1; continue; }
            newid[e] = n;
            memmove(m->conn + 4 * n, m->conn + 4 * e, 4 * sizeof(int));
            m->reg[n] = m->reg[e];
            n++;
        }
        for (int s = 0; s < m->nset; s++) {
            fea_set *st = m->set[s];
            if (st->kind != FEA_SET_ELEMS) continue;
            for (int i = 0; i < st->n; i++) st->items[i] = newid[to[st->items[i]]];
            qsort(st->items, (size_t)st->n, sizeof(int), cmp_int);
            int u = 0;
            for (int i = 0; i < st->n; i++) if (!u || st->items[u - 1] != st->items[i]) st->items[u++] = st->items[i];
            st->n = u;
        }
        m->ne = n;
        ms_free(newid);
    }
    ms_free(to);
}

/* $PhysicalNames line: dim tag "name" (the name may hold spaces, any length). */
static int physical_name(rd *r, phys *p)
{
    char *s = r->buf, *q;
    p->dim = (int)strtol(s, &q, 10);
    if (q == s) return -1;
    s = q;
    p->tag = (int)strtol(s, &q, 10);
    if (q == s) return -1;
    char *open = strchr(q, '"'), *close = open ? strchr(open + 1, '"') : NULL;
    if (!close || close == open + 1) return -1;
    size_t n = (size_t)(close - open - 1);
    p->name = memcpy(ms_xrealloc(NULL, n + 1), open + 1, n);
    p->name[n] = 0;
    return 0;
}

/* All the integers of the current line. */
static int ints(rd *r, long **f, int *cap)
{
    char *p = r->buf, *q;
    int n = 0;
    for (;;) {
        long v = strtol(p, &q, 10);
        if (q == p) break;
        if (n == *cap) { *cap = *cap ? 2 * *cap : 16; *f = ms_xrealloc(*f, sizeof **f * (size_t)*cap); }
        (*f)[n++] = v;
        p = q;
    }
    return n;
}

/* What the sections read into, and what later sections read from. */
typedef struct msh {
    rd r;
    fea_mesh *m;
    double ver;                 /* $MeshFormat's version; 0 before it */
    phys *ph;                   /* $PhysicalNames */
    int nph;
    tagmap nodes;               /* node tag -> index in m */
    entities ent[4];            /* MSH 4 $Entities, by dimension */
    long *fld;                  /* the integers of an MSH 2 element line */
    int capf;
    fea_set **g;                /* the groups of the element block being read */
    int *etag, capt;            /* each element's elementary entity */
} msh;

static int read_format(msh *s)
{
    rd *r = &s->r;
    int ft, ds;
    if (next(r) || sscanf(r->buf, "%lf %d %d", &s->ver, &ft, &ds) != 3) return fail(r, "bad $MeshFormat");
    if (ft != 0) return fail(r, "binary .msh files are not supported (save as ASCII)");
    if (!(s->ver >= 2 && s->ver < 3) && !(s->ver >= 4 && s->ver < 5)) return fail(r, "unsupported .msh version (2.2 and 4.1 are)");
    return 0;
}

static int read_physical_names(msh *s)
{
    rd *r = &s->r;
    int n;
    if (next(r) || sscanf(r->buf, "%d", &n) != 1 || n < 0) return fail(r, "bad $PhysicalNames");
    /* storage grows with the lines read, not with the count a file claims */
    for (int i = 0; i < n; i++) {
        if ((s->nph & (s->nph - 1)) == 0) s->ph = ms_xrealloc(s->ph, sizeof *s->ph * (size_t)(s->nph ? 2 * s->nph : 1));
        if (next(r) || physical_name(r, &s->ph[s->nph])) return fail(r, "bad physical name");
        s->nph++;
    }
    return 0;
}

/* One $Entities line of dimension dim: tag, bounding box (3 numbers for
 * points, 6 otherwise), numPhysicalTags, tags, ... */
static int read_entity(msh *s, int dim)
{
    rd *r = &s->r;
    char *p = r->buf, *q;
    long tag = strtol(p, &q, 10);
    p = q;
    for (int k = 0; k < (dim == 0 ? 3 : 6); k++) { strtod(p, &q); p = q; }
    long np = strtol(p, &q, 10);
    p = q;
    if (tag < 0 || tag > 10000000 || np < 0 || np > 1000000) return fail(r, "bad entity");
    entity *e = entity_at(&s->ent[dim], (int)tag);
    e->n = 0;
    for (long k = 0; k < np; k++) {
        if ((k & (k - 1)) == 0) e->phys = ms_xrealloc(e->phys, sizeof *e->phys * (size_t)(k ? 2 * k : 1));
        long t = strtol(p, &q, 10);
        if (q == p) return fail(r, "bad entity: fewer physical tags than it counts");
        if (t < -100000000 || t > 100000000) return fail(r, "bad entity: physical tag out of range");
        e->phys[e->n++] = (int)(t < 0 ? -t : t);   /* a negative tag: the group with reversed orientation */
        p = q;
    }
    return 0;
}

static int read_entities(msh *s)
{
    rd *r = &s->r;
    long cnt[4];
    if (next(r) || sscanf(r->buf, "%ld %ld %ld %ld", &cnt[0], &cnt[1], &cnt[2], &cnt[3]) != 4) return fail(r, "bad $Entities");
    for (int dim = 0; dim < 4; dim++)
        for (long i = 0; i < cnt[dim]; i++) {
            if (next(r)) return fail(r, "truncated $Entities");
            if (read_entity(s, dim)) return -1;
        }
    return 0;
}

/* MSH 2: a count, then tag x y z lines. */
static int read_nodes2(msh *s)
{
    rd *r = &s->r;
    int n;
    if (next(r) || sscanf(r->buf, "%d", &n) != 1 || n < 0) return fail(r, "bad $Nodes");
    for (int i = 0; i < n; i++) {
        int tag;
        double x, y, z;
        if (next(r) || sscanf(r->buf, "%d %lf %lf %lf", &tag, &x, &y, &z) != 4 || tag < 0 || tag > 100000000)
            return fail(r, "bad node line");
        tag_set(&s->nodes, tag, fea_mesh_add_node(s->m, x, y, z));
    }
    return 0;
}

/* MSH 4: blocks of the tags of their nodes, then the coordinates. */
static int read_nodes4(msh *s)
{
    rd *r = &s->r;
    long nb, nn, mn, mx;
    if (next(r) || sscanf(r->buf, "%ld %ld %ld %ld", &nb, &nn, &mn, &mx) != 4) return fail(r, "bad $Nodes");
    for (long b = 0; b < nb; b++) {
        int ed, et, par, cnt, rc = 0;
        if (next(r) || sscanf(r->buf, "%d %d %d %d", &ed, &et, &par, &cnt) != 4 || cnt < 0) return fail(r, "bad node block");
        int *tags = NULL;
        for (int i = 0; i < cnt && !rc; i++) {
            if ((i & (i - 1)) == 0) tags = ms_xrealloc(tags, sizeof(int) * (size_t)(i ? 2 * i : 1));
            if (next(r) || sscanf(r->buf, "%d", &tags[i]) != 1 || tags[i] < 0 || tags[i] > 100000000) rc = fail(r, "bad node tag");
        }
        for (int i = 0; i < cnt && !rc; i++) {
            double x, y, z;
            if (next(r) || sscanf(r->buf, "%lf %lf %lf", &x, &y, &z) != 3) rc = fail(r, "bad node coordinates");
            else tag_set(&s->nodes, tags[i], fea_mesh_add_node(s->m, x, y, z));
        }
        ms_free(tags);
        if (rc) return rc;
    }
    return 0;
}

/* MSH 2: number type ntags tags... nodes... on each line; the first tag is
 * the physical group, the second the elementary entity. */
static int read_elements2(msh *s)
{
    rd *r = &s->r;
    int n;
    if (next(r) || sscanf(r->buf, "%d", &n) != 1 || n < 0) return fail(r, "bad $Elements");
    for (int i = 0; i < n; i++) {
        if (next(r)) return fail(r, "truncated $Elements");
        int nfld = ints(r, &s->fld, &s->capf);
        const long *fld = s->fld;
        if (nfld < 3 || fld[2] < 0) return fail(r, "bad element line");
        int type = (int)fld[1], ntag = (int)fld[2], kk = kind_of(type);
        if (kk < 0) continue;   /* other element types are not shells */
        int nv = kinds[kk].nodes, shape = kinds[kk].shape;
        if (nfld != 3 + ntag + nv) return fail(r, "bad element line: its node count does not match its type");
        int v[4];
        for (int k = 0; k < kinds[kk].corners; k++)
            if ((v[k] = tag_get(&s->nodes, (int)fld[3 + ntag + k])) < 0) return fail(r, "element refers to an unknown node");
        fea_set *g1 = ntag > 0 && fld[3] > 0 ? group(s->m, s->ph, s->nph, shape == 1 ? 1 : shape == 15 ? 0 : 2, (int)fld[3]) : NULL;
        add(s->m, kk, v, &g1, 1, ntag > 1 ? (int)fld[4] : -1, &s->etag, &s->capt);
    }
    return 0;
}

/* MSH 4: blocks of one entity and one element type; the groups are the
 * entity's (from $Entities). */
static int read_elements4(msh *s)
{
    rd *r = &s->r;
    long nb, ne, mn, mx;
    if (next(r) || sscanf(r->buf, "%ld %ld %ld %ld", &nb, &ne, &mn, &mx) != 4) return fail(r, "bad $Elements");
    for (long b = 0; b < nb; b++) {
        int ed, et, type, cnt;
        if (next(r) || sscanf(r->buf, "%d %d %d %d", &ed, &et, &type, &cnt) != 4 || ed < 0 || ed > 3 || cnt < 0) return fail(r, "bad element block");
        /* every physical group of the block's entity */
        const entity *e = et >= 0 && et < s->ent[ed].max ? &s->ent[ed].e[et] : NULL;
        int ng = e ? e->n : 0;
        s->g = ms_xrealloc(s->g, sizeof *s->g * (size_t)(ng ? ng : 1));
        for (int k = 0; k < ng; k++) s->g[k] = group(s->m, s->ph, s->nph, ed, e->phys[k]);
        int kk = kind_of(type);
        for (int i = 0; i < cnt; i++) {
            if (next(r)) return fail(r, "truncated element block");
            if (kk < 0) continue;
            char *p = r->buf, *q;
            strtol(p, &q, 10);
            p = q;
            int v[4];
            for (int k = 0; k < kinds[kk].nodes; k++) {
                long t = strtol(p, &q, 10);
                int idx = q == p ? -1 : tag_get(&s->nodes, (int)t);
                if (idx < 0) return fail(r, "element refers to an unknown node");
                if (k < kinds[kk].corners) v[k] = idx;
                p = q;
            }
            add(s->m, kk, v, s->g, ng, et, &s->etag, &s->capt);
        }
    }
    return 0;
}

/* The section that starts on the current line; other sections are skipped
 * line by line. */
static int read_section(msh *s)
{
    const char *l = s->r.buf;
    if (!strncmp(l, "$MeshFormat", 11)) return read_format(s);
    if (!strncmp(l, "$PhysicalNames", 14)) return read_physical_names(s);
    if (!strncmp(l, "$Entities", 9)) return read_entities(s);
    if (!strncmp(l, "$Nodes", 6)) return s->ver < 3 ? read_nodes2(s) : read_nodes4(s);
    if (!strncmp(l, "$Elements", 9)) return s->ver < 3 ? read_elements2(s) : read_elements4(s);
    return 0;
}

int fea_gmsh_read(const char *path, fea_mesh *m, char *err, size_t errlen)
{
    msh s = {.r = {ms_xfopen(path, "r"), 0, NULL, 0, path, err, errlen}, .m = m};
    rd *r = &s.r;
    if (!r->f) { snprintf(err, errlen, "cannot open mesh '%s': %s", path, strerror(errno)); return -1; }
    int rc = 0;
    while (!rc && !next(r)) rc = read_section(&s);
    if (!rc && s.ver == 0) rc = fail(r, "not a Gmsh mesh (no $MeshFormat)");
    if (!rc && m->ne == 0) rc = fail(r, "no triangles or quadrangles in the mesh");
    for (int d = 0; d < m->nset && !rc; d++)
        if (m->set[d]->kind == FEA_SET_EDGES) m->set[d]->n /= 2;
    if (!rc) merge_copies(m, s.etag);
    ms_free(s.etag);
    fclose(r->f);
    ms_free(r->buf);
    ms_free(s.nodes.idx);
    ms_free(s.fld);
    ms_free(s.g);
    for (int i = 0; i < s.nph; i++) ms_free(s.ph[i].name);
    ms_free(s.ph);
    for (int d = 0; d < 4; d++) {
        for (int i = 0; i < s.ent[d].max; i++) ms_free(s.ent[d].e[i].phys);
        ms_free(s.ent[d].e);
    }
    return rc;
}
