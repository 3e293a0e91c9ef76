/* The published values (tests/published.tsv): a table with one row for
 * each number of the paper that the project compares with its own, the
 * file and column (and row, or "-") of ours, the published value and the
 * tolerance its printed digits allow.  Every agreement that the programs
 * state is decided by published_within, so that there is one rule. */
#ifndef CORE_PUBLISHED_H
#define CORE_PUBLISHED_H
/* The published value of FILE's COLUMN: 1 with its value and tolerance,
 * 0 where the table has none. */
int published_find(const char *table, const char *file, const char *column, double *value, double *tolerance);
/* Whether x agrees with a published value: within its printed tolerance. */
int published_within(double x, double value, double tolerance);
/* The kinds of difference a differing row gives (its `kind`; a row that
 * agrees gives "reproduced"), in the order the report lists them, each
 * with the words the report says it in. */
enum { PUBLISHED_KINDS = 3 };
extern const struct published_kind {
    const char *name, *words;
} published_kinds[PUBLISHED_KINDS];
#endif
