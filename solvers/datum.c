/* datum: a value of one of the project's files, or a text template filled
 * with such values.  The one reader of the data files for make, the
 * report scripts and the tests, so that no number in the report is typed
 * by hand.
 *
 *   datum FILE KEY [ROW]     prints one value, exactly as the file has it
 *   datum -t TEMPLATE        prints TEMPLATE with each {{ ... }} filled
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
 * A placeholder holds an expression, an optional format and an optional
 * choice of words:  {{ EXPR }},  {{ EXPR | %.3g }},  {{ EXPR ? yes : no }}.
 * EXPR is built from references FILE:KEY or FILE:COLUMN:ROW (a reference
 * alone prints its text unchanged; FILE a relative or absolute path),
 * numbers, + - * / (with spaces around them), comparisons < <= > >= (1 or 0), parentheses and the functions
 * abs, min, max, interval(LO, HI) (the two printed with one digit more
 * than it takes to tell them apart), and over a whole column colmin(FILE:COL),
 * colmax(FILE:COL), argmax(FILE:COL, FILE:XCOL), the XCOL of the row
 * where COL is greatest, and maxdiff(FILE:A, FILE:B), the greatest |A - B|
 * of a row.  A missing file, key or row fails with the
 * template's file and line, so that a page with a hole is never written.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/err.h"
#include "core/textin.h"
#include "core/version.h"

static const char usage[] =
    "usage: datum FILE KEY [ROW]\n"
    "       datum -t TEMPLATE\n"
    "Prints one value of a data file or a *.tsv table (KEY: #NAME for a\n"
    "result line, @NAME for a parameter line, or a column with ROW: a number\n"
    "from 1, `last`, or NAME=VALUE[&NAME=VALUE...]; ROW - is no row), or fills the {{ ... }} placeholders of\n"
    "TEMPLATE with such values (solvers/datum.c says how).\n";

/* One file, read whole: its `#` lines and its cells, as text. */
struct file {
    char *path;
    int nheader, ncol;
    char **header, **names;
    long nrow;
    char ***rows;
};

enum { FILES_MAX = 512, TEXT_MAX = 256 };
static struct file *files[FILES_MAX];
static int nfiles;
/* Where a lookup was asked for, for its error message. */
static char where[TEXT_MAX + 32];

static char **split(char *line, int tabs, int *n)
{
    char **cell = NULL;
    *n = 0;
    if (tabs) {
        for (char *c = line;; c++) {
            char *end = strchr(c, '\t');
            cell = xrealloc(cell, (*n + 1) * sizeof *cell);
            cell[(*n)++] = c;
            if (!end)
                break;
            *end = '\0';
            c = end;
        }
    } else {
        for (char *c = strtok(line, " \t"); c; c = strtok(NULL, " \t")) {
            cell = xrealloc(cell, (*n + 1) * sizeof *cell);
            cell[(*n)++] = c;
        }
    }
    return cell;
}

static struct file *file_read(const char *path)
{
    for (int i = 0; i < nfiles; i++)
        if (strcmp(files[i]->path, path) == 0)
            return files[i];
    if (nfiles == FILES_MAX)
        die_input("%smore than %d files", where, FILES_MAX);
    const char *why = input_refusal(path);
    if (why)
        die_input("%s%s: %s", where, path, why);
    FILE *in = fopen(path, "r");
    if (!in)
        die_input("%scannot open %s", where, path);
    /* Registered at once, and each row kept before it is checked, so that
     * an error part way (die_input exits) leaves nothing unreachable for
     * the sanitizers' leak check to report. */
    struct file *f = files[nfiles++] = xrealloc(NULL, sizeof *f);
    *f = (struct file){.path = xstrdup(path)};
    size_t len = strlen(path);
    int tabs = len > 4 && strcmp(path + len - 4, ".tsv") == 0;
    static char *line;
    static size_t cap;
    ssize_t got;
    long lineno = 0;
    while ((got = getline(&line, &cap, in)) > 0) {
        lineno++;
        if (memchr(line, '\0', (size_t)got))
            die_input("%s%s:%ld: binary data (a NUL byte)", where, path, lineno);
        while (got > 0 && (line[got - 1] == '\n' || line[got - 1] == '\r'))
            line[--got] = '\0';
        if (got == 0 && f->names)
            continue; /* a blank line between blocks (a sweep's) is no row */
        char *copy = xstrdup(lineno == 1 ? skip_bom(line) : line);
        if (copy[0] == '#') { /* results may follow the rows */
            f->header = xrealloc(f->header, (f->nheader + 1) * sizeof *f->header);
            f->header[f->nheader++] = copy;
        } else if (!f->names) {
            f->names = split(copy, tabs, &f->ncol);
        } else {
            int n;
            char **cell = split(copy, tabs, &n);
            int given = n;
            cell = xrealloc(cell, (f->ncol > n ? f->ncol : n) * sizeof *cell);
            while (n < f->ncol)
                cell[n++] = "";
            f->rows = xrealloc(f->rows, (f->nrow + 1) * sizeof *f->rows);
            f->rows[f->nrow++] = cell;
            /* A table's empty last fields are empty cells; a data file's
             * row is whole or it is not a row. */
            if (given != f->ncol && !(tabs && given < f->ncol))
                die_input("%s%s:%ld: %d cells where the columns are %d", where, path,
                          lineno, given, f->ncol);
        }
    }
    fclose(in);
    return f;
}

static int column_of(const struct file *f, const char *name)
{
    for (int c = 0; c < f->ncol; c++)
        if (strcmp(f->names[c], name) == 0)
            return c;
    die_input("%s%s has no column '%s'", where, f->path, name);
}

/* The text after "PREFIX NAME = " (or "NAME: ") in a `#` line, up to the
 * parenthesis that says where a parameter was set or, for a result, a
 * blank. */
static const char *header_value(const struct file *f, const char *prefix,
                                const char *name)
{
    static char value[TEXT_MAX];
    int found = 0;
    for (int i = 0; i < f->nheader; i++) {
        const char *h = f->header[i] + 1, *v;
        h += strspn(h, " ");
        if (*prefix) {
            if (strncmp(h, prefix, strlen(prefix)) != 0)
                continue;
            h += strlen(prefix);
        }
        size_t n = strlen(name);
        int colon = !*prefix && strncmp(h + n, ": ", 2) == 0;
        if (strncmp(h, name, n) != 0 || (strncmp(h + n, " = ", 3) != 0 && !colon))
            continue;
        v = h + n + (colon ? 2 : 3);
        const char *end = strstr(v, *prefix ? " " : colon ? " (" : "  (");
        n = end ? (size_t)(end - v) : strlen(v);
        if (n >= sizeof value)
            die_input("%s%s: the value of '%s' is too long", where, f->path, name);
        if (found++)
            die_input("%s%s: %s '%s' is given twice", where, f->path,
                      *prefix ? "result" : "parameter line", name);
        memcpy(value, v, n);
        value[n] = '\0';
    }
    if (!found)
        die_input("%s%s has no %s '%s'", where, f->path,
                  *prefix ? "result" : "parameter line", name);
    return value;
}

static long row_of(const struct file *f, const char *row)
{
    if (!row)
        die_input("%sa column of %s needs a row", where, f->path);
    if (f->nrow == 0)
        die_input("%s%s has no rows", where, f->path);
    if (strcmp(row, "last") == 0)
        return f->nrow - 1;
    if (strchr(row, '=')) {
        char sel[TEXT_MAX];
        if (strlen(row) >= sizeof sel)
            die_input("%sa row selector longer than %d characters", where, TEXT_MAX - 1);
        int col[16], n = 0;
        const char *want[16];
        strcpy(sel, row);
        for (char *s = strtok(sel, "&"); s; s = strtok(NULL, "&")) {
            char *eq = strchr(s, '=');
            if (!eq || n == 16)
                die_input("%s%s: '%s' is not NAME=VALUE[&NAME=VALUE...]", where, f->path, row);
            *eq = '\0';
            col[n] = column_of(f, s);
            want[n++] = eq + 1;
        }
        for (long r = 0; r < f->nrow; r++) {
            int i = 0;
            while (i < n && strcmp(f->rows[r][col[i]], want[i]) == 0)
                i++;
            if (i == n)
                return r;
        }
        die_input("%s%s has no row with %s", where, f->path, row);
    }
    char *end;
    long r = strtol(row, &end, 10);
    if (*end || end == row || r < 1 || r > f->nrow)
        die_input("%s%s: row '%s' is not a number from 1 to %ld or `last`",
                  where, f->path, row, f->nrow);
    return r - 1;
}

/* A value is printed exactly as the file has it; one that reads as a
 * number but is not finite (inf, nan) is refused, never printed. */
static const char *finite_or_text(const char *path, const char *key, const char *v)
{
    char *end;
    double x = strtod(v, &end);
    if (*v && !*end && !isfinite(x))
        die_input("%s%s: %s is '%s', not a finite number", where, path, key, v);
    return v;
}

static const char *lookup(const char *path, const char *key, const char *row)
{
    const struct file *f = file_read(path);
    if ((key[0] == '#' || key[0] == '@') && row)
        die_input("%s%s: '%s' is a header line, and takes no row", where, path, key);
    if (key[0] == '#')
        return finite_or_text(path, key, header_value(f, "result ", key + 1));
    if (key[0] == '@')
        return finite_or_text(path, key, header_value(f, "", key + 1));
    return finite_or_text(path, key, f->rows[row_of(f, row)][column_of(f, key)]);
}

/* ---- templates ---- */

struct value {
    int numeric;
    double x;
    char text[TEXT_MAX];
};

static const char *pos; /* the expression being read */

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
    else if (strchr("<>=!", *pos) && pos[0] && pos[1] == '=')
        n = 2;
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

/* Every result of arithmetic: a finite number, or an error (1 / 0 is not
 * printed as inf, nor 0 / 0 as nan, nor chosen by a test on one). */
static struct value number(double x)
{
    if (!isfinite(x))
        die_input("%sthe expression's value is not a finite number (%g)", where, x);
    struct value v = {.numeric = 1, .x = x};
    snprintf(v.text, sizeof v.text, "%.17g", x);
    return v;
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

/* FILE:KEY or FILE:COLUMN:ROW, split in place. */
static const char *reference(char *ref, const char **key, const char **row)
{
    char *colon = strchr(ref, ':');
    if (!colon)
        die_input("%s'%s' is neither a function nor FILE:KEY", where, ref);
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

/* A whole column of FILE:COL, as numbers. */
static double *column(const char *ref, long *n, const struct file **of)
{
    char copy[TEXT_MAX];
    snprintf(copy, sizeof copy, "%s", ref);
    const char *key, *row;
    const char *path = reference(copy, &key, &row);
    const struct file *f = file_read(path);
    int c = column_of(f, key);
    double *x = xrealloc(NULL, f->nrow * sizeof *x);
    for (long r = 0; r < f->nrow; r++)
        x[r] = numeric(text(f->rows[r][c]));
    *n = f->nrow;
    if (of)
        *of = f;
    if (*n == 0)
        die_input("%s%s has no rows", where, f->path);
    return x;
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

static struct value expression(void);

static struct value function(const char *name)
{
    expect("(");
    if (strcmp(name, "maxdiff") == 0) {
        long n, nb;
        double *a = column(next(), &n, NULL), worst = 0;
        expect(",");
        double *b = column(next(), &nb, NULL);
        if (nb != n)
            die_input("%smaxdiff: the columns have %ld and %ld rows", where, n, nb);
        for (long r = 0; r < n; r++)
            worst = fmax(worst, fabs(a[r] - b[r]));
        free(a);
        free(b);
        expect(")");
        return number(worst);
    }
    if (strcmp(name, "colmin") == 0 || strcmp(name, "colmax") == 0 ||
        strcmp(name, "argmax") == 0) {
        long n, nx;
        double *y = column(next(), &n, NULL), best = y[0];
        long at = 0;
        int least = strcmp(name, "colmin") == 0;
        for (long r = 1; r < n; r++)
            if (least ? y[r] < best : y[r] > best)
                best = y[at = r];
        free(y);
        if (name[0] == 'a') {
            expect(",");
            double *x = column(next(), &nx, NULL);
            if (nx != n)
                die_input("%sargmax: the columns have %ld and %ld rows", where, n, nx);
            best = x[at];
            free(x);
        }
        expect(")");
        return number(best);
    }
    struct value arg[8];
    int n = 0;
    do {
        if (n == 8)
            die_input("%s%s: more than 8 arguments", where, name);
        arg[n++] = expression();
    } while (accept(","));
    expect(")");
    if (strcmp(name, "abs") == 0 && n == 1)
        return number(fabs(numeric(arg[0])));
    if (strcmp(name, "interval") == 0 && n == 2)
        return interval(numeric(arg[0]), numeric(arg[1]));
    if (strcmp(name, "min") == 0 || strcmp(name, "max") == 0) {
        double r = numeric(arg[0]);
        for (int i = 1; i < n; i++)
            r = (name[1] == 'i') == (numeric(arg[i]) < r) ? numeric(arg[i]) : r;
        return number(r);
    }
    die_input("%sno function %s of %d arguments", where, name, n);
}

/* Nesting (parentheses, signs, arguments) deeper than this is refused
 * rather than overflowing the stack. */
enum { DEPTH_MAX = 64 };
static int depth;

static struct value primary_at(void);

static struct value primary(void)
{
    if (++depth > DEPTH_MAX)
        die_input("%san expression nested deeper than %d", where, DEPTH_MAX);
    struct value v = primary_at();
    depth--;
    return v;
}

static struct value primary_at(void)
{
    char *t = next();
    if (strcmp(t, "(") == 0) {
        struct value v = expression();
        expect(")");
        return v;
    }
    if (strcmp(t, "-") == 0)
        return number(-numeric(primary()));
    if (isdigit((unsigned char)t[0]) || t[0] == '.') {
        struct value v = text(t);
        if (!v.numeric)
            die_input("%s'%s' is not a number", where, t);
        return v;
    }
    if (!isalpha((unsigned char)t[0]) && t[0] != '_' && !(t[0] == '/' && t[1]))
        die_input("%sexpected a value, not '%s'", where, *t ? t : "the end");
    if (*pos == '(') {
        char name[32];
        snprintf(name, sizeof name, "%s", t);
        return function(name);
    }
    const char *key, *row;
    const char *path = reference(t, &key, &row);
    return text(lookup(path, key, row));
}

static struct value product(void)
{
    struct value v = primary();
    for (;;) {
        if (accept("*"))
            v = number(numeric(v) * numeric(primary()));
        else if (accept("/"))
            v = number(numeric(v) / numeric(primary()));
        else
            return v;
    }
}

static struct value sum(void)
{
    struct value v = product();
    for (;;) {
        if (accept("+"))
            v = number(numeric(v) + numeric(product()));
        else if (accept("-"))
            v = number(numeric(v) - numeric(product()));
        else
            return v;
    }
}

static struct value expression(void)
{
    struct value v = sum();
    static const char *const op[] = {"<=", ">=", "<", ">"};
    for (int i = 0; i < 4; i++)
        if (accept(op[i])) {
            double a = numeric(v), b = numeric(sum());
            int r = i == 0 ? a <= b : i == 1 ? a >= b : i == 2 ? a < b : a > b;
            return number(r);
        }
    return v;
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

/* The text of one placeholder's body: EXPR [| FORMAT] [? TRUE : FALSE]. */
static void fill(const char *body, FILE *out)
{
    pos = body;
    struct value v = expression();
    pos += strspn(pos, " \t");
    if (*pos == '?') {
        const char *colon = strchr(pos, ':');
        if (!colon)
            die_input("%sa choice '?' without its ':'", where);
        const char *a = pos + 1, *b = colon + 1;
        size_t na = colon - a, nb = strlen(b);
        if (numeric(v) == 0)
            a = b, na = nb;
        while (na && isspace((unsigned char)*a))
            a++, na--;
        while (na && isspace((unsigned char)a[na - 1]))
            na--;
        fprintf(out, "%.*s", (int)na, a);
        return;
    }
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
        die_input("%sunexpected '%s'", where, pos);
    fputs(v.text, out);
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
            fill(open + 2, stdout);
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
    if (argc == 3 && strcmp(argv[1], "-t") == 0)
        fill_template(argv[2]);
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
