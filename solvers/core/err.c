#include "err.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

static const char *program = "?";
static jmp_buf *recover;
/* Fixed buffers, so the signal handler can unlink without touching
 * malloc: the temporaries of the outputs open now (a program may write
 * several at once: atlas-plan's plan beside its point files). */
enum { GUARDED_MAX = 8 };
static char guarded[GUARDED_MAX][4096];

static void remove_guarded(void)
{
    for (int i = 0; i < GUARDED_MAX; i++)
        if (guarded[i][0])
            unlink(guarded[i]);
    memset(guarded, 0, sizeof guarded);
}

static void on_signal(int sig)
{
    for (int i = 0; i < GUARDED_MAX; i++)
        if (guarded[i][0])
            unlink(guarded[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

void err_set_program(const char *name)
{
    const char *slash = strrchr(name, '/');
    program = slash ? slash + 1 : name;
    atexit(remove_guarded);
    /* Every GSL call's status is checked; none may abort the program. */
    gsl_set_error_handler_off();
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    signal(SIGPIPE, on_signal);
    signal(SIGQUIT, on_signal);
    /* and every other signal whose default is to end the process, where
     * nobody else handles it (libFuzzer times its runs with SIGALRM) */
    static const int ending[] = {SIGALRM, SIGUSR1,   SIGUSR2, SIGXCPU,
                                 SIGXFSZ, SIGVTALRM, SIGPROF};
    for (size_t i = 0; i < sizeof ending / sizeof ending[0]; i++) {
        struct sigaction now;
        if (sigaction(ending[i], NULL, &now) == 0 && now.sa_handler == SIG_DFL)
            signal(ending[i], on_signal);
    }
}

const char *err_program(void) { return program; }

void err_recover_at(jmp_buf *where) { recover = where; }

void err_guard_file(const char *tmp_path)
{
    if (strlen(tmp_path) >= sizeof guarded[0])
        die_input("output path too long: %s", tmp_path);
    for (int i = 0; i < GUARDED_MAX; i++)
        if (!guarded[i][0]) {
            strcpy(guarded[i], tmp_path);
            return;
        }
    die_runtime("more than %d outputs open at once", GUARDED_MAX);
}

void err_unguard_file(const char *tmp_path)
{
    for (int i = 0; i < GUARDED_MAX; i++)
        if (strcmp(guarded[i], tmp_path) == 0)
            guarded[i][0] = '\0';
}

static void vreport(const char *kind, const char *fmt, va_list ap)
{
    fflush(stdout);
    fprintf(stderr, "%s: %s", program, kind);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

/* The one way out on an error: to the fuzz targets' recovery point, or
 * exit with the status. */
static noreturn void leave(int status)
{
    if (recover)
        longjmp(*recover, status);
    exit(status);
}

void die_input(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("error: ", fmt, ap);
    va_end(ap);
    leave(EXIT_INPUT);
}

void die_runtime(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("error: ", fmt, ap);
    va_end(ap);
    leave(EXIT_RUNTIME);
}

void warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport("warning: ", fmt, ap);
    va_end(ap);
}
