/* The one reader of the project's files by name: a data file (out.h's:
 * `#` lines, a line of column names, rows) or a tab-separated table
 * (*.tsv: a line of column names, rows), read whole as text and kept, so
 * that a file read twice is read once.  datum prints what it finds, and
 * report-facts computes with it; nothing reads a column by position.
 *
 * KEY is
 *   #NAME    the file's "# result NAME = VALUE" line,
 *   @NAME    its parameter line "# NAME = VALUE  (where it was set)", or
 *            "# NAME: VALUE (a note)" (e.g. @parameter file),
 *   COLUMN   the cell of COLUMN in ROW: a number from 1, `last`, or
 *            NAME=VALUE[&NAME=VALUE...], the first row whose columns
 *            hold those values.
 * Every failure (a missing file, key or row, a value that reads as a
 * number but is not finite) is an input error, prefixed with
 * lookup_where: where the lookup was asked for. */
#ifndef CORE_LOOKUP_H
#define CORE_LOOKUP_H

enum { LOOKUP_TEXT_MAX = 1024 };

struct lookup_file {
    char *path;
    int nheader, ncol;
    char **header, **names;
    long nrow;
    char ***rows; /* nrow x ncol cells, as the file has them */
};

extern char lookup_where[LOOKUP_TEXT_MAX + 32];

/* The file, read at its first use. */
struct lookup_file *lookup_file(const char *path);
/* The index of a named column. */
int lookup_column(const struct lookup_file *f, const char *name);
/* The text of KEY (and ROW, for a column; NULL for a header line). */
const char *lookup(const char *path, const char *key, const char *row);
/* The same, as a finite number. */
double lookup_number(const char *path, const char *key, const char *row);
/* A whole column as numbers (free it); *n its rows, at least one. */
double *lookup_numbers(const char *path, const char *column, long *n);
/* The same, with NaN for a value not measured (out.h's out_row_gaps). */
double *lookup_numbers_gaps(const char *path, const char *column, long *n);

#endif
