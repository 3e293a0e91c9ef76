#include "out.h"

#include <errno.h>
#include <math.h>
#include <limits.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "alloc.h"
#include "err.h"
#include "inputs.h"
#include "params.h"
#include "version.h"

struct out {
    FILE *fp;
    char *path; /* where the file is renamed into place; NULL: written
                   directly (standard output, a device, a pipe) */
    char *tmp;
    int ncolumns;
    long rows;
};

/* Everything that can refuse the path is checked before anything is
 * allocated, so that an error leaves nothing behind (nor a leak report). */
struct out *out_open(const char *path)
{
    FILE *fp = NULL;
    char *target = NULL, *tmp = NULL;
    if (!path || strcmp(path, "-") == 0) {
        fp = stdout;
        path = NULL;
    }
    struct stat st;
    if (path && stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            die_input("%s: is a directory: -o names the file to write",
                      path);
        const char *input = inputs_find(st.st_dev, st.st_ino);
        if (input)
            die_input("%s: is the input %s: an output never replaces an "
                      "input", path, input);
        if (!S_ISREG(st.st_mode)) { /* a device or a pipe: write through */
            fp = fopen(path, "w");
            if (!fp)
                die_input("%s: cannot write: %s", path, strerror(errno));
            path = NULL;
        }
    }
    if (path) {
        /* A regular file, or a link to one, is replaced by renaming a
         * complete temporary file over it, in the target's own directory. */
        char resolved[PATH_MAX];
        if (!realpath(path, resolved)) {
            if (errno != ENOENT)
                die_input("%s: %s", path, strerror(errno));
            if (strlen(path) >= sizeof resolved)
                die_input("%s: path too long", path);
            strcpy(resolved, path);
        }
        size_t n = strlen(resolved) + 16; /* with room for ".tmp.XXXXXX" */
        char pattern[PATH_MAX + 16];
        snprintf(pattern, sizeof pattern, "%s.tmp.XXXXXX", resolved);
        int fd = mkstemp(pattern);
        if (fd < 0)
            die_input("%s: cannot create: %s", path, strerror(errno));
        err_guard_file(pattern);
        /* mkstemp makes the file private; the output is an ordinary file */
        mode_t mask = umask(0);
        umask(mask);
        if (fchmod(fd, 0666 & ~mask) != 0 || !(fp = fdopen(fd, "w")))
            die_runtime("%s: %s", path, strerror(errno));
        target = strcpy(xmalloc(n), resolved);
        tmp = strcpy(xmalloc(n), pattern);
    }
    struct out *o = xmalloc(sizeof *o);
    *o = (struct out){.fp = fp, .path = target, .tmp = tmp};
    return o;
}

FILE *out_file(struct out *o) { return o->fp; }

void out_begin(struct out *o, const char *program, const struct params *p)
{
    fprintf(o->fp, "# %s %s\n", program, project_version());
    par_write_header(o->fp, p);
}

void out_comment(struct out *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("# ", o->fp);
    vfprintf(o->fp, fmt, ap);
    fputc('\n', o->fp);
    va_end(ap);
}

void out_result(struct out *o, const char *name, double value)
{
    if (!isfinite(value))
        die_runtime("result %s is not finite (%g)", name, value);
    fprintf(o->fp, "# result %s = %.17g\n", name, value);
}

void out_text(struct out *o, const char *name, const char *text)
{
    if (strstr(text, " ("))
        die_runtime("text %s would be cut at its ' (': %s", name, text);
    fprintf(o->fp, "# %s: %s\n", name, text);
}

void out_columns(struct out *o, const char *names)
{
    fprintf(o->fp, "%s\n", names);
    o->ncolumns = 1;
    for (const char *c = names; *c; c++)
        o->ncolumns += (*c == ' ');
}

static void write_row(struct out *o, int n, const double *values, int gaps)
{
    if (n != o->ncolumns)
        die_runtime("internal: row of %d values for %d columns", n,
                    o->ncolumns);
    for (int i = 0; i < n; i++)
        if (!isfinite(values[i]) && !(gaps && isnan(values[i])))
            die_runtime("row %ld, column %d: %g: the computation produced a "
                        "non-finite value", o->rows + 1, i + 1, values[i]);
    for (int i = 0; i < n; i++) {
        if (i)
            fputc(' ', o->fp);
        if (isnan(values[i]))
            fputs("NaN", o->fp);
        else
            fprintf(o->fp, "%.17g", values[i]);
    }
    fputc('\n', o->fp);
    o->rows++;
}

void out_row(struct out *o, int n, const double *values)
{
    write_row(o, n, values, 0);
}

void out_row_gaps(struct out *o, int n, const double *values)
{
    write_row(o, n, values, 1);
}

void out_break(struct out *o) { fputc('\n', o->fp); }

void out_close(struct out *o)
{
    const char *name = o->path ? o->path : "the output";
    if (fflush(o->fp) != 0 || ferror(o->fp))
        die_runtime("%s: write error: %s", name, strerror(errno));
    if (o->fp != stdout && fclose(o->fp) != 0)
        die_runtime("%s: write error: %s", name, strerror(errno));
    if (o->path) {
        if (rename(o->tmp, o->path) != 0)
            die_runtime("%s: cannot rename into place: %s", name,
                        strerror(errno));
        err_unguard_file(o->tmp);
    }
    free(o->path);
    free(o->tmp);
    free(o);
}
