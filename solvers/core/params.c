#include "params.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "alloc.h"
#include "err.h"
#include "grid.h"
#include "inputs.h"
#include "params-impl.h"
#include "textin.h"

const char PAR_OPTIONAL[] = "(optional)";

/* A parse that an error abandoned (only the fuzz targets survive one, by
 * err_recover_at) is released when the next one begins. */
static struct params *building;
static FILE *reading;
static char *line;
static size_t line_cap;

static struct entry *entry_of(const struct params *p, const char *key)
{
    const struct par_def *d = vocabulary_find(key);
    if (!d)
        die_runtime("internal: no parameter '%s' in the vocabulary", key);
    return (struct entry *)&p->e[d - vocabulary];
}

/* A list: numbers separated by commas or blanks, with no empty item
 * (",," or a comma at an end). */
static const char *parse_list(struct entry *e, const char *text)
{
    e->nlist = 0;
    free(e->list);
    e->list = NULL;
    for (const char *c = text; *c; c++)
        if (*c == ',') {
            const char *b = c, *a = c + 1;
            while (b > text && isspace((unsigned char)b[-1]))
                b--;
            while (isspace((unsigned char)*a))
                a++;
            if (b == text || *a == ',' || *a == '\0')
                return "an empty item in the list";
        }
    char *copy = xstrdup(text);
    const char *why = NULL;
    for (char *tok = strtok(copy, " \t,"); tok; tok = strtok(NULL, " \t,")) {
        double v;
        if ((why = value_real(tok, &v)))
            break;
        e->list = xrealloc(e->list, (e->nlist + 1) * sizeof *e->list);
        e->list[e->nlist++] = v;
    }
    free(copy);
    if (!why && e->nlist == 0)
        why = "empty list";
    return why;
}

/* Each item of a list above the one before and apart from it at the
 * precision the outputs name a value by (%g: an atlas point's or a sweep
 * block's name), so that no two items alias. */
static const char *list_order(const struct entry *e, char *buf, size_t n)
{
    for (int i = 1; i < e->nlist; i++) {
        double last = e->list[i - 1], v = e->list[i];
        char was[32], is[32];
        snprintf(was, sizeof was, "%g", last);
        snprintf(is, sizeof is, "%g", v);
        if (v == last)
            snprintf(buf, n, "%s given twice", is);
        else if (!(v > last))
            snprintf(buf, n, "%.17g after %.17g: each item must exceed the "
                     "one before", v, last);
        else if (strcmp(was, is) == 0)
            snprintf(buf, n, "%.17g after %.17g: the same value at the "
                     "precision outputs name it (%s)", v, last, is);
        else
            continue;
        return buf;
    }
    return NULL;
}

/* Parses and checks text into e; returns the reason it is bad, or NULL. */
static const char *set_value(struct entry *e, const char *text, char *buf,
                             size_t n)
{
    const struct par_def *d = e->def;
    const char *why = NULL;
    double v = 0;
    switch (d->type) {
    case PAR_REAL:
        if (!(why = value_real(text, &v)))
            why = value_in_range(d, v, buf, n);
        break;
    case PAR_INT:
        if (!(why = value_real(text, &v))) {
            if (v != floor(v) || strpbrk(text, ".eE"))
                why = "not a whole number";
            else
                why = value_in_range(d, v, buf, n);
        }
        break;
    case PAR_WORD:
        why = value_word(d, text, buf, n);
        break;
    case PAR_LIST:
        if (!(why = parse_list(e, text)))
            for (int i = 0; i < e->nlist && !why; i++)
                why = value_in_range(d, e->list[i], buf, n);
        if (!why)
            why = list_order(e, buf, n);
        break;
    }
    if (why)
        return why;
    free(e->text);
    e->text = xstrdup(text);
    e->num = v;
    return NULL;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    char *end = s + strlen(s);
    while (end > s && isspace((unsigned char)end[-1]))
        *--end = '\0';
    return s;
}

static int valid_key(const char *k)
{
    if (!*k)
        return 0;
    for (; *k; k++)
        if (!(islower((unsigned char)*k) || isdigit((unsigned char)*k) ||
              *k == '_'))
            return 0;
    return 1;
}

/* One `key = value` from a file line or an argument. */
static void assign(struct params *p, char *item, enum origin origin, int line)
{
    char loc[4200], buf[160];
    if (origin == FROM_FILE)
        snprintf(loc, sizeof loc, "%s:%d", p->file, line);
    else
        snprintf(loc, sizeof loc, "command line, argument %d", line);

    char *eq = strchr(item, '=');
    if (!eq)
        die_input("%s: expected 'key = value', got '%s'", loc, item);
    *eq = '\0';
    char *key = trim(item), *text = trim(eq + 1);
    if (!valid_key(key))
        die_input("%s: '%s' is not a valid key (lower-case letters, digits, "
                  "'_')", loc, key);
    const struct par_def *d = vocabulary_find(key);
    if (!d)
        die_input("%s: key '%s': unknown key (see --help)", loc, key);
    struct entry *e = &p->e[d - vocabulary];
    if (origin == FROM_ARG && !e->used)
        die_input("%s: key '%s': not used by %s", loc, key, err_program());
    if (e->given && e->origin == origin)
        die_input("%s: key '%s': given twice (first at %s %d)", loc, key,
                  origin == FROM_ARG ? "argument" : "line", e->line);
    if (!e->used) { /* another program's key in a shared file: kept, as
                       text, for nothing here reads it */
        free(e->text);
        e->text = xstrdup(text);
    } else {
        const char *why = set_value(e, text, buf, sizeof buf);
        if (why)
            die_input("%s: key '%s' = '%s': %s", loc, key, text, why);
    }
    e->given = 1;
    e->origin = origin;
    e->line = line;
}

static void read_file(struct params *p, const char *file)
{
    const char *why = input_refusal(file);
    if (why)
        die_input("%s: %s", file, why);
    FILE *fp = reading = fopen(file, "r");
    if (!fp)
        die_input("%s: cannot open: %s", file, strerror(errno));
    inputs_note(file, fileno(fp));
    p->file = xstrdup(file);
    p->hash = TEXT_HASH_START;
    ssize_t len;
    for (int n = 1; (len = getline(&line, &line_cap, fp)) != -1; n++) {
        if (memchr(line, '\0', (size_t)len))
            die_input("%s:%d: binary data in a parameter file", file, n);
        p->hash = text_hash(p->hash, line, (size_t)len);
        char *hash_mark = strchr(line, '#');
        if (hash_mark)
            *hash_mark = '\0';
        char *item = trim(n == 1 ? skip_bom(line) : line);
        if (*item)
            assign(p, item, FROM_FILE, n);
    }
    if (ferror(fp))
        die_input("%s: read error: %s", file, strerror(errno));
    fclose(fp);
    reading = NULL;
}

struct params *params_read(const struct par_use *use, int nuse,
                           const char *file, int nargs, char *const *args)
{
    if (reading)
        fclose(reading);
    reading = NULL;
    params_free(building);
    struct params *p = building = xmalloc(sizeof *p);
    *p = (struct params){.e = xmalloc(vocabulary_size * sizeof *p->e)};
    for (int i = 0; i < vocabulary_size; i++)
        p->e[i] = (struct entry){.def = &vocabulary[i]};
    for (int i = 0; i < nuse; i++)
        entry_of(p, use[i].key)->used = 1;
    if (file)
        read_file(p, file);
    for (int i = 0; i < nargs; i++) {
        size_t n = strlen(args[i]) + 1;
        if (n > line_cap) {
            line = xrealloc(line, n);
            line_cap = n;
        }
        assign(p, strcpy(line, args[i]), FROM_ARG, i + 1);
    }
    for (int i = 0; i < nuse; i++) {
        struct entry *e = entry_of(p, use[i].key);
        if (e->given)
            continue;
        if (use[i].fallback == PAR_REQUIRED)
            die_input("%s: required key '%s' (%s) is missing",
                      file ? file : "command line", e->def->key, e->def->doc);
        if (use[i].fallback == PAR_OPTIONAL)
            continue;
        char buf[160];
        const char *why = set_value(e, use[i].fallback, buf, sizeof buf);
        if (why)
            die_runtime("internal: default %s = %s: %s", e->def->key,
                        use[i].fallback, why);
        e->given = 1;
        e->origin = FROM_DEFAULT;
    }
    building = NULL;
    return p;
}

void params_free(struct params *p)
{
    if (!p)
        return;
    for (int i = 0; i < vocabulary_size; i++) {
        free(p->e[i].text);
        free(p->e[i].list);
        free(p->e[i].how);
    }
    free(p->e);
    free(p->file);
    free(p);
}

/* A value the program reads must be one it declared and one that is set. */
static const struct entry *used(const struct params *p, const char *key)
{
    const struct entry *e = entry_of(p, key);
    if (!e->used)
        die_runtime("internal: %s reads '%s' without declaring it",
                    err_program(), key);
    if (!e->given)
        die_runtime("internal: '%s' read but not set (test par_has)", key);
    return e;
}

int par_has(const struct params *p, const char *key)
{
    return entry_of(p, key)->given;
}

double par_real(const struct params *p, const char *key)
{
    return used(p, key)->num;
}

long par_int(const struct params *p, const char *key)
{
    return (long)used(p, key)->num;
}

const char *par_word(const struct params *p, const char *key)
{
    return used(p, key)->text;
}

int par_list(const struct params *p, const char *key, const double **values)
{
    const struct entry *e = used(p, key);
    *values = e->list;
    return e->nlist;
}

void par_set_derived(struct params *p, const char *key, double value,
                     const char *how)
{
    struct entry *e = entry_of(p, key);
    char text[32];
    snprintf(text, sizeof text, "%.17g", value);
    free(e->text);
    free(e->how);
    e->text = xstrdup(text);
    e->how = xstrdup(how);
    e->num = value;
    e->given = 1;
    e->origin = FROM_DERIVED;
}

void par_die_missing(const struct params *p, const char *key,
                     const char *why)
{
    die_input("%s: required key '%s' is missing (%s)",
              p->file ? p->file : "command line", key, why);
}

void par_refuse_unused(const struct params *p, const char *why)
{
    for (int i = 0; i < vocabulary_size; i++) {
        const struct entry *e = &p->e[i];
        if (e->given && !e->used)
            die_input("%s:%d: key '%s': %s", p->file, e->line,
                      vocabulary[i].key, why);
    }
}

void par_die(const struct params *p, const char *key, const char *fmt, ...)
{
    const struct entry *e = entry_of(p, key);
    char loc[4200], msg[1024];
    par_where(p, e, loc, sizeof loc);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    die_input("%s: key '%s' = '%s': %s", loc, key, e->text ? e->text : "",
              msg);
}

long par_output_rows(const struct params *p)
{
    double t_end = par_real(p, "t_end"), dt = par_real(p, "dt_out");
    if (dt > t_end)
        par_die(p, "dt_out", "longer than t_end (%g)", t_end);
    /* the count as a double first: t_end / dt_out can pass any long */
    double intervals = grid_intervals(t_end, dt);
    if (intervals + 1 > par_real(p, "max_rows"))
        par_die(p, "dt_out", "t_end / dt_out gives %.3g rows, more than "
                             "max_rows = %ld: raise dt_out, or max_rows",
                intervals + 1, par_int(p, "max_rows"));
    return (long)intervals;
}

