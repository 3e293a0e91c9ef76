#ifndef CORE_VERSION_H
#define CORE_VERSION_H
/* `git describe` of the tree the programs were built from. */
const char *project_version(void);
#endif
