/* Data files (solvers/core/out.c, table.c): written values read back to
 * the same bits, a NaN stops the program instead of reaching a file, and a
 * failed run leaves neither the file nor its temporary. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "core/err.h"
#include "core/out.h"
#include "core/params.h"
#include "core/table.h"

static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        n += e->d_name[0] != '.';
    if (d)
        closedir(d);
    return n;
}

static struct params *no_params(void)
{
    static const struct par_use use[] = {{"m", "1"}};
    return params_read(use, 1, NULL, 0, NULL);
}

int main(void)
{
    char dir[] = "/tmp/test-out-XXXXXX", path[64];
    if (!mkdtemp(dir))
        return 1;
    snprintf(path, sizeof path, "%s/x.dat", dir);
    err_set_program("test-out");

    /* round trip: %.17g and strtod give back every bit */
    const double values[] = {M_PI, -1e-300, 1.0 / 3, 6.02214076e23, 0.1,
                             -0.0, 4.9406564584124654e-324};
    int nv = sizeof values / sizeof values[0];
    struct out *o = out_open(path);
    struct params *p = no_params();
    out_begin(o, "test-out", p);
    params_free(p);
    out_columns(o, "v");
    for (int i = 0; i < nv; i++)
        out_row(o, 1, &values[i]);
    out_close(o);
    struct table *t = table_read(path);
    int same = t->nrow == nv;
    for (int i = 0; same && i < nv; i++)
        same = memcmp(&t->v[i], &values[i], sizeof(double)) == 0;
    check_true(same, "%d values written and read back bit for bit", nv);
    table_free(t);
    struct stat st;
    mode_t mask = umask(0);
    umask(mask);
    int found = stat(path, &st) == 0;
    check_true(found && (st.st_mode & 0777) == (0666 & ~mask),
               "the file's mode %o follows the umask %o", st.st_mode & 0777,
               mask);
    unlink(path);

    /* a NaN row: exit status 1, and nothing left in the directory */
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stderr);
        struct out *bad = out_open(path);
        out_columns(bad, "a b");
        out_row(bad, 2, (double[]){1, 2});
        out_row(bad, 2, (double[]){1, NAN});
        out_close(bad);
        _exit(0);
    }
    int status;
    waitpid(pid, &status, 0);
    check_true(WIFEXITED(status) && WEXITSTATUS(status) == 1,
               "a NaN row stops the program with status 1");
    check_true(entries(dir) == 0, "and leaves no file or temporary behind");
    rmdir(dir);
    return check_exit();
}
