/* envelope: a time history reduced to what a figure can show, the least
 * and greatest sample of each column in each of `bins` equal time bins.
 *
 * A densely sampled oscillation drawn as a line fills each pixel column of
 * the plot with the band between its smallest and largest sample there; the
 * band drawn from (t, NAME_min, NAME_max), with at least one bin a pixel
 * column, is the same picture.  Every extremum of the history is kept: each
 * sample lies inside its bin's band, and each band's ends are samples.
 * Columns: t (the bin's centre) and NAME_min NAME_max for each name of
 * `columns`.  The header names the history and the program that wrote it,
 * and its sampling step (result step): a band's end is a sample, not the
 * crest between two samples, so a reader of amplitudes needs the step to
 * know how far below the crests of an oscillation the ends can lie.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/out.h"
#include "core/table.h"

static const struct par_use use[] = {
    {"in", PAR_REQUIRED},
    {"columns", PAR_REQUIRED},
    {"time", "t"},
    {"bins", "1000"},
};

static const char synopsis[] =
    "Reduces columns of a time history to their least and greatest value\n"
    "in each of `bins` equal time bins: a band that draws like the dense\n"
    "line on any plot no wider than `bins` pixels, and keeps every extremum.";

enum { COLUMNS_MAX = 16, NAME_MAX_LEN = 32 };

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    struct table *t = table_read(par_word(p, "in"));
    int tc = table_column(t, par_word(p, "time"));
    double step = table_uniform_step(t, tc);
    char *names = xstrdup(par_word(p, "columns"));
    int col[COLUMNS_MAX], nc = 0;
    char header[(2 * NAME_MAX_LEN + 10) * COLUMNS_MAX + 2] = "t";
    for (char *name = strtok(names, " \t"); name; name = strtok(NULL, " \t")) {
        if (nc == COLUMNS_MAX)
            par_die(p, "columns", "more than %d columns", COLUMNS_MAX);
        if (strlen(name) > NAME_MAX_LEN)
            par_die(p, "columns", "a column name longer than %d characters",
                    NAME_MAX_LEN);
        int c = table_column(t, name);
        for (int i = 0; i < nc; i++)
            if (col[i] == c)
                par_die(p, "columns", "column '%s' named twice", name);
        col[nc++] = c;
        size_t used = strlen(header);
        snprintf(header + used, sizeof header - used, " %s_min %s_max", name,
                 name);
    }
    long bins = par_int(p, "bins");
    if (bins > t->nrow)
        par_die(p, "bins", "more bins than the %ld rows of %s", t->nrow,
                t->path);

    struct out *o = out_open(cli.output);
    out_begin(o, "envelope", p);
    out_comment(o, "of %s, written by %s", t->path, t->origin);
    out_result(o, "step", step);
    out_columns(o, header);
    double t0 = table_at(t, 0, tc), span = table_at(t, t->nrow - 1, tc) - t0;
    double row[1 + 2 * COLUMNS_MAX];
    long first = 0;
    for (long b = 0; b < bins; b++) {
        /* rows [first, last) fall in bin b; the last bin takes the end */
        long last = first;
        while (last < t->nrow &&
               (b == bins - 1 ||
                table_at(t, last, tc) < t0 + span * (b + 1) / bins))
            last++;
        if (last == first)
            continue; /* a bin between two samples */
        row[0] = t0 + span * (b + 0.5) / bins;
        for (int c = 0; c < nc; c++) {
            double lo = INFINITY, hi = -INFINITY;
            for (long i = first; i < last; i++) {
                lo = fmin(lo, table_at(t, i, col[c]));
                hi = fmax(hi, table_at(t, i, col[c]));
            }
            row[1 + 2 * c] = lo;
            row[2 + 2 * c] = hi;
        }
        out_row(o, 1 + 2 * nc, row);
        first = last;
    }
    out_close(o);
    free(names);
    table_free(t);
    params_free(p);
    return 0;
}
