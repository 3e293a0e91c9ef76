#include "certify.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "alloc.h"
#include "err.h"
#include "textin.h"

static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    if (stat(a, &sa) != 0 || stat(b, &sb) != 0)
        return strcmp(a, b) == 0;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

/* The next line that is not a `#` line, or NULL at the end. */
static char *next_row(FILE *fp, char **line, size_t *cap)
{
    while (getline(line, cap, fp) != -1)
        if ((*line)[0] != '#')
            return *line;
    return NULL;
}

/* Whether two histories hold the same rows (their headers aside): a copy
 * of the run, not a run at other tolerances or with another integrator. */
static int same_rows(const char *a, const char *b)
{
    if (input_refusal(a) || input_refusal(b))
        return 0;
    FILE *fa = fopen(a, "r"), *fb = fopen(b, "r");
    int same = fa && fb;
    char *la = NULL, *lb = NULL;
    size_t ca = 0, cb = 0;
    while (same) {
        char *ra = next_row(fa, &la, &ca), *rb = next_row(fb, &lb, &cb);
        if (!ra || !rb) {
            same = !ra && !rb;
            break;
        }
        same = strcmp(ra, rb) == 0;
    }
    free(la);
    free(lb);
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}

void certify_list_read(const struct params *p, struct certify_list *c)
{
    *c = (struct certify_list){0};
    if (!par_has(p, "certify"))
        return;
    c->text = xstrdup(par_word(p, "certify"));
    const char *in = par_word(p, "in");
    for (char *path = strtok(c->text, ","); path; path = strtok(NULL, ",")) {
        if (c->n == CERTIFY_MAX)
            par_die(p, "certify", "more than %d histories", CERTIFY_MAX);
        if (same_file(path, in) || same_rows(path, in))
            par_die(p, "certify", "'%s' is the run it would certify (in), or "
                    "holds its rows: a run compared with itself certifies "
                    "nothing", path);
        for (int k = 0; k < c->n; k++)
            if (same_file(path, c->path[k]))
                par_die(p, "certify", "'%s' is given twice", path);
        c->path[c->n++] = path;
    }
}

void certify_list_free(struct certify_list *c)
{
    free(c->text);
    *c = (struct certify_list){0};
}
