/* The one reader of the project's files by name (lookup.h). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc.h"
#include "err.h"
#include "lookup.h"
#include "textin.h"

/* One file, read whole: its `#` lines and its cells, as text. */
enum { FILES_MAX = 512 };
static struct lookup_file *files[FILES_MAX];
static int nfiles;
char lookup_where[LOOKUP_TEXT_MAX + 32];
#define where lookup_where
#define TEXT_MAX LOOKUP_TEXT_MAX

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

struct lookup_file *lookup_file(const char *path)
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
    struct lookup_file *f = files[nfiles++] = xrealloc(NULL, sizeof *f);
    *f = (struct lookup_file){.path = xstrdup(path)};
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

int lookup_column(const struct lookup_file *f, const char *name)
{
    for (int c = 0; c < f->ncol; c++)
        if (strcmp(f->names[c], name) == 0)
            return c;
    die_input("%s%s has no column '%s'", where, f->path, name);
}

/* The text after "PREFIX NAME = " (or "NAME: ") in a `#` line, up to the
 * parenthesis that says where a parameter was set or, for a result, a
 * blank. */
static const char *header_value(const struct lookup_file *f, const char *prefix,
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
        if (strncmp(h, name, n) != 0)
            continue; /* (only now is h at least n long) */
        int colon = !*prefix && strncmp(h + n, ": ", 2) == 0;
        if (strncmp(h + n, " = ", 3) != 0 && !colon)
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

static long row_of(const struct lookup_file *f, const char *row)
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
            col[n] = lookup_column(f, s);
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

const char *lookup(const char *path, const char *key, const char *row)
{
    const struct lookup_file *f = lookup_file(path);
    if ((key[0] == '#' || key[0] == '@') && row)
        die_input("%s%s: '%s' is a header line, and takes no row", where, path, key);
    if (key[0] == '#')
        return finite_or_text(path, key, header_value(f, "result ", key + 1));
    if (key[0] == '@')
        return finite_or_text(path, key, header_value(f, "", key + 1));
    return finite_or_text(path, key, f->rows[row_of(f, row)][lookup_column(f, key)]);
}

double lookup_number(const char *path, const char *key, const char *row)
{
    const char *v = lookup(path, key, row);
    char *end;
    double x = strtod(v, &end);
    if (!*v || *end)
        die_input("%s%s: %s is '%s', not a number", where, path, key, v);
    return x;
}

static double *numbers(const char *path, const char *column, long *n, int gaps)
{
    const struct lookup_file *f = lookup_file(path);
    int c = lookup_column(f, column);
    if (f->nrow == 0)
        die_input("%s%s has no rows", where, f->path);
    double *x = xmalloc(f->nrow * sizeof *x);
    for (long r = 0; r < f->nrow; r++) {
        char *end;
        x[r] = strtod(f->rows[r][c], &end);
        if (!*f->rows[r][c] || *end || !(isfinite(x[r]) || (gaps && isnan(x[r]))))
            die_input("%s%s: row %ld of '%s' is '%s', not a finite number", where,
                      f->path, r + 1, column, f->rows[r][c]);
    }
    *n = f->nrow;
    return x;
}

double *lookup_numbers(const char *path, const char *column, long *n)
{
    return numbers(path, column, n, 0);
}

double *lookup_numbers_gaps(const char *path, const char *column, long *n)
{
    return numbers(path, column, n, 1);
}
