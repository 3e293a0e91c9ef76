/* Every list-valued key of the vocabulary (PAR_LIST: m_list, the mode
 * counts of a case), without naming them: a list with an empty item, a
 * repeated item, items equal once normalised (1 and 1.0) or at the
 * precision outputs name them by (%g), a falling list or a sign where the
 * key's range has none is refused with the key named; a rising list is
 * read back as written.  Errors are caught with err_recover_at, as the
 * fuzzers catch them. */
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "core/err.h"
#include "core/params.h"
#include "core/vocabulary.h"

static jmp_buf caught;

/* Reads "KEY = TEXT" from a file; returns 1 when params_read accepts it
 * (n and the values in v), 0 when it refuses. */
static int reads(const char *path, const char *key, const char *text, int *n,
                 double *v)
{
    FILE *fp = fopen(path, "w");
    if (!fp)
        return -1;
    fprintf(fp, "%s = %s\n", key, text);
    fclose(fp);
    const struct par_use use[] = {{key, PAR_OPTIONAL}};
    if (setjmp(caught))
        return 0;
    struct params *p = params_read(use, 1, path, 0, NULL);
    const double *values;
    *n = par_list(p, key, &values);
    for (int i = 0; i < *n && i < 4; i++)
        v[i] = values[i];
    params_free(p);
    return 1;
}

int main(void)
{
    err_set_program("test-lists");
    err_recover_at(&caught);
    char path[] = "/tmp/test-lists-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0)
        return 1;
    close(fd);
    int lists = 0;
    for (int k = 0; k < vocabulary_size; k++) {
        const struct par_def *d = &vocabulary[k];
        if (d->type != PAR_LIST)
            continue;
        lists++;
        /* two values inside the key's range, one apart */
        double a = d->min + 1, b = d->min + 2;
        char t[8][64];
        snprintf(t[0], sizeof t[0], "%g,,%g", a, b);
        snprintf(t[1], sizeof t[1], ",%g", a);
        snprintf(t[2], sizeof t[2], "%g,", a);
        snprintf(t[3], sizeof t[3], "%g %g", b, a);
        snprintf(t[4], sizeof t[4], "%g %g", a, a);
        snprintf(t[5], sizeof t[5], "%g %g.0", a, a);
        snprintf(t[6], sizeof t[6], "%g %.12g", a, a + 1e-9);
        snprintf(t[7], sizeof t[7], "-%g %g", a, b);
        const char *kind[8] = {"an empty item", "a leading comma",
                               "a trailing comma", "a falling list",
                               "a repeated item", "1 and 1.0",
                               "items equal at %g", "a sign"};
        int n;
        double v[4];
        for (int i = 0; i < 8; i++)
            check_true(reads(path, d->key, t[i], &n, v) == 0,
                       "%s = '%s' (%s) is refused", d->key, t[i], kind[i]);
        char good[64];
        snprintf(good, sizeof good, "%g, %g", a, b);
        check_true(reads(path, d->key, good, &n, v) == 1 && n == 2 &&
                       v[0] == a && v[1] == b,
                   "%s = '%s' is read back as written", d->key, good);
    }
    check_true(lists >= 3, "the vocabulary's %d list keys are tested", lists);
    unlink(path);
    return check_exit();
}
