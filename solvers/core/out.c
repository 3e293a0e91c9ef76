#include "out.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "err.h"
#include "params.h"
#include "version.h"

struct out {
    FILE *fp;
    char *path; /* NULL for standard output */
    char *tmp;
    int ncolumns;
    long rows;
};

struct out *out_open(const char *path)
{
    struct out *o = calloc(1, sizeof *o);
    if (!o)
        die_runtime("out of memory");
    if (!path || strcmp(path, "-") == 0) {
        o->fp = stdout;
        return o;
    }
    size_t n = strlen(path);
    o->path = malloc(n + 1);
    o->tmp = malloc(n + 16);
    if (!o->path || !o->tmp)
        die_runtime("out of memory");
    strcpy(o->path, path);
    snprintf(o->tmp, n + 16, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(o->tmp);
    if (fd < 0)
        die_input("%s: cannot create: %s", path, strerror(errno));
    /* mkstemp makes the file private; the output is an ordinary file */
    mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0)
        die_runtime("%s: %s", path, strerror(errno));
    err_guard_file(o->tmp);
    o->fp = fdopen(fd, "w");
    if (!o->fp)
        die_runtime("%s: %s", path, strerror(errno));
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

void out_columns(struct out *o, const char *names)
{
    fprintf(o->fp, "%s\n", names);
    o->ncolumns = 1;
    for (const char *c = names; *c; c++)
        o->ncolumns += (*c == ' ');
}

void out_row(struct out *o, int n, const double *values)
{
    if (n != o->ncolumns)
        die_runtime("internal: row of %d values for %d columns", n,
                    o->ncolumns);
    for (int i = 0; i < n; i++)
        if (!isfinite(values[i]))
            die_runtime("row %ld, column %d: %g: the computation produced a "
                        "non-finite value", o->rows + 1, i + 1, values[i]);
    for (int i = 0; i < n; i++)
        fprintf(o->fp, i ? " %.17g" : "%.17g", values[i]);
    fputc('\n', o->fp);
    o->rows++;
}

void out_break(struct out *o) { fputc('\n', o->fp); }

void out_close(struct out *o)
{
    const char *name = o->path ? o->path : "standard output";
    if (fflush(o->fp) != 0 || ferror(o->fp))
        die_runtime("%s: write error: %s", name, strerror(errno));
    if (o->path) {
        if (fclose(o->fp) != 0)
            die_runtime("%s: write error: %s", name, strerror(errno));
        if (rename(o->tmp, o->path) != 0)
            die_runtime("%s: cannot rename into place: %s", name,
                        strerror(errno));
        err_guard_file(NULL);
    }
    free(o->path);
    free(o->tmp);
    free(o);
}
