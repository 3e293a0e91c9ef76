#include "published.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lookup.h"

int published_find(const char *table, const char *file, const char *column, double *value, double *tolerance)
{
    const struct lookup_file *f = lookup_file(table);
    int fc = lookup_column(f, "file"), cc = lookup_column(f, "column");
    for (long r = 0; r < f->nrow; r++)
        if (strcmp(f->rows[r][fc], file) == 0 && strcmp(f->rows[r][cc], column) == 0) {
            char row[32];
            snprintf(row, sizeof row, "%ld", r + 1);
            *value = lookup_number(table, "published", row);
            *tolerance = lookup_number(table, "tolerance", row);
            return 1;
        }
    return 0;
}

int published_within(double x, double value, double tolerance)
{
    return fabs(x - value) <= tolerance;
}

const struct published_kind published_kinds[PUBLISHED_KINDS] = {
    {"slip", "a slip of the paper"},
    {"solver", "a property of the solver, not tested by running the paper's solver"},
    {"unexplained", "not explained by what we have run"},
};
