#include "textin.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

const char *input_refusal(const char *path)
{
    static char why[128];
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(why, sizeof why, "cannot open: %s", strerror(errno));
        return why;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, sizeof why, "not a regular file: %s",
                 S_ISDIR(st.st_mode)    ? "a directory"
                 : S_ISFIFO(st.st_mode) ? "a FIFO"
                 : S_ISSOCK(st.st_mode) ? "a socket"
                                        : "a device");
        return why;
    }
    if ((uint64_t)st.st_size > INPUT_MAX) {
        snprintf(why, sizeof why, "larger than the %llu bytes a reader takes",
                 (unsigned long long)INPUT_MAX);
        return why;
    }
    return NULL;
}

char *skip_bom(char *line)
{
    return strncmp(line, "\xEF\xBB\xBF", 3) == 0 ? line + 3 : line;
}

uint64_t text_hash(uint64_t h, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 1099511628211u;
    return h;
}

int file_hash(const char *path, unsigned long long *hash)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return 0;
    uint64_t h = TEXT_HASH_START;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, fp)) > 0)
        h = text_hash(h, buf, n);
    int ok = !ferror(fp);
    fclose(fp);
    *hash = h;
    return ok;
}
