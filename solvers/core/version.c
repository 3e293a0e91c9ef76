#include "version.h"

#ifndef PROJECT_VERSION
#define PROJECT_VERSION "unknown"
#endif

const char *project_version(void) { return PROJECT_VERSION; }
