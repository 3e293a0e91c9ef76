/* atlas-plan: the points of a numerical atlas of the parametric study
 * (Section 5, Figures 10-13), solvers/core/atlas.h.
 *
 * For every family, model, mass of m_list and grid value it writes the
 * point's parameter file DIR/points/FAMILY/MODEL/mM_XV.par, DIR the directory of
 * the -o file: m, se, s0 = se + p10, vt0 = 2 p20 (eq. 19), sigma, omega =
 * 2 omega_1 + sigma (eq. 15), the model, and t_end = min(beat_periods
 * tau_b, t_max) with tau_b of PM1 (eq. 42) there; a file whose text would
 * not change is left alone, so that make reruns only the points that
 * changed.  For each family DIR/curves/FAMILY.par, PM1's sweep over the
 * same range and masses.  DIR/plan.d, the family files it read, for make.
 * DIR/points.mk, the make include that lists the
 * points one a line.  The -o file is the plan: one row a point with its
 * PM1 beat period, span and estimated cost, whose total is printed first.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/atlas.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/textin.h"
#include "core/out.h"

static const struct par_use use[] = {
    ATLAS_KEYS,          {"dt_out", "0.03"},  {"rtol", "1e-10"},
    {"atol", "1e-15"},   {"curve_points", "401"},
};

static const char synopsis[] =
    "Expands an atlas parameter file (families, models, m_list and the\n"
    "sigma and se grids) into one parameter file a point beside the -o\n"
    "plan, a PM1 curve file a family, and the make include points.mk.";

/* The text of one generated file, built up with put(). */
static char text[8192];
static size_t used;

static void put(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void put(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(text + used, sizeof text - used, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof text - used)
        die_runtime("internal: generated file longer than %zu bytes",
                    sizeof text);
    used += (size_t)n;
}

static void make_dirs(const char *path)
{
    char dir[4096];
    if (strlen(path) >= sizeof dir)
        die_input("%s: path too long", path);
    strcpy(dir, path);
    for (char *s = strchr(dir + 1, '/'); s; s = strchr(s + 1, '/')) {
        *s = '\0';
        if (mkdir(dir, 0777) != 0 && errno != EEXIST)
            die_input("%s: cannot create: %s", dir, strerror(errno));
        *s = '/';
    }
}

/* Writes text to path unless the file already holds exactly it. */
static void write_if_changed(const char *path)
{
    FILE *fp = input_refusal(path) ? NULL : fopen(path, "r");
    if (fp) {
        static char old[sizeof text + 1];
        size_t n = fread(old, 1, sizeof old, fp);
        fclose(fp);
        if (n == used && memcmp(old, text, used) == 0)
            return;
    }
    make_dirs(path);
    struct out *o = out_open(path);
    fwrite(text, 1, used, out_file(o));
    out_close(o);
}

static void point_file(const char *dir, const struct params *p,
                       const struct atlas *a, long k)
{
    const struct atlas_point *pt = &a->point[k];
    const struct atlas_family *f = &a->family[pt->family];
    const struct atlas_model *md = &a->model[pt->model];
    used = 0;
    put("# Atlas point: family %s (%s), model %s, written by atlas-plan\n",
        f->name, f->file, md->name);
    if (pt->pm1_why)
        put("# PM1 does not apply here (%s): t_end = t_max\n", pt->pm1_why);
    else if (pt->pm1.kind != PM1_BEATS)
        put("# PM1 gives no beat here: t_end = t_max\n");
    else
        put("# PM1: tau_b = %.17g; t_end = min(%g tau_b, t_max = %g)\n",
            pt->pm1.tau_b, par_real(p, "beat_periods"),
            par_real(p, "t_max"));
    put("m = %.17g\nse = %.17g\nsigma = %.17g\np10 = %.17g\np20 = %.17g\n",
        pt->m, pt->se, pt->sigma, pt->p10, pt->p20);
    put("# s0 = se + p10, vt0 = 2 p20 (eq. 19)\ns0 = %.17g\nvt0 = %.17g\n",
        pt->se + pt->p10, 2 * pt->p20);
    put("# omega = 2 omega_1 + sigma, omega_1 = %.17g (%s)\nomega = %.17g\n",
        pt->omega1, md->kind == MODEL_NM1 ? "eq. 10" : "exact fundamental",
        pt->omega);
    put("model = %s\n", md->model);
    if (md->kind != MODEL_NM1)
        put("modes = %d\n", md->modes);
    put("t_end = %.17g\ndt_out = %s\nrtol = %s\natol = %s\n", pt->t_end,
        par_word(p, "dt_out"), par_word(p, "rtol"), par_word(p, "atol"));
    /* data/certified.sh makes a run that ends before a beat longer, up to
     * t_max */
    put("t_max = %s\n", par_word(p, "t_max"));
    char name[sizeof pt->stem + 8], path[4096];
    snprintf(name, sizeof name, "%s.par", pt->stem);
    atlas_path(path, sizeof path, dir, name);
    write_if_changed(path);
}

static void curves_file(const char *dir, const struct params *p,
                        const struct atlas *a, int k)
{
    const struct atlas_family *f = &a->family[k];
    const char *var = f->over_se ? "se" : "sigma";
    char key[16];
    used = 0;
    put("# PM1 beside the atlas: family %s (%s), written by atlas-plan\n",
        f->name, f->file);
    put("run = sweep\nsweep = %s\n%s = %.17g\np10 = %.17g\np20 = %.17g\n",
        var, f->over_se ? "sigma" : "se", f->fixed, f->p10, f->p20);
    snprintf(key, sizeof key, "%s_min", var);
    put("sweep_min = %s\n", par_word(p, key));
    double lo = par_real(p, key);
    snprintf(key, sizeof key, "%s_max", var);
    put("sweep_max = %s\n", par_word(p, key));
    /* A grid of one point has a curve of one point. */
    put("sweep_points = %ld\nm_list = %s\n",
        par_real(p, key) == lo ? 1 : par_int(p, "curve_points"),
        par_word(p, "m_list"));
    char name[sizeof f->name + 16], path[4096];
    snprintf(name, sizeof name, "curves/%s.par", f->name);
    atlas_path(path, sizeof path, dir, name);
    write_if_changed(path);
}

static void include_file(const char *dir, const struct atlas *a)
{
    char path[4096];
    atlas_path(path, sizeof path, dir, "points.mk");
    make_dirs(path);
    struct out *o = out_open(path);
    FILE *fp = out_file(o);
    fprintf(fp, "# The points of the atlas in %s, one a line (atlas-plan).\n"
                "ATLAS_FAMILY_NAMES :=", dir);
    for (int k = 0; k < a->nfamily; k++)
        fprintf(fp, " %s", a->family[k].name);
    fputc('\n', fp);
    for (long i = 0; i < a->npoints; i++)
        fprintf(fp, "ATLAS_POINTS += %s/%s\n", dir, a->point[i].stem);
    out_close(o);
}

/* DIR/plan.d, the family files that the plan was made from, for make to
 * include: make reads the parameter files through this program's reader,
 * never its own, and remakes the plan when one changes. */
static void depend_file(const char *dir, const struct atlas *a)
{
    char path[4096];
    atlas_path(path, sizeof path, dir, "plan.d");
    struct out *o = out_open(path);
    FILE *fp = out_file(o);
    const char *name = strrchr(dir, '/') ? strrchr(dir, '/') + 1 : dir;
    fprintf(fp, "# The family files of the atlas in %s (atlas-plan).\n"
                "ATLAS_FAMILY_FILES.%s :=", dir, name);
    for (int k = 0; k < a->nfamily; k++)
        fprintf(fp, " %s", a->family[k].file);
    fprintf(fp, "\n%s/plan.dat %s/points.mk: $(ATLAS_FAMILY_FILES.%s)\n", dir,
            dir, name);
    out_close(o);
}

int main(int argc, char **argv)
{
    struct cli cli = {.makes_output_dir = 1};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    if (!cli.output)
        die_input("-o PLAN is needed: the points, curves and points.mk go "
                  "beside the plan, never into the current directory");
    struct atlas a;
    atlas_expand(p, &a);

    char dir[4096];
    atlas_directory(cli.output, dir, sizeof dir);
    double cost = 0;
    for (long i = 0; i < a.npoints; i++)
        cost += a.point[i].cost;
    if (!cli.quiet)
        fprintf(stderr, "atlas-plan: %ld points (%d famil%s, %d model%s), "
                        "estimated %.0f core-seconds\n",
                a.npoints, a.nfamily, a.nfamily == 1 ? "y" : "ies", a.nmodel,
                a.nmodel == 1 ? "" : "s", cost);

    if (strcmp(dir, ".") != 0)
        make_dirs(cli.output);
    struct out *o = out_open(cli.output);
    out_begin(o, "atlas-plan", p);
    for (int k = 0; k < a.nfamily; k++)
        out_comment(o, "family %d: %s (%s), sweep over %s", k + 1,
                    a.family[k].name, a.family[k].file,
                    a.family[k].over_se ? "se" : "sigma");
    for (int k = 0; k < a.nmodel; k++)
        out_comment(o, "model %d: %s", k + 1, a.model[k].name);
    out_comment(o, "cost: estimated core-seconds of the point's three runs "
                   "(solvers/core/atlas.c); tau_b_pm1 NaN where PM1 has no "
                   "finite beat period");
    out_result(o, "points", (double)a.npoints);
    out_result(o, "cost_core_seconds", cost);
    out_columns(o, "point family model m se sigma omega1 omega tau_b_pm1 "
                   "t_end cost");
    for (long i = 0; i < a.npoints; i++) {
        const struct atlas_point *pt = &a.point[i];
        double tau = !pt->pm1_why && pt->pm1.kind == PM1_BEATS
                         ? pt->pm1.tau_b : NAN;
        out_row_gaps(o, 11, (double[]){i + 1, pt->family + 1, pt->model + 1,
                                       pt->m, pt->se, pt->sigma, pt->omega1,
                                       pt->omega, tau, pt->t_end, pt->cost});
        point_file(dir, p, &a, i);
    }
    for (int k = 0; k < a.nfamily; k++)
        curves_file(dir, p, &a, k);
    include_file(dir, &a);
    depend_file(dir, &a);
    out_close(o);
    atlas_free(&a);
    params_free(p);
    return 0;
}
