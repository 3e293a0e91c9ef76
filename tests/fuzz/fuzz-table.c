/* libFuzzer target: the data-file reader (solvers/core/table.c) and the
 * uniform-step check on arbitrary bytes.  A malformed file must end in an
 * input error, never a crash, a sanitizer report or a hang. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "core/err.h"
#include "core/table.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char path[64];
    if (!path[0]) {
        snprintf(path, sizeof path, "/tmp/fuzz-table-%d.dat", (int)getpid());
        err_set_program("fuzz-table");
    }
    FILE *fp = fopen(path, "wb");
    if (!fp)
        abort();
    fwrite(data, 1, size, fp);
    fclose(fp);
    /* static: it must survive the longjmp of a failed step check */
    static struct table *t;
    jmp_buf back;
    if (setjmp(back) == 0) {
        err_recover_at(&back);
        t = table_read(path);
        table_uniform_step(t, 0);
    }
    err_recover_at(NULL);
    table_free(t);
    t = NULL;
    return 0;
}
