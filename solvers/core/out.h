/* Data files: `#` header lines (program, version, every effective
 * parameter, results), one line naming the columns, then rows printed with
 * %.17g so that every double round-trips.  A file is written under a
 * temporary name in the same directory and renamed into place on success, so
 * a run that fails or is interrupted never leaves a partial file. */
#ifndef CORE_OUT_H
#define CORE_OUT_H

#include <stdio.h>

struct params;
struct out;

/* path NULL or "-": standard output.  An existing directory, or a file
 * that this run reads (inputs.h), is refused (exit 2) before any
 * work; a device or pipe (/dev/null, /dev/stdout) is written directly; a
 * link to a regular file is written through, the link kept. */
struct out *out_open(const char *path);
FILE *out_file(struct out *o);

/* `# program version` and the parameter header. */
void out_begin(struct out *o, const char *program, const struct params *p);
void out_comment(struct out *o, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* `# result name = value`: a computed scalar a reader can pick up. */
void out_result(struct out *o, const char *name, double value);
/* `# name: text`: a computed text (a verdict, a list), which lookup.h's
 * @name reads up to a " (", where a note would begin: a text holding one
 * stops the program instead of being cut. */
void out_text(struct out *o, const char *name, const char *text);
/* The column line, names separated by blanks. */
void out_columns(struct out *o, const char *names);
/* A row; a NaN or infinity stops the program instead of being written. */
void out_row(struct out *o, int n, const double *values);
/* A row of a summary table in which NaN marks a value that was not
 * measured; it is written as NaN, which gnuplot and numpy read as missing
 * (the project's own reader, table.h, refuses it). */
void out_row_gaps(struct out *o, int n, const double *values);
/* An empty line: gnuplot breaks the curve there (two start a new block). */
void out_break(struct out *o);
/* Flushes, checks for write errors and moves the file into place. */
void out_close(struct out *o);

#endif
