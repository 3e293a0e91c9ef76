/* Text input shared by the parameter and data readers: a leading UTF-8
 * byte-order mark is skipped, and a file is named in headers by its FNV-1a
 * hash. */
#ifndef CORE_TEXTIN_H
#define CORE_TEXTIN_H

#include <stddef.h>
#include <stdint.h>

/* Every reader's limit on what it opens: a regular file (not a directory,
 * a FIFO, which would block, or a device such as /dev/zero, which never
 * ends, however a link names it) of at most INPUT_MAX bytes. */
#define INPUT_MAX (UINT64_C(2) << 30)
/* NULL when path may be read, else why not ("not a regular file: a FIFO"). */
const char *input_refusal(const char *path);
/* line past a leading UTF-8 byte-order mark, which some editors write. */
char *skip_bom(char *line);
/* FNV-1a, 64 bits, of n bytes, continuing from h (TEXT_HASH_START first). */
#define TEXT_HASH_START UINT64_C(14695981039346656037)
uint64_t text_hash(uint64_t h, const char *s, size_t n);
/* The hash of a whole file: 1 and *hash, or 0 if it cannot be read. */
int file_hash(const char *path, unsigned long long *hash);

#endif
