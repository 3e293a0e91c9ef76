/* Parameter files and command-line overrides.
 *
 * A parameter file is lines of `key = value`; `#` starts a comment.  Every
 * program takes `[PARAMFILE] [key=value ...]`; arguments override the file.
 * All programs share one vocabulary (params.c): a key from the vocabulary
 * that a program does not use is ignored in a file (one file can describe a
 * whole case for several programs) but rejected on the command line, where
 * it can only be a mistake.  Every value a program uses is checked for type
 * and range; numbers are decimal.  Errors name file, line, key and reason, and
 * exit with status 2.
 */
#ifndef CORE_PARAMS_H
#define CORE_PARAMS_H

#include <stdio.h>
#include <stdnoreturn.h>

/* A use of a vocabulary key by one program.  fallback is the default value
 * as text; PAR_REQUIRED means it must be given; PAR_OPTIONAL means it may be
 * absent (test with par_has). */
struct par_use {
    const char *key;
    const char *fallback;
};
#define PAR_REQUIRED ((const char *)0)
extern const char PAR_OPTIONAL[];

struct params;

struct params *params_read(const struct par_use *use, int nuse,
                           const char *file, int nargs, char *const *args);
void params_free(struct params *p);

int par_has(const struct params *p, const char *key);
double par_real(const struct params *p, const char *key);
long par_int(const struct params *p, const char *key);
const char *par_word(const struct params *p, const char *key);
/* A list value: returns its length and points *values at the numbers. */
int par_list(const struct params *p, const char *key, const double **values);

/* Records a value the program derived (it then appears in the header). */
void par_set_derived(struct params *p, const char *key, double value,
                     const char *how);

/* Reports a key that this use of the file needs and nobody gave, naming
 * the parameter file, and exits with status 2. */
noreturn void par_die_missing(const struct params *p, const char *key,
                              const char *why);

/* Refuses, naming file, line and key, a key that the file gives and this
 * program does not use (a file that must hold nothing else), and exits
 * with status 2. */
void par_refuse_unused(const struct params *p, const char *why);

/* Reports a value that is well-formed but wrong in context, naming where it
 * was given, and exits with status 2. */
noreturn void par_die(const struct params *p, const char *key,
                      const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The output intervals of t = 0, dt_out, ..., t_end (the keys t_end,
 * dt_out and max_rows): dt_out > t_end or more than max_rows rows exit with
 * status 2 naming dt_out. */
long par_output_rows(const struct params *p);

/* `# ` header lines: the parameter file and its hash, then every effective
 * parameter with its origin. */
void par_write_header(FILE *fp, const struct params *p);

/* Usage text lines for the keys a program uses. */
void par_print_usage(FILE *fp, const struct par_use *use, int nuse);

#endif
