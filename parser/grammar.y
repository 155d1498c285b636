/* SPICE netlist grammar: one card per logical line. Element lines and the
 * dot commands other than the structural ones are item lists read by
 * elaboration (so a new element type or dot command never changes this
 * file); .param and .func are parsed in full, and expressions in {..} or
 * '..' everywhere. */
%code requires {
#include "card.h"
typedef void *yyscan_t;
}
%code provides {
int nl_yylex(NL_YYSTYPE *lval, NL_YYLTYPE *lloc, yyscan_t scanner);
}
%code {
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"
/* the parser's stack, should it outgrow its start: checked like every allocation */
#define YYMALLOC ms_xmalloc
#define YYFREE ms_free
static void nl_yyerror(NL_YYLTYPE *l, yyscan_t sc, nl_parse *p, const char *msg);
static ms_loc L(nl_parse *p, NL_YYLTYPE l) { ms_loc r = { p->file, l.first_line, l.first_column }; return r; }
static nl_item *item(nl_parse *p, nl_ikind k, const char *text, const ms_expr *e, NL_YYLTYPE l);
static nl_card *card(nl_parse *p, nl_ckind k, const char *dot, ms_vec *items, ms_vec *as, NL_YYLTYPE l);
static nl_assign *assign(nl_parse *p, const char *name, ms_vec *args, const ms_expr *e, NL_YYLTYPE l);
#define A (p->arena)
#define X (p->keep ? p->keep : p->arena)   /* what outlives the cards */
}

%define api.prefix {nl_yy}
%define api.pure full
%define parse.error detailed
%locations
%expect 0
%param {yyscan_t scanner}
%parse-param {nl_parse *p}

%union {
    char *s;
    struct { double v; const char *text; } num;   /* a number, and its text */
    ms_expr *e;
    ms_vec *v;
    nl_item *it;
    nl_assign *as;
}

%token START_DECK START_EXPR
%token EOL "end of line"
%token <s> WORD "word" STRING "string" IDENT "identifier"
%token <num> NUMBER "number"
%token QUOTE "'"
%token <s> DOT_PARAM ".param" DOT_FUNC ".func" DOT_SUBCKT ".subckt" DOT_ENDS ".ends"
%token <s> DOT_INCLUDE ".include" DOT_LIB ".lib" DOT_ENDL ".endl" DOT_END ".end" DOT_OTHER "dot command"
%token <s> DOT_IF ".if" DOT_ELSEIF ".elseif" DOT_ELSE ".else" DOT_ENDIF ".endif"
%token POW "**" LE "<=" GE ">=" EQ "==" NE "!=" AND "&&" OR "||"

%type <v> items elem_items assigns args idlist idlist_opt
%type <it> item
%type <as> assign
%type <e> expr
%type <s> generic_dot

%right '?' ':'
%left OR
%left AND
%left EQ NE
%left '<' '>' LE GE
%left '+' '-'
%left '*' '/'
%precedence UMINUS '!'
%left POW

%%

input
    : START_DECK lines
    | START_EXPR expr          { p->expr = $2; }
    | START_EXPR expr EOL      { p->expr = $2; }
    ;

lines
    : %empty
    | lines line
    ;

/* line: WORD item* EOL | .dotcommand ... EOL | EOL */
line
    : EOL
    | elem_items EOL            { card(p, NL_C_ELEM, NULL, $1, NULL, @1); }
    | DOT_PARAM assigns EOL     { card(p, NL_C_PARAM, $1, NULL, $2, @1); }
    | DOT_FUNC IDENT '(' idlist_opt ')' '=' expr EOL
                                { ms_vec *v = ms_alloc(A, sizeof *v); ms_vec_push(A, v, assign(p, $2, $4, $7, @2));
                                  card(p, NL_C_FUNC, $1, NULL, v, @1); }
    | DOT_FUNC IDENT '(' idlist_opt ')' expr EOL
                                { ms_vec *v = ms_alloc(A, sizeof *v); ms_vec_push(A, v, assign(p, $2, $4, $6, @2));
                                  card(p, NL_C_FUNC, $1, NULL, v, @1); }
    | DOT_SUBCKT items EOL      { card(p, NL_C_SUBCKT, $1, $2, NULL, @1); }
    | DOT_ENDS items EOL        { card(p, NL_C_ENDS, $1, $2, NULL, @1); }
    | DOT_INCLUDE items EOL     { card(p, NL_C_INCLUDE, $1, $2, NULL, @1); }
    | DOT_LIB items EOL         { card(p, NL_C_LIB, $1, $2, NULL, @1); }
    | DOT_ENDL items EOL        { card(p, NL_C_ENDL, $1, $2, NULL, @1); }
    | DOT_END items EOL         { card(p, NL_C_END, $1, $2, NULL, @1); }
    | generic_dot items EOL     { card(p, NL_C_DOT, $1, $2, NULL, @1); }
    | DOT_IF expr EOL           { card(p, NL_C_IF, $1, NULL, NULL, @1)->cond = $2; }
    | DOT_ELSEIF expr EOL       { card(p, NL_C_ELSEIF, $1, NULL, NULL, @1)->cond = $2; }
    | DOT_ELSE items EOL        { card(p, NL_C_ELSE, $1, $2, NULL, @1); }
    | DOT_ENDIF items EOL       { card(p, NL_C_ENDIF, $1, $2, NULL, @1); }
    | error EOL                 { yyerrok; }
    ;

generic_dot: DOT_OTHER ;

elem_items
    : WORD                      { $$ = ms_alloc(A, sizeof *$$); ms_vec_push(A, $$, item(p, NL_I_WORD, $1, NULL, @1)); }
    | elem_items item           { ms_vec_push(A, $1, $2); $$ = $1; }
    ;

items
    : %empty                    { $$ = ms_alloc(A, sizeof *$$); }
    | items item                { ms_vec_push(A, $1, $2); $$ = $1; }
    ;

item
    : WORD                      { $$ = item(p, NL_I_WORD, $1, NULL, @1); }
    | STRING                    { $$ = item(p, NL_I_STRING, $1, NULL, @1); }
    | '='                       { $$ = item(p, NL_I_EQ, "=", NULL, @1); }
    | '('                       { $$ = item(p, NL_I_LPAREN, "(", NULL, @1); }
    | ')'                       { $$ = item(p, NL_I_RPAREN, ")", NULL, @1); }
    | ','                       { $$ = item(p, NL_I_COMMA, ",", NULL, @1); }
    | '{' expr '}'              { $$ = item(p, NL_I_EXPR, NULL, $2, @1); }
    | QUOTE expr QUOTE          { $$ = item(p, NL_I_EXPR, NULL, $2, @1); }
    ;

/* .param name=expr ... | .param f(x,y)=expr */
assigns
    : assign                    { $$ = ms_alloc(A, sizeof *$$); ms_vec_push(A, $$, $1); }
    | assigns assign            { ms_vec_push(A, $1, $2); $$ = $1; }
    | assigns ',' assign        { ms_vec_push(A, $1, $3); $$ = $1; }
    ;

assign
    : IDENT '=' expr                        { $$ = assign(p, $1, NULL, $3, @1); }
    | IDENT '(' idlist_opt ')' '=' expr     { $$ = assign(p, $1, $3, $6, @1); }
    ;

idlist_opt
    : %empty                    { $$ = ms_alloc(X, sizeof *$$); }
    | idlist
    ;

idlist
    : IDENT                     { $$ = ms_alloc(X, sizeof *$$); ms_vec_push(X, $$, ms_strlower(X, $1)); }
    | idlist ',' IDENT          { ms_vec_push(X, $1, ms_strlower(X, $3)); $$ = $1; }
    ;

expr
    : NUMBER                    { $$ = ms_expr_num(X, $1.v, L(p, @1)); if ($1.text) $$->text = ms_strdup(X, $1.text); }
    | IDENT                     { $$ = ms_expr_var(X, $1, L(p, @1)); }
    | IDENT '(' ')'             { $$ = ms_expr_call(X, $1, NULL, L(p, @1)); }
    | IDENT '(' args ')'        { $$ = ms_expr_call(X, $1, $3, L(p, @1)); }
    | '(' expr ')'              { $$ = $2; }
    | '{' expr '}'              { $$ = $2; }
    | QUOTE expr QUOTE          { $$ = $2; }
    | '-' expr %prec UMINUS     { $$ = ms_expr_un(X, ME_NEG, $2, L(p, @1)); }
    | '+' expr %prec UMINUS     { $$ = $2; }
    | '!' expr                  { $$ = ms_expr_un(X, ME_NOT, $2, L(p, @1)); }
    | expr '+' expr             { $$ = ms_expr_bin(X, MB_ADD, $1, $3, L(p, @2)); }
    | expr '-' expr             { $$ = ms_expr_bin(X, MB_SUB, $1, $3, L(p, @2)); }
    | expr '*' expr             { $$ = ms_expr_bin(X, MB_MUL, $1, $3, L(p, @2)); }
    | expr '/' expr             { $$ = ms_expr_bin(X, MB_DIV, $1, $3, L(p, @2)); }
    | expr POW expr             { $$ = ms_expr_bin(X, MB_POW, $1, $3, L(p, @2)); }
    | expr '<' expr             { $$ = ms_expr_bin(X, MB_LT, $1, $3, L(p, @2)); }
    | expr '>' expr             { $$ = ms_expr_bin(X, MB_GT, $1, $3, L(p, @2)); }
    | expr LE expr              { $$ = ms_expr_bin(X, MB_LE, $1, $3, L(p, @2)); }
    | expr GE expr              { $$ = ms_expr_bin(X, MB_GE, $1, $3, L(p, @2)); }
    | expr EQ expr              { $$ = ms_expr_bin(X, MB_EQ, $1, $3, L(p, @2)); }
    | expr NE expr              { $$ = ms_expr_bin(X, MB_NE, $1, $3, L(p, @2)); }
    | expr AND expr             { $$ = ms_expr_bin(X, MB_AND, $1, $3, L(p, @2)); }
    | expr OR expr              { $$ = ms_expr_bin(X, MB_OR, $1, $3, L(p, @2)); }
    | expr '?' expr ':' expr    { $$ = ms_expr_cond(X, $1, $3, $5, L(p, @2)); }
    ;

args
    : expr                      { $$ = ms_alloc(X, sizeof *$$); ms_vec_push(X, $$, $1); }
    | args ',' expr             { ms_vec_push(X, $1, $3); $$ = $1; }
    ;

%%

static void nl_yyerror(NL_YYLTYPE *l, yyscan_t sc, nl_parse *p, const char *msg)
{
    (void)sc;
    ms_loc loc = L(p, *l);
    if (!strcmp(msg, "memory exhausted")) msg = "expression or line nested too deeply";
    ms_error(p->diag, &loc, "%s", msg);
}

static nl_item *item(nl_parse *p, nl_ikind k, const char *text, const ms_expr *e, NL_YYLTYPE l)
{
    nl_item *it = ms_alloc(A, sizeof *it);
    it->k = k; it->text = text; it->expr = e; it->loc = L(p, l);
    return it;
}

static nl_card *card(nl_parse *p, nl_ckind k, const char *dot, ms_vec *items, ms_vec *as, NL_YYLTYPE l)
{
    nl_card *c = ms_alloc(A, sizeof *c);
    c->k = k;
    c->loc = L(p, l);
    c->dot = dot;
    if (items) { c->it = (nl_item **)items->v; c->nit = items->n; }
    if (as) { c->as = (nl_assign **)as->v; c->nas = as->n; }
    *p->tail = c;
    p->tail = &c->next;
    return c;
}

static nl_assign *assign(nl_parse *p, const char *name, ms_vec *args, const ms_expr *e, NL_YYLTYPE l)
{
    nl_assign *a = ms_alloc(X, sizeof *a);
    a->name = ms_strlower(X, name);
    a->e = e;
    a->nargs = args ? args->n : -1;
    a->argn = args ? (const char **)args->v : NULL;
    a->loc = L(p, l);
    return a;
}

int nl_lex_run(nl_parse *p, const char *buf, size_t len);

int nl_parse_buffer(nl_parse *p, const char *buf, size_t len)
{
    int before = p->diag->nerr;
    if (!p->tail) p->tail = &p->head;
    while (*p->tail) p->tail = &(*p->tail)->next;
    nl_lex_run(p, buf, len);
    return p->diag->nerr - before;
}

const ms_expr *nl_parse_expr_string(ms_arena *a, ms_diag *dg, const char *s, ms_loc loc)
{
    /* Locations continue from the item's own place in the netlist. */
    nl_parse p = { .arena = a, .diag = dg, .file = loc.file, .mode = NL_MODE_EXPR,
                   .line0 = loc.line, .col0 = loc.col };
    int before = dg->nerr;
    nl_lex_run(&p, s, strlen(s));
    if (dg->nerr != before || !p.expr) return NULL;
    return p.expr;
}
