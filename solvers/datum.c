/* datum: a value of one of the project's files, or a text template filled
 * with such values.  The one reader of the data files for make, the
 * report scripts and the tests, so that no number in the report is typed
 * by hand.
 *
 *   datum FILE KEY [ROW]     prints one value, exactly as the file has it
 *   datum -t TEMPLATE [NAME=VALUE...]
 *                            prints TEMPLATE with each {{ ... }} filled,
 *                            {NAME} in a placeholder standing for VALUE
 *
 * FILE is a data file (out.h's: `#` lines, a line of column names, rows)
 * or a tab-separated table (*.tsv: a line of column names, rows).  KEY is
 *   #NAME    the file's "# result NAME = VALUE" line,
 *   @NAME    its parameter line "# NAME = VALUE  (where it was set)", or
 *            "# NAME: VALUE (a note)" (e.g. @parameter file),
 *   COLUMN   the cell of COLUMN in ROW: a number from 1, `last`, or
 *            NAME=VALUE[&NAME=VALUE...], the first row whose columns
 *            hold those values.
 *
 * A placeholder is a lookup, and nothing else: {{ FILE:KEY }} or
 * {{ FILE:COLUMN:ROW }} prints the value exactly as the file has it
 * (FILE a relative or absolute path), {{ LOOKUP | %.3g }} in a format of
 * one double, and {{ interval(LOOKUP, LOOKUP) }} the two values with one
 * digit more than it takes to tell them apart.  A template computes and
 * chooses nothing: what the report states is decided by the programs that
 * write the facts it looks up (bin/report-facts, bin/continuum-facts,
 * bin/atlas-facts), where the tests reach it.  A missing file, key or
 * row, and anything else in a placeholder, fails with the template's file
 * and line, so that a page with a hole is never written.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/err.h"
#include "core/lookup.h"
#include "core/textin.h"
#include "core/version.h"

#define where lookup_where
#define TEXT_MAX LOOKUP_TEXT_MAX

static const char usage[] =
    "usage: datum FILE KEY [ROW]\n"
    "       datum -t TEMPLATE [NAME=VALUE...]\n"
    "Prints one value of a data file or a *.tsv table (KEY: #NAME for a\n"
    "result line, @NAME for a parameter line, or a column with ROW: a number\n"
    "from 1, `last`, or NAME=VALUE[&NAME=VALUE...]; ROW - is no row), or fills the {{ ... }} placeholders of\n"
    "TEMPLATE with such values, {NAME} in a placeholder standing for VALUE\n"
    "(solvers/datum.c says how).\n";

/* ---- templates ---- */

struct value {
    int numeric;
    double x;
    char text[TEXT_MAX];
};

static const char *pos; /* the placeholder being read */

static char *token(void)
{
    static char tok[TEXT_MAX];
    pos += strspn(pos, " \t");
    size_t n;
    if (isalpha((unsigned char)*pos) || *pos == '_' ||
        (*pos == '/' && pos[1] && !isspace((unsigned char)pos[1])))
        n = strcspn(pos, " \t(),"); /* a name, or a reference */
    else if (isdigit((unsigned char)*pos) || *pos == '.') {
        char *end;
        strtod(pos, &end);
        n = end > pos ? (size_t)(end - pos) : 1;
    }
    else
        n = *pos != '\0';
    if (n >= sizeof tok)
        die_input("%sa token longer than %d characters", where, TEXT_MAX - 1);
    memcpy(tok, pos, n);
    tok[n] = '\0';
    return tok;
}

static char *next(void)
{
    char *t = token();
    pos += strlen(t);
    return t;
}

static int accept(const char *t)
{
    if (strcmp(token(), t) != 0)
        return 0;
    next();
    return 1;
}

static void expect(const char *t)
{
    if (!accept(t))
        die_input("%sexpected '%s' before '%s'", where, t, pos);
}

static double numeric(struct value v)
{
    if (!v.numeric)
        die_input("%s'%s' is not a number", where, v.text);
    return v.x;
}

static struct value text(const char *s)
{
    struct value v = {0};
    snprintf(v.text, sizeof v.text, "%s", s);
    char *end;
    v.x = strtod(s, &end);
    v.numeric = *s && !*end && isfinite(v.x);
    return v;
}

/* FILE:KEY or FILE:COLUMN:ROW (it holds a ':'), split in place. */
static const char *reference(char *ref, const char **key, const char **row)
{
    char *colon = strchr(ref, ':');
    *colon = '\0';
    *key = colon + 1;
    char *second = strchr(colon + 1, ':');
    *row = NULL;
    if (second) {
        *second = '\0';
        *row = second + 1;
    }
    return ref;
}

static struct value interval(double lo, double hi)
{
    char a[64], b[64];
    int d = 3;
    for (;; d++) {
        snprintf(a, sizeof a, "%#.*g", d, lo);
        snprintf(b, sizeof b, "%#.*g", d, hi);
        if (strcmp(a, b) != 0 || d == 17)
            break;
    }
    if (d < 17) { /* one digit more: the width shows, not only the ends */
        d++;
        snprintf(a, sizeof a, "%#.*g", d, lo);
        snprintf(b, sizeof b, "%#.*g", d, hi);
    }
    struct value v = {0};
    snprintf(v.text, sizeof v.text, "[%s, %s]", a, b);
    return v;
}

/* The value of a lookup, FILE:KEY or FILE:COLUMN:ROW: the placeholder's
 * only kind of value. */
static struct value lookup_value(char *t)
{
    if (!strchr(t, ':') || !(isalpha((unsigned char)t[0]) || t[0] == '_' || t[0] == '/'))
        die_input("%s'%s' is not a lookup FILE:KEY[:ROW]: a template computes and chooses nothing", where,
                  *t ? t : "the end");
    const char *key, *row;
    const char *path = reference(t, &key, &row);
    return text(lookup(path, key, row));
}

/* Whether the n characters of fmt are one printf conversion of a double
 * and nothing else: %, flags from "-+ #0", a width and a precision of at
 * most two digits each, and e, E, f, g or G.  (No length modifier, no *,
 * no other conversion: the format's whole text is checked, not its last
 * letter.) */
static int is_format(const char *fmt, size_t n)
{
    size_t i = 1;
    if (n < 2 || fmt[0] != '%')
        return 0;
    while (i < n && strchr("-+ #0", fmt[i]))
        i++;
    for (int d = 0; i < n && isdigit((unsigned char)fmt[i]); d++, i++)
        if (d == 2)
            return 0;
    if (i < n && fmt[i] == '.') {
        i++;
        for (int d = 0; i < n && isdigit((unsigned char)fmt[i]); d++, i++)
            if (d == 2)
                return 0;
    }
    return i == n - 1 && strchr("eEfgG", fmt[i]) != NULL;
}

/* The text of one placeholder's body: LOOKUP [| FORMAT], or
 * interval(LOOKUP, LOOKUP). */
static void fill(const char *body, FILE *out)
{
    pos = body;
    char *t = next();
    struct value v;
    if (strcmp(t, "interval") == 0 && token()[0] == '(') {
        expect("(");
        double lo = numeric(lookup_value(next()));
        expect(",");
        double hi = numeric(lookup_value(next()));
        expect(")");
        v = interval(lo, hi);
    } else
        v = lookup_value(t);
    pos += strspn(pos, " \t");
    if (*pos == '|') {
        const char *fmt = pos + 1 + strspn(pos + 1, " \t");
        size_t n = strcspn(fmt, " \t");
        if (!is_format(fmt, n) || fmt[n + strspn(fmt + n, " \t")])
            die_input("%s'%s' is not a format %%[flags][width][.N]e, f or g", where, fmt);
        char spec[32];
        snprintf(spec, sizeof spec, "%.*s", (int)n, fmt);
        fprintf(out, spec, numeric(v));
        return;
    }
    if (*pos)
        die_input("%sunexpected '%s': a placeholder is a lookup, with a format at most", where, pos);
    fputs(v.text, out);
}

/* The template's parameters, NAME=VALUE: {NAME} in a placeholder is VALUE
 * (a template shared by the figures of several cases names its block so). */
static char **param;
static int nparam;

/* body with each {NAME} replaced, in a buffer of its own (free it). */
static char *expand(const char *body)
{
    size_t cap = strlen(body) + 1;
    for (int i = 0; i < nparam; i++)
        cap += strlen(body) / 2 * strlen(param[i]); /* at most one {X} in two characters */
    char *out = xmalloc(cap);
    size_t n = 0;
    for (const char *c = body; *c;) {
        const char *text = c;
        size_t len = 1;
        if (*c == '{') {
            const char *end = strchr(c, '}');
            if (!end)
                die_input("%sa '{' without its '}'", where);
            int i = 0;
            while (i < nparam && !(strncmp(param[i], c + 1, end - c - 1) == 0 &&
                                   param[i][end - c - 1] == '='))
                i++;
            if (i == nparam)
                die_input("%s'%.*s' is not a parameter of the template", where, (int)(end - c + 1), c);
            text = param[i] + (end - c), len = strlen(text);
            c = end + 1;
        } else
            c++;
        memcpy(out + n, text, len);
        n += len;
    }
    out[n] = '\0';
    return out;
}

static void fill_template(const char *path)
{
    const char *why = strcmp(path, "-") == 0 ? NULL : input_refusal(path);
    if (why)
        die_input("%s: %s", path, why);
    FILE *in = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    if (!in)
        die_input("cannot open %s", path);
    char *line = NULL;
    size_t cap = 0;
    long lineno = 0;
    ssize_t got;
    while ((got = getline(&line, &cap, in)) > 0) {
        lineno++;
        snprintf(where, sizeof where, "%.*s:%ld: ", TEXT_MAX, path, lineno);
        if (memchr(line, '\0', (size_t)got))
            die_input("%sbinary data (a NUL byte)", where);
        for (char *c = line, *open; *c; c = strstr(open, "}}") + 2) {
            open = strstr(c, "{{");
            if (!open) {
                fputs(c, stdout);
                break;
            }
            char *close = strstr(open, "}}");
            if (!close)
                die_input("%sa '{{' without its '}}'", where);
            fwrite(c, 1, open - c, stdout);
            *close = '\0';
            char *body = expand(open + 2);
            fill(body, stdout);
            free(body);
            *close = '}';
        }
    }
    free(line);
    if (in != stdin)
        fclose(in);
}

int main(int argc, char **argv)
{
    err_set_program("datum");
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {
        fputs(usage, stdout);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("datum %s\n", project_version());
        return 0;
    }
    if (argc >= 3 && strcmp(argv[1], "-t") == 0) {
        param = argv + 3, nparam = argc - 3;
        for (int i = 0; i < nparam; i++)
            if (!strchr(param[i], '=') || param[i][0] == '=' || strcspn(param[i], "{}") < strlen(param[i]))
                die_input("datum: '%s' is not NAME=VALUE", param[i]);
        fill_template(argv[2]);
    }
    else if (argc == 3 || argc == 4)
        puts(lookup(argv[1], argv[2],
                    argc == 4 && strcmp(argv[3], "-") != 0 ? argv[3] : NULL));
    else {
        fputs(usage, stderr);
        return EXIT_INPUT;
    }
    if (fflush(stdout) != 0 || ferror(stdout))
        die_runtime("cannot write the standard output");
    return 0;
}
