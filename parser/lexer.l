/* Reentrant SPICE netlist scanner. Line structure (title, '*' comments,
 * ';' and ngspice's ' $' inline comments, '+' continuation) is resolved here, so the grammar
 * sees one logical line per card ending in EOL. */
%{
#include <ctype.h>
#include <string.h>
#include <strings.h>
#include "card.h"
#include "../util/sivalue.h"
#include "../util/units.h"
#include "../util/xalloc.h"
#include "grammar.h"
#define YYSTYPE NL_YYSTYPE
#define YYLTYPE NL_YYLTYPE

#define YY_EXTRA_TYPE struct lexctx *
/* control: 1 after '.control' on this line, 2 inside its block (ngspice's
 * script, skipped to '.endc': its commands are not netlist cards) */
struct lexctx { nl_parse *p; int line, col; int first; int control; ms_loc control_at; int hash_told; };

/* Advance the location over yytext; tokens start where the last one ended. */
#define YY_USER_ACTION step(yyextra, yylloc, yytext, yyleng);
static void step(struct lexctx *x, YYLTYPE *l, const char *t, int n)
{
    l->first_line = x->line; l->first_column = x->col;
    for (int i = 0; i < n; i++) {
        if (t[i] == '\n') { x->line++; x->col = 1; } else x->col++;
    }
    l->last_line = x->line; l->last_column = x->col;
}
static ms_loc mkloc(struct lexctx *x, const YYLTYPE *l)
{
    ms_loc loc = { .file = x->p->file, .line = l->first_line, .col = l->first_column };
    return loc;
}
/* Location of the continuation's first real token is not needed: continuation
 * is whitespace to the grammar. */
static int dot_token(const char *s);
%}

%option reentrant bison-bridge bison-locations
%option noyywrap nodefault nounput noinput never-interactive
%option prefix="nl_yy"
%option warn
%option noyyalloc noyyrealloc noyyfree

%x TITLE LINE EXPR QEXPR PLINE CONTROL

WS        [ \t\r]
CONT      \n(({WS}*(\*[^\n]*)?)\n)*{WS}*\+
BADCH     [\x01-\x08\x0b\x0c\x0e-\x1f\x7f]
WORDCH    [^ \t\r\n=(),{}'";\x01-\x08\x0b\x0c\x0e-\x1f\x7f]
NUM       ([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?[a-zA-Z_\x80-\xff]*
IDENT     [a-zA-Z_][a-zA-Z0-9_]*
UNITTAIL  [0-9]+[a-zA-Z0-9_]*

%%
%{
    if (yyextra->first) {
        yyextra->first = 0;
        if (yyextra->p->mode == NL_MODE_TOP) BEGIN(TITLE);
        else if (yyextra->p->mode == NL_MODE_EXPR) { BEGIN(EXPR); return START_EXPR; }
        if (yyextra->p->mode != NL_MODE_TOP) return START_DECK;
    }
%}

<TITLE>[^\n]*\n? {
    int n = yyleng;
    while (n > 0 && (yytext[n - 1] == '\n' || yytext[n - 1] == '\r')) n--;
    yyextra->p->title = ms_strndup(yyextra->p->arena, yytext, (size_t)n);
    BEGIN(INITIAL);
    return START_DECK;
}
<TITLE><<EOF>> { BEGIN(INITIAL); return START_DECK; }

<INITIAL>{WS}+              { }
<INITIAL>\*[^\n]*           { }
 /* gnucap's comment lines (its test decks write them): ngspice rejects them, said once a file */
<INITIAL>"#"[^\n]*  {
    if (!yyextra->hash_told++) {
        ms_loc loc = mkloc(yyextra, yylloc);
        ms_note(yyextra->p->diag, &loc, "a line starting with '#' is a comment, as in gnucap (ngspice 39 rejects it)");
    }
}
<INITIAL>\.[a-zA-Z_]+ {
    int t = dot_token(yytext);
    yylval->s = ms_strdup(yyextra->p->arena, yytext);
    if (!strcasecmp(yytext, ".control")) { yyextra->control = 1; yyextra->control_at = mkloc(yyextra, yylloc); }
    BEGIN((t == DOT_PARAM || t == DOT_FUNC || t == DOT_IF || t == DOT_ELSEIF) ? PLINE : LINE);
    return t;
}
<INITIAL>{WORDCH}+ {
    yylval->s = ms_strdup(yyextra->p->arena, yytext);
    BEGIN(LINE);
    return WORD;
}
<INITIAL,LINE,EXPR,QEXPR,PLINE>{CONT} { }
<INITIAL,LINE,EXPR,QEXPR,PLINE>\n {
    if (yyextra->control == 1) { yyextra->control = 2; BEGIN(CONTROL); } else BEGIN(INITIAL);
    return EOL;
}
<CONTROL>{WS}*\.[eE][nN][dD][cC]([ \t\r][^\n]*)?\n? { yyextra->control = 0; BEGIN(INITIAL); }
<CONTROL>[^\n]*\n?  { }
<CONTROL><<EOF>> {
    ms_error(yyextra->p->diag, &yyextra->control_at, "'.control' block without '.endc'");
    yyterminate();
}
<INITIAL,LINE,EXPR,QEXPR,PLINE>{WS}+ { }
<INITIAL,LINE,PLINE>;[^\n]*  { }
 /* ngspice's end-of-line comment: a '$' after white space (within a word it is a name's character) */
<LINE,PLINE>{WS}+"$"[^\n]*  { }
<INITIAL,LINE,EXPR,QEXPR,PLINE>\0|{BADCH} {
    ms_loc loc = mkloc(yyextra, yylloc);
    ms_error(yyextra->p->diag, &loc, "invalid character 0x%02x", (unsigned char)yytext[0]);
}

<LINE>{WORDCH}+  { yylval->s = ms_strdup(yyextra->p->arena, yytext); return WORD; }
<LINE>\"[^"\n]*\" { yylval->s = ms_strndup(yyextra->p->arena, yytext + 1, (size_t)yyleng - 2); return STRING; }
<LINE>\"[^"\n]*  {
    ms_loc loc = mkloc(yyextra, yylloc);
    ms_error(yyextra->p->diag, &loc, "missing closing '\"'");
    yylval->s = ms_strdup(yyextra->p->arena, yytext + 1);
    return STRING;
}
<LINE>"{"        { BEGIN(EXPR); return '{'; }
<LINE>"'"        { BEGIN(QEXPR); return QUOTE; }
<LINE>[=(),}]    { return yytext[0]; }

<EXPR>"}"        { BEGIN(LINE); return '}'; }
<QEXPR>"'"       { BEGIN(LINE); return QUOTE; }
<PLINE>"'"       { return QUOTE; }
<PLINE>[{}=]     { return yytext[0]; }
<EXPR,QEXPR,PLINE>{NUM}{UNITTAIL}? {
    const char *trap;
    ms_loc loc = mkloc(yyextra, yylloc);
    double v;
    int r = ms_parse_number_range(yytext, &v, &trap);
    yylval->num.v = v;
    yylval->num.text = NULL;
    if (r == 0) {
        /* digits after the letters: "132cm2" (a unit, which SPICE does not read), "1k5" */
        if (ms_si_text(yyextra->p->diag, &loc, NULL, yytext, NULL) >= 0)
            ms_error(yyextra->p->diag, &loc, "malformed number '%s'", yytext);
        yylval->num.v = 0;
    } else if (r < 0) {
        ms_error(yyextra->p->diag, &loc, "number '%s' is out of range", yytext);
        yylval->num.v = 0;
    } else if (trap && !(YY_START == PLINE && strstr(trap, "centi")))   /* .param: its own unit check says more */
        ms_warning(yyextra->p->diag, &loc, "'%s': %s", yytext, trap);
    if (r > 0) yylval->num.text = ms_strdup(yyextra->p->arena, yytext);
    return NUMBER;
}
<EXPR,QEXPR,PLINE>{IDENT} { yylval->s = ms_strdup(yyextra->p->arena, yytext); return IDENT; }
<EXPR,QEXPR,PLINE>"**"|"^" { return POW; }
<EXPR,QEXPR,PLINE>"<="    { return LE; }
<EXPR,QEXPR,PLINE>">="    { return GE; }
<EXPR,QEXPR,PLINE>"=="    { return EQ; }
<EXPR,QEXPR,PLINE>"!="    { return NE; }
<EXPR,QEXPR,PLINE>"&&"    { return AND; }
<EXPR,QEXPR,PLINE>"||"    { return OR; }
<EXPR,QEXPR,PLINE>[-+*/()<>!?:,] { return yytext[0]; }
<INITIAL,LINE,EXPR,QEXPR,PLINE>. {
    ms_loc loc = mkloc(yyextra, yylloc);
    ms_error(yyextra->p->diag, &loc, "unexpected character '%c'", yytext[0]);
}

<INITIAL,LINE,EXPR,QEXPR,PLINE><<EOF>> {
    /* A last line without its newline still ends the card. */
    if (YY_START != INITIAL) {
        yylloc->first_line = yylloc->last_line = yyextra->line;
        yylloc->first_column = yylloc->last_column = yyextra->col;
        BEGIN(INITIAL);
        return EOL;
    }
    yyterminate();
}
%%

static const struct { const char *name; int tok; } dots[] = {
    {".param", DOT_PARAM}, {".params", DOT_PARAM}, {".parameter", DOT_PARAM}, {".func", DOT_FUNC}, {".subckt", DOT_SUBCKT}, {".ends", DOT_ENDS},
    {".include", DOT_INCLUDE}, {".inc", DOT_INCLUDE}, {".lib", DOT_LIB}, {".endl", DOT_ENDL},
    {".end", DOT_END}, {".if", DOT_IF}, {".elseif", DOT_ELSEIF}, {".else", DOT_ELSE}, {".endif", DOT_ENDIF},
};

static int dot_token(const char *s)
{
    for (size_t i = 0; i < sizeof dots / sizeof dots[0]; i++)
        if (!strcasecmp(s, dots[i].name)) return dots[i].tok;
    return DOT_OTHER;
}

int nl_lex_run(nl_parse *p, const char *buf, size_t len);
int nl_yyparse(yyscan_t scanner, nl_parse *p);

/* The scanner's buffers, checked like every allocation (flex's own would
 * print "out of dynamic memory" and exit with status 2). */
void *nl_yyalloc(size_t n, yyscan_t sc) { (void)sc; return ms_xmalloc(n); }
void *nl_yyrealloc(void *q, size_t n, yyscan_t sc) { (void)sc; return ms_xrealloc(q, n); }
void nl_yyfree(void *q, yyscan_t sc) { (void)sc; ms_free(q); }

int nl_lex_run(nl_parse *p, const char *buf, size_t len)
{
    yyscan_t sc;
    struct lexctx x = { p, p->line0 > 0 ? p->line0 : 1, p->col0 > 0 ? p->col0 : 1, 1 };
    if (nl_yylex_init_extra(&x, &sc)) return -1;
    YY_BUFFER_STATE b = nl_yy_scan_bytes(buf, (int)len, sc);
    int r = nl_yyparse(sc, p);
    nl_yy_delete_buffer(b, sc);
    nl_yylex_destroy(sc);
    return r;
}
