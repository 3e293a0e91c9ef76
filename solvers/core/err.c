#include "err.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *program = "?";
static jmp_buf *recover;
/* A fixed buffer, so the signal handler can unlink without touching malloc. */
static char guarded[4096];

static void remove_guarded(void)
{
    if (guarded[0])
        unlink(guarded);
    guarded[0] = '\0';
}

static void on_signal(int sig)
{
    if (guarded[0])
        unlink(guarded);
    signal(sig, SIG_DFL);
    raise(sig);
}

void err_set_program(const char *name)
{
    const char *slash = strrchr(name, '/');
    program = slash ? slash + 1 : name;
    atexit(remove_guarded);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    signal(SIGPIPE, on_signal);
    signal(SIGQUIT, on_signal);
}

const char *err_program(void) { return program; }

void err_recover_at(jmp_buf *where) { recover = where; }

void err_guard_file(const char *tmp_path)
{
    if (!tmp_path) {
        guarded[0] = '\0';
        return;
    }
    if (strlen(tmp_path) >= sizeof guarded)
        die_input("output path too long: %s", tmp_path);
    strcpy(guarded, tmp_path);
}

static void vreport(const char *kind, const char *fmt, va_list ap)
{
    fflush(stdout);
    fprintf(stderr, "%s: %s", program, kind);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void die_input(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("error: ", fmt, ap);
    va_end(ap);
    if (recover)
        longjmp(*recover, EXIT_INPUT);
    exit(EXIT_INPUT);
}

void die_runtime(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("error: ", fmt, ap);
    va_end(ap);
    if (recover)
        longjmp(*recover, EXIT_RUNTIME);
    exit(EXIT_RUNTIME);
}

void warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("warning: ", fmt, ap);
    va_end(ap);
}
