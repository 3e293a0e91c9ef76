/* The command line every program shares:
 *
 *   PROGRAM [options] [PARAMFILE] [key=value ...]
 *
 * -o FILE (default standard output), -q (no progress), -h/--help,
 * --version.  Options are parsed here and nowhere else. */
#ifndef CORE_CLI_H
#define CORE_CLI_H

#include "params.h"

struct cli {
    const char *output; /* NULL: standard output */
    int quiet;
    struct params *par;
    /* Set by the caller before cli_parse when the program makes its
     * output's directory itself (atlas-plan); otherwise the directory must
     * exist and take a file, which cli_parse checks before any work. */
    int makes_output_dir;
};

/* synopsis: what the program computes, printed by --help above the
 * parameter list.  Exits 0 after --help, 2 on a bad command line or an
 * output that could not be written (an empty name, a directory that is
 * missing or does not take a file), before any work. */
void cli_parse(int argc, char **argv, const char *synopsis,
               const struct par_use *use, int nuse, struct cli *cli);

#endif
