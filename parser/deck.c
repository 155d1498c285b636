#include "deck.h"
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include "../util/hash.h"
#include "../util/xalloc.h"

#define MAX_DEPTH 50

typedef struct loader {
    nl_deck *k;
    ms_diag *d;
    int ended;                 /* .end seen in the top file */
    nl_ifblock *ifb;           /* the innermost open .if block, and the branch being read */
    int ifbr;
    const nl_card *whole;      /* the .lib FILE being read whole (no section named) */
    int whole_depth, whole_told;
} loader;

/* ---------------------------------------------------------------- files */

static char *read_file(const char *path, size_t *len, int *err)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) { *err = EISDIR; return NULL; }
    FILE *f = ms_xfopen(path, "rb");
    if (!f) { *err = errno; return NULL; }
    size_t cap = 65536, n = 0;
    char *buf = NULL;
    for (;;) {
        if (!buf || n == cap) {   /* the file closed before an out-of-memory unwinding */
            char *b = ms_tracked_realloc(buf, buf ? cap *= 2 : cap);
            if (!b) { fclose(f); ms_oom(); }
            buf = b;
        }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (r == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) { ms_free(buf); *err = EIO; return NULL; }
    *len = n;
    return buf;
}

static const char *dir_join(ms_arena *a, const char *including, const char *path)
{
    if (path[0] == '/' || !including) return ms_strdup(a, path);
    const char *slash = strrchr(including, '/');
    if (!slash) return ms_strdup(a, path);
    return ms_sprintf(a, "%.*s/%s", (int)(slash - including), including, path);
}

static void collect(loader *L, nl_card *c, nl_subckt **cur, int depth);

static void parse_into(loader *L, const ms_srcfile *sf, const char *buf, size_t len, int mode, nl_subckt **cur,
                       int depth, const char *libsec, const ms_loc *secloc, const char *path)
{
    nl_deck *k = L->k;
    k->digest = ms_hash(ms_hash_str(k->digest, sf->path), buf, len);
    nl_parse p = { .arena = k->arena, .keep = k->keep, .diag = L->d, .file = sf, .mode = mode };
    nl_parse_buffer(&p, buf, len);
    if (mode == NL_MODE_TOP) { k->title = ms_strdup(k->keep, p.title ? p.title : ""); k->topfile = sf; }
    int in_sec = 0;
    for (nl_card *c = p.head; c; c = c->next) {
        if (libsec) {
            if (c->k == NL_C_LIB && c->nit == 1 && !strcasecmp(c->it[0]->text, libsec)) { in_sec = 1; continue; }
            if (c->k == NL_C_ENDL) { if (in_sec) break; continue; }
            if (!in_sec) continue;
        }
        collect(L, c, cur, depth);
        if (L->ended && mode == NL_MODE_TOP) break;
    }
    if (libsec && !in_sec) ms_error(L->d, secloc, "no section '%s' in library '%s'", libsec, path);
}

/* Parse a file and collect its cards. A non-NULL libsec takes only the cards
 * of that .lib section. */
static void load_file(loader *L, const char *path, const ms_loc *from, nl_subckt **cur, int depth,
                      const char *libsec, const ms_loc *secloc, int mode)
{
    nl_deck *k = L->k;
    if (depth > MAX_DEPTH) {
        ms_error(L->d, from, "includes nested more than %d deep", MAX_DEPTH);
        return;
    }
    char real[PATH_MAX];
    int have_real = realpath(path, real) != NULL;
    for (const ms_srcfile *s = from ? from->file : NULL; s && have_real; s = s->parent) {
        char r2[PATH_MAX];
        if (realpath(s->path, r2) && !strcmp(r2, real) && !libsec) {
            ms_error(L->d, from, "recursive include of '%s'", path);
            return;
        }
    }
    size_t len = 0;
    int err = 0;
    char *buf = read_file(path, &len, &err);
    if (!buf) {
        ms_error(L->d, from, "cannot open '%s': %s", path, strerror(err));
        k->nunread++;
        if (from) k->nmissing++;   /* an included file; the deck itself is reported alone */
        return;
    }
    ms_srcfile *sf = ms_alloc(k->keep, sizeof *sf);
    sf->path = ms_strdup(k->keep, path);
    if (from) { sf->parent = from->file; sf->parent_line = from->line; sf->parent_col = from->col; }
    /* LTspice may save a netlist as UTF-16 (with its byte-order mark): say so,
     * not "NUL byte" */
    if (len >= 2 && (((unsigned char)buf[0] == 0xff && (unsigned char)buf[1] == 0xfe) ||
                     ((unsigned char)buf[0] == 0xfe && (unsigned char)buf[1] == 0xff))) {
        ms_loc l = {sf, 1, 1};
        ms_error(L->d, &l, "the netlist is UTF-16 text: msspice reads bytes (ASCII, UTF-8 or Latin-1); convert it, "
                 "as with iconv -f UTF-16 -t UTF-8");
        ms_free(buf);
        return;
    }
    /* a UTF-8 byte-order mark is no part of the first line */
    size_t skip = len >= 3 && !memcmp(buf, "\xef\xbb\xbf", 3) ? 3 : 0;
    const char *nul = memchr(buf, 0, len);
    if (nul) {
        int line = 1, col = 1;
        for (const char *q = buf; q < nul; q++) { if (*q == '\n') { line++; col = 1; } else col++; }
        ms_loc l = {sf, line, col};
        ms_error(L->d, &l, "not a text netlist (NUL byte)");
        ms_free(buf);
        return;
    }
    if (mode == NL_MODE_TOP) {
        size_t i = 0;
        while (i < len && isspace((unsigned char)buf[i])) i++;
        if (i == len) {
            ms_loc l = {sf, 1, 1};
            ms_error(L->d, &l, "empty netlist");
            ms_free(buf);
            return;
        }
    }
    parse_into(L, sf, buf + skip, len - skip, mode, cur, depth, libsec, secloc, path);
    ms_free(buf);
}

/* ------------------------------------------------------------- collect */

static void collect_subckt(loader *L, nl_card *c, nl_subckt **cur)
{
    ms_arena *a = L->k->arena;
    if (c->nit < 1 || !nl_is_word(c->it[0])) {
        ms_error(L->d, &c->loc, ".subckt needs a name");
        return;
    }
    nl_subckt *s = ms_alloc(a, sizeof *s);
    s->name = ms_strlower(a, c->it[0]->text);
    s->loc = c->loc;
    s->parent = *cur;
    int i = 1;
    s->port = c->it + 1;
    while (i < c->nit && nl_is_word(c->it[i]) && strcasecmp(c->it[i]->text, "params:") && !nl_is_key(c, i)) i++;
    s->nport = i - 1;
    for (int j = 1; j < i; j++)   /* gnd may be a port (ground inside, as ngspice); 0 may not (ngspice rejects it) */
        if (!strcmp(c->it[j]->text, "0"))
            ms_error(L->d, &c->it[j]->loc, "ground node '0' cannot be a subcircuit port");
    if (i < c->nit && nl_is_word(c->it[i]) && !strcasecmp(c->it[i]->text, "params:")) i++;
    s->pitem = c->it + i;
    s->npitem = c->nit - i;
    for (int j = 0; j < (*cur)->subs.n; j++)
        if (!strcmp(((nl_subckt *)(*cur)->subs.v[j])->name, s->name)) {
            ms_error(L->d, &c->it[0]->loc, "subcircuit '%s' is defined twice", s->name);
            ms_note(L->d, &((nl_subckt *)(*cur)->subs.v[j])->loc, "first defined here");
        }
    ms_vec_push(a, &(*cur)->subs, s);
    *cur = s;
}

/* .if / .elseif / .else / .endif: the blocks are kept on the cards, and
 * elaboration decides the branches (the conditions read parameters). */
static void collect_if(loader *L, nl_card *c)
{
    ms_arena *a = L->k->arena;
    ms_loc *where = ms_alloc(a, sizeof *where);
    *where = c->loc;
    if (c->k == NL_C_IF) {
        nl_ifblock *b = ms_alloc(a, sizeof *b);
        b->loc = c->loc;
        b->parent = L->ifb;
        b->parent_branch = L->ifbr;
        ms_vec_push(a, &b->cond, (void *)c->cond);
        ms_vec_push(a, &b->condloc, where);
        L->ifb = b;
        L->ifbr = 0;
        return;
    }
    if (!L->ifb) {
        ms_error(L->d, &c->loc, "'%s' without '.if'", c->dot);
        return;
    }
    if (c->k == NL_C_ENDIF) {
        L->ifbr = L->ifb->parent_branch;
        L->ifb = (nl_ifblock *)L->ifb->parent;
        return;
    }
    if (L->ifb->has_else) {
        ms_error(L->d, &c->loc, "'%s' after '.else'", c->dot);
        return;
    }
    L->ifb->has_else = c->k == NL_C_ELSE;
    ms_vec_push(a, &L->ifb->cond, (void *)c->cond);
    ms_vec_push(a, &L->ifb->condloc, where);
    L->ifbr = L->ifb->cond.n - 1;
}

static int in_if(loader *L, const nl_card *c, const char *what)
{
    if (!L->ifb) return 0;
    ms_error(L->d, &c->loc, "'%s' inside a .if block is not supported: elements, subcircuit instances and dot commands "
             "can be conditional", what);
    ms_note(L->d, &L->ifb->loc, "the .if block starts here");
    return 1;
}

static void collect(loader *L, nl_card *c, nl_subckt **cur, int depth)
{
    nl_deck *k = L->k;
    int in_sub = *cur != &k->top;
    switch (c->k) {
    case NL_C_IF: case NL_C_ELSEIF: case NL_C_ELSE: case NL_C_ENDIF: collect_if(L, c); return;
    case NL_C_SUBCKT: if (!in_if(L, c, ".subckt")) collect_subckt(L, c, cur); return;
    case NL_C_ENDS:
        if (in_if(L, c, ".ends")) return;
        if (!in_sub) { ms_error(L->d, &c->loc, ".ends without .subckt"); return; }
        if (c->nit >= 1 && nl_is_word(c->it[0]) && strcasecmp(c->it[0]->text, (*cur)->name))
            ms_error(L->d, &c->it[0]->loc, ".ends '%s' closes subcircuit '%s'", c->it[0]->text, (*cur)->name);
        *cur = (nl_subckt *)(*cur)->parent;
        return;
    case NL_C_INCLUDE:
    case NL_C_LIB: {
        const char *kw = c->k == NL_C_LIB ? ".lib" : ".include";
        if (c->k == NL_C_LIB && c->nit == 1 && nl_is_word(c->it[0]) && depth > 0) {   /* section marker */
            if (L->whole && depth == L->whole_depth && !L->whole_told++)
                ms_error(L->d, &L->whole->loc, "'%s' has sections (.lib %s): name the one to read, as .lib %s %s",
                         L->whole->it[0]->text, c->it[0]->text, L->whole->it[0]->text, c->it[0]->text);
            return;
        }
        if (c->nit < 1 || (c->it[0]->k != NL_I_STRING && c->it[0]->k != NL_I_WORD)) {
            ms_error(L->d, &c->loc, "%s needs a file name", kw);
            return;
        }
        /* LTspice's .lib FILE (no section, in the deck itself): the whole file, as ngspice reads it in its LTspice mode */
        int whole = c->k == NL_C_LIB && c->nit == 1 && depth == 0;
        int want = c->k == NL_C_LIB && !whole ? 2 : 1;
        if (c->nit != want) {
            ms_error(L->d, &c->loc, c->k == NL_C_LIB ? ".lib needs a file name and a section name"
                                                     : ".include takes one file name");
            return;
        }
        const char *path = dir_join(k->arena, c->loc.file->path, c->it[0]->text);
        if (whole) {
            L->whole = c;
            L->whole_depth = depth + 1;
            L->whole_told = 0;
        }
        load_file(L, path, &c->it[0]->loc, cur, depth + 1, c->k == NL_C_LIB && !whole ? c->it[1]->text : NULL,
                  c->k == NL_C_LIB && !whole ? &c->it[1]->loc : NULL, NL_MODE_INCLUDE);
        if (whole) {
            if (!L->whole_told)
                ms_note(L->d, &c->loc, "'.lib %s' without a section reads the whole file, as LTspice does (ngspice 39 "
                        "does so in its LTspice mode only, and otherwise rejects the line)", c->it[0]->text);
            L->whole = NULL;
        }
        return;
    }
    case NL_C_ENDL: return;
    case NL_C_END:
        if (c->loc.file->parent == NULL) L->ended = 1;
        return;
    case NL_C_DOT: {   /* in the reading-order list and in its definition's body */
        c->ifb = L->ifb;
        c->ifbranch = L->ifbr;
        nl_dotref *r = ms_alloc(k->arena, sizeof *r);
        r->c = c;
        r->in = *cur;
        ms_vec_push(k->arena, &k->dots, r);
        ms_vec_push(k->arena, &(*cur)->body, c);
        return;
    }
    case NL_C_PARAM:
    case NL_C_FUNC:
        if (in_if(L, c, c->dot)) return;
        ms_vec_push(k->arena, &(*cur)->body, c);
        return;
    case NL_C_ELEM:
        c->ifb = L->ifb;
        c->ifbranch = L->ifbr;
        ms_vec_push(k->arena, &(*cur)->body, c);
        return;
    }
}

static void check_open(loader *L, const nl_subckt *cur)
{
    if (cur != &L->k->top) ms_error(L->d, &cur->loc, "subcircuit '%s' has no .ends", cur->name);
    for (const nl_ifblock *b = L->ifb; b; b = b->parent) ms_error(L->d, &b->loc, "'.if' without '.endif'");
}

static nl_deck *deck_new(void)
{
    ms_arena *keep = ms_arena_new();
    nl_deck *k = ms_alloc(keep, sizeof *k);
    k->keep = keep;
    k->arena = ms_arena_new();
    k->title = "";
    k->top.name = "";
    k->digest = MS_HASH_INIT;
    return k;
}

nl_deck *nl_deck_load(const char *path, ms_diag *dg)
{
    loader L = {deck_new(), dg, 0, NULL, 0};
    nl_subckt *cur = &L.k->top;
    load_file(&L, path, NULL, &cur, 0, NULL, NULL, NL_MODE_TOP);
    check_open(&L, cur);
    return L.k;
}

nl_deck *nl_deck_load_string(const char *name, const char *text, ms_diag *dg)
{
    loader L = {deck_new(), dg, 0, NULL, 0};
    nl_subckt *cur = &L.k->top;
    ms_srcfile *sf = ms_alloc(L.k->keep, sizeof *sf);
    sf->path = ms_strdup(L.k->keep, name);
    parse_into(&L, sf, text, strlen(text), NL_MODE_TOP, &cur, 0, NULL, NULL, name);
    check_open(&L, cur);
    return L.k;
}

void nl_deck_release_cards(nl_deck *k)
{
    ms_arena_free(&k->arena);
    memset(&k->top, 0, sizeof k->top);
    memset(&k->dots, 0, sizeof k->dots);
}

void nl_deck_free(nl_deck **k)
{
    if (!k || !*k) return;
    ms_arena *keep = (*k)->keep;
    ms_arena_free(&(*k)->arena);
    *k = NULL;
    ms_arena_free(&keep);
}

const nl_subckt *nl_find_subckt(const nl_subckt *scope, const char *name)
{
    for (; scope; scope = scope->parent)
        for (int i = 0; i < scope->subs.n; i++)
            if (!strcmp(((nl_subckt *)scope->subs.v[i])->name, name)) return scope->subs.v[i];
    return NULL;
}
