#include "card.h"
#include <string.h>
#include "../util/units.h"

const char *nl_item_text(const nl_item *it) { return it->text ? it->text : "{...}"; }

int nl_is_key(const nl_card *c, int i)
{
    return i + 1 < c->nit && nl_is_word(c->it[i]) && c->it[i + 1]->k == NL_I_EQ;
}

const ms_expr *nl_item_expr(const nl_item *it, ms_arena *a, ms_diag *dg)
{
    if (it->k == NL_I_EXPR) return it->expr;
    if (it->k != NL_I_WORD) {
        ms_error(dg, &it->loc, "expected a value, found '%s'", nl_item_text(it));
        return NULL;
    }
    double v;
    const char *trap;
    int r = ms_parse_number_range(it->text, &v, &trap);
    if (r < 0) {
        ms_error(dg, &it->loc, "number '%s' is out of range", it->text);
        return NULL;
    }
    if (r) {
        if (trap) ms_warning(dg, &it->loc, "'%s': %s", it->text, trap);
        ms_expr *e = ms_expr_num(a, v, it->loc);
        e->text = ms_strdup(a, it->text);   /* as written, for unit checks and messages */
        return e;
    }
    return nl_parse_expr_string(a, dg, it->text, it->loc);
}

static int touching(const nl_item *a, const nl_item *b)
{
    return a->loc.file == b->loc.file && a->loc.line == b->loc.line &&
           a->loc.col + (int)strlen(nl_item_text(a)) == b->loc.col;
}

static int is_op(char ch) { return ch && strchr("+-*/^", ch); }

const ms_expr *nl_items_expr(const nl_card *c, int *pi, ms_arena *a, ms_diag *dg)
{
    int i = *pi, j = i + 1, depth = c->it[i]->k == NL_I_LPAREN;
    if (c->it[i]->k == NL_I_WORD || c->it[i]->k == NL_I_LPAREN)
        for (; j < c->nit; j++) {
            const nl_item *p = c->it[j - 1], *q = c->it[j];
            const char *pt = nl_item_text(p), *qt = nl_item_text(q);
            if (q->k == NL_I_EQ || q->k == NL_I_EXPR || q->k == NL_I_STRING || (q->k == NL_I_RPAREN && !depth)) break;
            if (!depth && !touching(p, q) && !is_op(pt[strlen(pt) - 1]) && !is_op(qt[0])) break;
            if (!depth && q->k == NL_I_COMMA) break;
            depth += (q->k == NL_I_LPAREN) - (q->k == NL_I_RPAREN);
        }
    if (j == i + 1) {
        *pi = j;
        return nl_item_expr(c->it[i], a, dg);
    }
    size_t n = 1;
    for (int k = i; k < j; k++) n += strlen(nl_item_text(c->it[k]));
    char *s = ms_alloc(a, n);
    s[0] = 0;
    for (int k = i; k < j; k++) strcat(s, nl_item_text(c->it[k]));
    *pi = j;
    return nl_parse_expr_string(a, dg, s, c->it[i]->loc);
}
