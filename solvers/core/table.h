/* Reading the project's data files (out.h writes them): `#` lines, one
 * line of column names, rows of numbers.  Any deviation is an input error
 * naming file, line and column: a row of the wrong length, a token that is
 * not a number, a NaN or infinity, a file with no rows. */
#ifndef CORE_TABLE_H
#define CORE_TABLE_H

enum { TABLE_RESULTS = 32 };

struct table {
    char *path;
    char origin[128]; /* the file's first line without "# ": its program
                         and version, for out.h's files */
    int nresult; /* the file's "# result NAME = VALUE" lines */
    char result_name[TABLE_RESULTS][32];
    double result[TABLE_RESULTS];
    int ncol;
    char **names;
    long nrow;
    double *v; /* row-major, nrow x ncol */
};

struct table *table_read(const char *path);
/* Index of a named column; exits with status 2 naming the columns there
 * are if it is missing. */
int table_column(const struct table *t, const char *name);
static inline double table_at(const struct table *t, long row, int col)
{
    return t->v[row * t->ncol + col];
}
/* The value of a "# result" line: 1 and *value, or 0 if there is none. */
int table_result(const struct table *t, const char *name, double *value);
/* A fresh copy of column col (free it). */
double *table_copy_column(const struct table *t, int col);
/* Checks that column col (time) is increasing with a constant step, to a
 * relative 1e-9; returns the step. */
double table_uniform_step(const struct table *t, int col);
void table_free(struct table *t);

#endif
