/* atlas-collect: the table of one family of a numerical atlas
 * (solvers/core/atlas.h), joined from its points' files (atlas-point).
 *
 * The grid is expanded again from the atlas parameter file, so every
 * point of the family has its row: one that was never computed, or whose
 * run failed, is a row with computed = 0 and NaN for what was not
 * measured, and is counted on standard error; it is never dropped.  One
 * data block (two blank lines) a model and mass, for gnuplot's `index`.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/atlas.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/out.h"
#include "core/table.h"
#include "core/textin.h"

static const struct par_use use[] = {ATLAS_KEYS, {"family", PAR_REQUIRED}};

static const char synopsis[] =
    "Joins the point files of one family of an atlas (beside the -o file)\n"
    "into one table, a row a point; missing points are rows with\n"
    "computed = 0.";

/* The point file's results, in the table's column order after m, x,
 * model and computed. */
static const char *const results[] = {
    "measured", "certified", "tau", "tau_pm1", "tau_relative",
    "p1max", "p1max_pm1", "p1max_relative", "p1min", "p1min_pm1",
    "p1min_relative", "p2max", "p2max_pm1", "p2max_relative", "p2min",
    "p2min_pm1", "p2min_relative", "t_end", "tau_change", "rtol"};
enum { RESULTS = sizeof results / sizeof results[0], COLUMNS = RESULTS + 4 };

/* Why a point file is not a result, or NULL: it must be complete (a row
 * for its run and each certificate run, as atlas-point writes) and made
 * from the point's parameter file as it is now, whose hash its header
 * records; a file left from an earlier plan is stale, not a result. */
static const char *point_invalid(const char *path, const char *dir,
                                 const char *stem)
{
    const char *why = input_refusal(path);
    if (why)
        return why;
    FILE *fp = fopen(path, "r");
    if (!fp)
        return "cannot be read";
    char line[8192];
    unsigned long long recorded = 0, now;
    int rows = 0, hashed = 0, runs = 1, ended = 1;
    while (fgets(line, sizeof line, fp)) {
        const char *h = strstr(line, "(fnv1a64 ");
        ended = strchr(line, '\n') != NULL;
        if (strncmp(line, "# parameter file: ", 18) == 0 && h)
            hashed = sscanf(h, "(fnv1a64 %llx)", &recorded) == 1;
        else if (strncmp(line, "# certify = ", 12) == 0)
            for (const char *c = line + 12; *c && *c != ' '; c++)
                runs += *c == ',' || c == line + 12;
        else if (line[0] != '#')
            rows++;
    }
    fclose(fp);
    char par[sizeof line], name[4096];
    snprintf(name, sizeof name, "%s.par", stem);
    atlas_path(par, sizeof par, dir, name);
    if (!ended || rows != 1 + runs) /* the column line, a row a run */
        return "incomplete (fewer rows than atlas-point writes): remove it "
               "and rerun make atlas";
    if (!hashed || !file_hash(par, &now) || now != recorded)
        return "stale: made from another version of its parameter file "
               "(the rerun of the point failed, or has not run)";
    return NULL;
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    struct atlas a;
    atlas_expand(p, &a);
    int k = atlas_family_index(&a, par_word(p, "family"));
    if (k < 0)
        par_die(p, "family", "not one of the atlas's families");
    const struct atlas_family *f = &a.family[k];

    char dir[4096];
    atlas_directory(cli.output, dir, sizeof dir);

    struct out *o = out_open(cli.output);
    out_begin(o, "atlas-collect", p);
    out_comment(o, "family %s (%s): sweep over %s", f->name, f->file,
                f->over_se ? "se" : "sigma");
    out_text(o, "sweep", f->over_se ? "se" : "sigma");
    out_text(o, "family_file", f->file);
    for (int j = 0; j < a.nmodel; j++)
        out_comment(o, "model %d: %s", j + 1, a.model[j].name);
    out_comment(o, "computed = 0: no point file (not run, or its run "
                   "failed); NaN: not measured");
    char columns[1024];
    snprintf(columns, sizeof columns, "m %s model computed",
             f->over_se ? "se" : "sigma");
    for (int i = 0; i < RESULTS; i++) {
        strcat(columns, " ");
        strcat(columns, results[i]);
    }
    out_columns(o, columns);
    long rows = 0, missing = 0;
    const struct atlas_point *prev = NULL;
    for (long i = 0; i < a.npoints; i++) {
        const struct atlas_point *pt = &a.point[i];
        if (pt->family != k)
            continue;
        if (prev && (prev->model != pt->model || prev->m != pt->m)) {
            out_break(o);
            out_break(o);
        }
        prev = pt;
        double row[COLUMNS] = {pt->m, f->over_se ? pt->se : pt->sigma,
                               pt->model + 1, 0};
        for (int r = 0; r < RESULTS; r++)
            row[4 + r] = NAN;
        char name[sizeof pt->stem + 8], path[4096];
        snprintf(name, sizeof name, "%s.dat", pt->stem);
        atlas_path(path, sizeof path, dir, name);
        const char *why = access(path, F_OK) != 0
                              ? "missing: the point was not computed or its "
                                "run failed"
                              : point_invalid(path, dir, pt->stem);
        if (!why) {
            struct table *t = table_read(path);
            row[3] = 1;
            for (int r = 0; r < RESULTS; r++)
                table_result(t, results[r], &row[4 + r]);
            table_free(t);
        } else {
            missing++;
            warn("%s: %s", path, why);
        }
        out_row_gaps(o, COLUMNS, row);
        rows++;
    }
    out_result(o, "points", rows);
    out_result(o, "missing", missing);
    out_close(o);
    atlas_free(&a);
    params_free(p);
    return 0;
}
