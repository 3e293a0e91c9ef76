#include "integrate.h"

#include <cvode/cvode.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <time.h>

#include "err.h"
#include "grid.h"

const char *const integrate_method_name[3] = {"rk8pd", "adams", "bdf"};

enum integrate_method integrate_method_named(const char *name)
{
    for (int i = 0; i < 3; i++)
        if (strcmp(name, integrate_method_name[i]) == 0)
            return (enum integrate_method)i;
    return METHOD_RK8PD;
}

/* The position of the mass in absolute terms (nm1 integrates s - s_e). */
static double position(const struct galerkin *g, const double *y)
{
    return g->model == MODEL_NM1 ? g->se + y[0] : y[0];
}

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static char why[1024];

static const char *left_beam(const struct galerkin *g, const double *y,
                             double t)
{
    snprintf(why, sizeof why,
             "the mass left the beam (s = %.6g) at t = %.9g: the motion is "
             "too large for the model; reduce s0 or vt0",
             position(g, y), t);
    return why;
}

static const char singular[] =
    ": the equations for the accelerations became singular (the beam's "
    "slope at the mass is too large for the model); reduce vt0 or s0 - se";
static const char too_much_work[] =
    ": more than max_steps steps in one output interval; raise max_steps, "
    "reduce dt_out or loosen rtol";

/* One integrator behind the output loop: advance y to tout. */
struct solver {
    struct galerkin *g;
    const struct integrate_opts *o;
    struct integrate_stats *st;
    double *y; /* the state the solver advances */
    /* rk8pd: the free trajectory (t, y, h) and the accepted point before
     * it (t_prev, y_prev), from which each output is stepped to */
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *driver; /* its step, control and evolve objects */
    gsl_odeiv2_step *output_step;
    double t, h, t_prev;
    double t_last; /* the last output time, where both solvers aim */
    double y_prev[2 * MODES_MAX + 2], f_prev[2 * MODES_MAX + 2];
    double y_out[2 * MODES_MAX + 2], y_err[2 * MODES_MAX + 2];
    int f_prev_known;
    /* CVODE */
    SUNContext sun;
    N_Vector ny, n_out; /* the free state; the output */
    SUNMatrix A;
    SUNLinearSolver LS;
    SUNNonlinearSolver NLS; /* adams: fixed-point iteration */
    void *mem;
};

/* ---------------------------------------------------------------- rk8pd */
static int gsl_rhs(double t, const double y[], double f[], void *data)
{
    (void)t;
    struct solver *s = data;
    s->st->rhs++;
    return galerkin_rhs(s->g, y, f) == 0 ? GSL_SUCCESS : GSL_EBADFUNC;
}

static const char *rk8pd_open(struct solver *s, const double *y0, double *y)
{
    int n = galerkin_size(s->g);
    gsl_set_error_handler_off();
    s->sys = (gsl_odeiv2_system){gsl_rhs, NULL, (size_t)n, s};
    s->h = 1e-3;
    s->driver = gsl_odeiv2_driver_alloc_standard_new(
        &s->sys, gsl_odeiv2_step_rk8pd, s->h, s->o->atol, s->o->rtol, 1, 0);
    s->output_step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, (size_t)n);
    if (!s->driver || !s->output_step)
        return "GSL allocation failed";
    memcpy(y, y0, n * sizeof *y0);
    s->y = y;
    s->t = s->t_prev = 0;
    memcpy(s->y_prev, y0, n * sizeof *y0);
    return NULL;
}

static const char *rk8pd_failed(struct solver *s, int status)
{
    snprintf(why, sizeof why, "rk8pd failed at t = %.9g with %s%s", s->t,
             gsl_strerror(status),
             status == GSL_EBADFUNC ? singular : ": loosen rtol or atol");
    return why;
}

/* The steps are free: the error control alone chooses them, up to the
 * last output time, so that the trajectory does not depend on dt_out.
 * The state at tout is one step, not kept, of the same method from the
 * accepted point before it; its error is that of a step no longer than
 * the accepted one.  *out points at it. */
static const char *rk8pd_advance(struct solver *s, double tout,
                                 const double **out)
{
    int n = galerkin_size(s->g);
    for (long k = 0; s->t < tout; k++) {
        if (s->o->max_steps && k >= s->o->max_steps) {
            snprintf(why, sizeof why, "rk8pd stopped at t = %.9g%s", s->t,
                     too_much_work);
            return why;
        }
        s->t_prev = s->t;
        memcpy(s->y_prev, s->y, n * sizeof *s->y);
        s->f_prev_known = 0;
        gsl_odeiv2_driver *d = s->driver;
        int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &s->sys, &s->t,
                                             s->t_last, &s->h, s->y);
        if (status != GSL_SUCCESS)
            return rk8pd_failed(s, status);
        double x = position(s->g, s->y);
        if (!(x > 0 && x < 1))
            return left_beam(s->g, s->y, s->t);
    }
    if (tout == s->t) {
        *out = s->y;
        return NULL;
    }
    if (!s->f_prev_known) {
        int status = gsl_rhs(s->t_prev, s->y_prev, s->f_prev, s);
        if (status != GSL_SUCCESS)
            return rk8pd_failed(s, status);
        s->f_prev_known = 1;
    }
    memcpy(s->y_out, s->y_prev, n * sizeof *s->y);
    gsl_odeiv2_step_reset(s->output_step);
    int status = gsl_odeiv2_step_apply(s->output_step, s->t_prev,
                                       tout - s->t_prev, s->y_out, s->y_err,
                                       s->f_prev, NULL, &s->sys);
    if (status != GSL_SUCCESS)
        return rk8pd_failed(s, status);
    *out = s->y_out;
    return NULL;
}

static void rk8pd_stats(struct solver *s)
{
    s->st->steps = (long)s->driver->e->count;
    s->st->error_fails = (long)s->driver->e->failed_steps;
}

static void rk8pd_close(struct solver *s)
{
    if (s->driver)
        gsl_odeiv2_driver_free(s->driver);
    if (s->output_step)
        gsl_odeiv2_step_free(s->output_step);
}

/* ---------------------------------------------------------------- CVODE */
static int cvode_rhs(realtype t, N_Vector y, N_Vector ydot, void *data)
{
    (void)t;
    return galerkin_rhs(data, NV_DATA_S(y), NV_DATA_S(ydot)) == 0 ? 0 : -1;
}

static int ends_of_beam(realtype t, N_Vector y, realtype *out, void *data)
{
    (void)t;
    double s = position(data, NV_DATA_S(y));
    out[0] = s;
    out[1] = 1 - s;
    return 0;
}

/* CVODE's own messages go here, so that ours is the one the user reads. */
static char cvode_message[512];
static void keep_message(int code, const char *module, const char *function,
                         char *msg, void *data)
{
    (void)code;
    (void)data;
    snprintf(cvode_message, sizeof cvode_message, "%s (%s): %s", function,
             module, msg);
}

/* The check_retval idiom of the SUNDIALS examples: every call checked,
 * one message naming it. */
#define CHECK(call)                                                          \
    do {                                                                     \
        int retval_ = (call);                                                \
        if (retval_ < 0) {                                                   \
            snprintf(why, sizeof why, "%s failed: %s", #call,                \
                     CVodeGetReturnFlagName(retval_));                       \
            return why;                                                      \
        }                                                                    \
    } while (0)
#define CHECK_PTR(p)                                                         \
    do {                                                                     \
        if (!(p)) {                                                          \
            snprintf(why, sizeof why, "SUNDIALS allocation failed: %s", #p); \
            return why;                                                      \
        }                                                                    \
    } while (0)

static const char *cvode_open(struct solver *s, const double *y0)
{
    int n = galerkin_size(s->g);
    const struct integrate_opts *o = s->o;
    cvode_message[0] = '\0';
    CHECK(SUNContext_Create(NULL, &s->sun));
    CHECK_PTR(s->ny = N_VNew_Serial(n, s->sun));
    CHECK_PTR(s->n_out = N_VNew_Serial(n, s->sun));
    s->t = 0;
    s->y = NV_DATA_S(s->ny);
    memcpy(s->y, y0, n * sizeof *y0);
    CHECK_PTR(s->mem = CVodeCreate(o->method == METHOD_BDF ? CV_BDF : CV_ADAMS,
                                   s->sun));
    CHECK(CVodeSetErrHandlerFn(s->mem, keep_message, NULL));
    CHECK(CVodeInit(s->mem, cvode_rhs, 0, s->ny));
    CHECK(CVodeSStolerances(s->mem, o->rtol, o->atol));
    CHECK(CVodeSetUserData(s->mem, s->g));
    CHECK(CVodeRootInit(s->mem, 2, ends_of_beam));
    /* Adams takes the fixed-point iteration that suits a nonstiff method:
     * Newton's dense Jacobian costs 2 N + 2 right-hand sides and a
     * factorisation, for steps that Adams' stability keeps short anyway
     * (at N = 32 it ran 1.8 times as long). */
    if (o->method == METHOD_ADAMS) {
        CHECK_PTR(s->NLS = SUNNonlinSol_FixedPoint(s->ny, 0, s->sun));
        CHECK(CVodeSetNonlinearSolver(s->mem, s->NLS));
        return NULL;
    }
    CHECK_PTR(s->A = SUNDenseMatrix(n, n, s->sun));
    CHECK_PTR(s->LS = SUNLinSol_Dense(s->ny, s->A, s->sun));
    CHECK(CVodeSetLinearSolver(s->mem, s->LS, s->A));
    return NULL;
}

static const char *cvode_failed(int flag, double t)
{
    snprintf(why, sizeof why, "CVODE failed at t = %.9g with %s%s%s%s", t,
             CVodeGetReturnFlagName(flag),
             flag == CV_TOO_MUCH_WORK ? too_much_work
             : flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE
                 ? ": repeated step failures; loosen rtol or atol"
             : flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR
                 ? singular
                 : "",
             cvode_message[0] ? "; CVODE says: " : "", cvode_message);
    return why;
}

/* Free steps (CV_ONE_STEP towards the last output time, which is all that
 * CVODE's first step size sees), and the state at tout from the step's
 * interpolating polynomial, of the method's order, as CV_NORMAL would
 * give it; so the trajectory does not depend on dt_out. */
static const char *cvode_advance(struct solver *s, double tout,
                                 const double **out)
{
    for (long k = 0; s->t < tout; k++) {
        if (s->o->max_steps && k >= s->o->max_steps)
            return cvode_failed(CV_TOO_MUCH_WORK, s->t);
        int flag = CVode(s->mem, s->t_last, s->ny, &s->t, CV_ONE_STEP);
        if (flag == CV_ROOT_RETURN)
            return left_beam(s->g, s->y, s->t);
        if (flag < 0)
            return cvode_failed(flag, s->t);
    }
    int flag = CVodeGetDky(s->mem, tout, 0, s->n_out);
    if (flag < 0)
        return cvode_failed(flag, tout);
    *out = NV_DATA_S(s->n_out);
    return NULL;
}

static const char *cvode_stats(struct solver *s)
{
    struct integrate_stats *st = s->st;
    CHECK(CVodeGetNumSteps(s->mem, &st->steps));
    CHECK(CVodeGetNumRhsEvals(s->mem, &st->rhs));
    if (s->LS) { /* no Jacobian in the fixed-point iteration */
        CHECK(CVodeGetNumJacEvals(s->mem, &st->jac));
        CHECK(CVodeGetNumLinSolvSetups(s->mem, &st->setups));
    }
    CHECK(CVodeGetNumErrTestFails(s->mem, &st->error_fails));
    CHECK(CVodeGetNumNonlinSolvIters(s->mem, &st->nonlin_iters));
    CHECK(CVodeGetNumNonlinSolvConvFails(s->mem, &st->nonlin_fails));
    CHECK(CVodeGetLastOrder(s->mem, &st->order));
    return NULL;
}

static void cvode_close(struct solver *s)
{
    CVodeFree(&s->mem);
    SUNNonlinSolFree(s->NLS);
    SUNLinSolFree(s->LS);
    SUNMatDestroy(s->A);
    N_VDestroy(s->ny);
    N_VDestroy(s->n_out);
    SUNContext_Free(&s->sun);
}

/* --------------------------------------------------------------- driver */
const char *galerkin_integrate(struct galerkin *g, const double *y0,
                               const struct integrate_opts *o,
                               integrate_row_fn *row, void *ctx,
                               struct integrate_stats *st)
{
    double y_rk[2 * MODES_MAX + 2];
    /* the callers bound the count (par_output_rows) */
    long outputs = (long)grid_intervals(o->t_end, o->dt_out);
    struct solver s = {.g = g, .o = o, .st = st,
                       .t_last = outputs * o->dt_out};
    int rk = o->method == METHOD_RK8PD;
    memset(st, 0, sizeof *st);
    const char *failed = rk ? rk8pd_open(&s, y0, y_rk) : cvode_open(&s, y0);

    if (!failed)
        row(ctx, 0, y0);
    double started = seconds(), reported = started;
    for (long i = 1; i <= outputs && !failed; i++) {
        double tout = i * o->dt_out;
        const double *y = NULL;
        failed = rk ? rk8pd_advance(&s, tout, &y) : cvode_advance(&s, tout, &y);
        if (failed)
            break;
        row(ctx, tout, y);
        if (o->progress && seconds() - reported > 2) {
            reported = seconds();
            fprintf(stderr, "%s: t = %.6g of %.6g (%.0f%%), %.0f s\n",
                    err_program(), tout, o->t_end, 100 * tout / o->t_end,
                    reported - started);
        }
    }
    if (!failed) {
        if (rk)
            rk8pd_stats(&s);
        else
            failed = cvode_stats(&s);
        st->mean_step = st->steps ? outputs * o->dt_out / st->steps : 0;
    }
    if (rk)
        rk8pd_close(&s);
    else
        cvode_close(&s);
    return failed;
}
