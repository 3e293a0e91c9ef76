#include "cli.h"

#include <errno.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "err.h"
#include "version.h"

static void usage(FILE *fp, const char *synopsis, const struct par_use *use,
                  int nuse)
{
    fprintf(fp,
            "usage: %s [-q] [-o FILE] [PARAMFILE] [key=value ...]\n\n%s\n\n"
            "Options:\n"
            "  -o FILE    write the data to FILE (default, and -o -: standard\n"
            "             output); a regular FILE is replaced only when complete\n"
            "  -q         no progress messages on standard error\n"
            "  -h, --help this text\n"
            "  --version  print the version\n",
            err_program(), synopsis);
    par_print_usage(fp, use, nuse);
}

void cli_parse(int argc, char **argv, const char *synopsis,
               const struct par_use *use, int nuse, struct cli *cli)
{
    err_set_program(argv[0]);
    const char *file = NULL;
    char **args = malloc((size_t)argc * sizeof *args);
    int nargs = 0, options = 1;
    if (!args)
        die_runtime("out of memory");
    cli->output = NULL;
    cli->quiet = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (options && strcmp(a, "--") == 0) {
            options = 0;
        } else if (options && (strcmp(a, "-h") == 0 ||
                               strcmp(a, "--help") == 0)) {
            usage(stdout, synopsis, use, nuse);
            exit(0);
        } else if (options && strcmp(a, "--version") == 0) {
            printf("%s %s\n", err_program(), project_version());
            exit(0);
        } else if (options && strcmp(a, "-q") == 0) {
            cli->quiet = 1;
        } else if (options && strcmp(a, "-o") == 0) {
            if (++i == argc || argv[i][0] == '\0')
                die_input("option -o needs a file name");
            cli->output = argv[i];
        } else if (options && a[0] == '-' && a[1] != '\0') {
            die_input("unknown option '%s' (see --help)", a);
        } else if (strchr(a, '=')) {
            args[nargs++] = argv[i];
        } else if (!file && nargs == 0) {
            file = a;
        } else {
            die_input("unexpected argument '%s': parameters are key=value "
                      "and the parameter file comes first", a);
        }
    }
    /* Where the output will go, checked before any work (even before the
     * parameters): its directory exists and takes a new file (out.c
     * writes a temporary beside it). */
    if (cli->output && strcmp(cli->output, "-") != 0 && !cli->makes_output_dir) {
        char *copy = strdup(cli->output);
        if (!copy)
            die_runtime("out of memory");
        const char *dir = dirname(copy);
        if (access(dir, W_OK | X_OK) != 0)
            die_input("-o %s: its directory %s cannot take a file: %s",
                      cli->output, dir, strerror(errno));
        free(copy);
    }
    cli->par = params_read(use, nuse, file, nargs, args);
    free(args);
}
