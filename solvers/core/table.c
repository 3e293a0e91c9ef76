#include "table.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc.h"
#include "err.h"
#include "inputs.h"
#include "textin.h"

static char *next_token(char **cursor)
{
    char *s = *cursor;
    while (*s && isspace((unsigned char)*s))
        s++;
    if (!*s)
        return NULL;
    char *start = s;
    while (*s && !isspace((unsigned char)*s))
        s++;
    if (*s)
        *s++ = '\0';
    *cursor = s;
    return start;
}

/* "# result NAME = VALUE" (out.h), kept for table_result; other comment
 * lines, and results past TABLE_RESULTS, are passed over. */
static void keep_result(struct table *t, char *cursor)
{
    char *word = next_token(&cursor), *name = next_token(&cursor);
    char *eq = next_token(&cursor), *value = next_token(&cursor), *end;
    if (!word || strcmp(word, "result") || !name || !eq || strcmp(eq, "=") ||
        !value || t->nresult == TABLE_RESULTS ||
        strlen(name) >= sizeof t->result_name[0])
        return;
    double v = strtod(value, &end);
    if (*end || !isfinite(v))
        return;
    strcpy(t->result_name[t->nresult], name);
    t->result[t->nresult++] = v;
}

int table_result(const struct table *t, const char *name, double *value)
{
    for (int i = 0; i < t->nresult; i++)
        if (strcmp(t->result_name[i], name) == 0) {
            *value = t->result[i];
            return 1;
        }
    return 0;
}

/* A read that an error abandoned (only the fuzz targets survive one, by
 * err_recover_at) is released when the next one begins. */
static struct table *building;
static FILE *reading;
static char *line;
static size_t cap;

struct table *table_read(const char *path)
{
    if (reading)
        fclose(reading);
    table_free(building);
    const char *why = input_refusal(path);
    if (why)
        die_input("%s: %s", path, why);
    FILE *fp = reading = fopen(path, "r");
    if (!fp)
        die_input("%s: cannot open: %s", path, strerror(errno));
    inputs_note(path, fileno(fp));
    struct table *t = building = calloc(1, sizeof *t);
    if (!t)
        die_runtime("out of memory");
    t->path = strcpy(xrealloc(NULL, strlen(path) + 1), path);
    size_t vcap = 0;
    ssize_t len;
    long lineno = 0;
    while ((len = getline(&line, &cap, fp)) != -1) {
        lineno++;
        if (memchr(line, '\0', (size_t)len))
            die_input("%s:%ld: binary data in a data file", path, lineno);
        char *cursor = lineno == 1 ? skip_bom(line) : line;
        if (lineno == 1 && strncmp(cursor, "# ", 2) == 0)
            snprintf(t->origin, sizeof t->origin, "%.*s",
                     (int)strcspn(cursor + 2, "\r\n"), cursor + 2);
        char *tok = next_token(&cursor);
        if (tok && strcmp(tok, "#") == 0)
            keep_result(t, cursor);
        if (!tok || tok[0] == '#')
            continue;
        if (!t->names) { /* the column line */
            do {
                for (int c = 0; c < t->ncol; c++)
                    if (strcmp(t->names[c], tok) == 0)
                        die_input("%s:%ld: column '%s' is named twice", path,
                                  lineno, tok);
                t->names = xrealloc(t->names, (t->ncol + 1) * sizeof *t->names);
                t->names[t->ncol] = strcpy(xrealloc(NULL, strlen(tok) + 1), tok);
                t->ncol++;
            } while ((tok = next_token(&cursor)));
            continue;
        }
        if ((size_t)(t->nrow + 1) * t->ncol > vcap) {
            vcap = vcap ? 2 * vcap : 1024 * (size_t)t->ncol;
            t->v = xrealloc(t->v, vcap * sizeof *t->v);
        }
        double *row = t->v + t->nrow * t->ncol;
        for (int c = 0; c < t->ncol; c++, tok = next_token(&cursor)) {
            if (!tok)
                die_input("%s:%ld: %d values where the column line names %d",
                          path, lineno, c, t->ncol);
            char *end;
            errno = 0;
            row[c] = strtod(tok, &end);
            /* ERANGE on underflow is a subnormal or zero, a value we may
             * have written ourselves; only overflow is an error */
            if (*end || end == tok || (errno == ERANGE && fabs(row[c]) > 1))
                die_input("%s:%ld: column '%s': '%s' is not a number", path,
                          lineno, t->names[c], tok);
            if (!isfinite(row[c]))
                die_input("%s:%ld: column '%s': %s in the data", path, lineno,
                          t->names[c], tok);
        }
        if (tok)
            die_input("%s:%ld: more values than the %d columns named", path,
                      lineno, t->ncol);
        t->nrow++;
    }
    if (ferror(fp))
        die_input("%s: read error: %s", path, strerror(errno));
    fclose(fp);
    reading = NULL;
    if (!t->names)
        die_input("%s: no column line: not a data file of this project",
                  path);
    if (t->nrow == 0)
        die_input("%s: no data rows", path);
    building = NULL;
    return t;
}

int table_column(const struct table *t, const char *name)
{
    for (int c = 0; c < t->ncol; c++)
        if (strcmp(t->names[c], name) == 0)
            return c;
    char known[1024] = "";
    for (int c = 0; c < t->ncol && strlen(known) < sizeof known - 64; c++) {
        strcat(known, c ? ", " : "");
        strncat(known, t->names[c], 60);
    }
    die_input("%s: no column '%s' (the columns are: %s)", t->path, name,
              known);
}

double *table_copy_column(const struct table *t, int col)
{
    double *v = xrealloc(NULL, t->nrow * sizeof *v);
    for (long i = 0; i < t->nrow; i++)
        v[i] = table_at(t, i, col);
    return v;
}

double table_uniform_step(const struct table *t, int col)
{
    if (t->nrow < 2)
        die_input("%s: a single row is not a time series", t->path);
    /* Each step against the first, so that the row named is the first
     * one out of step (a mean over the record would blame the first). */
    double t0 = table_at(t, 0, col), dt = table_at(t, 1, col) - t0;
    if (!(dt > 0))
        die_input("%s: column '%s' does not increase", t->path,
                  t->names[col]);
    for (long i = 1; i < t->nrow; i++) {
        double expected = t0 + i * dt, got = table_at(t, i, col);
        if (fabs(got - expected) > 1e-9 * dt + 1e-12 * fabs(expected))
            die_input("%s: data row %ld: %s = %.17g where the time step "
                      "%.17g of the first rows puts %.17g (a missing or "
                      "extra row?)", t->path, i + 1, t->names[col], got, dt,
                      expected);
    }
    return (table_at(t, t->nrow - 1, col) - t0) / (t->nrow - 1);
}

void table_free(struct table *t)
{
    if (!t)
        return;
    for (int c = 0; c < t->ncol; c++)
        free(t->names[c]);
    free(t->names);
    free(t->v);
    free(t->path);
    free(t);
}
