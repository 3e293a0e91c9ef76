#include "integrate.h"

#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <time.h>

#include "err.h"

static int rhs(realtype t, N_Vector y, N_Vector ydot, void *data)
{
    (void)t;
    return galerkin_rhs(data, NV_DATA_S(y), NV_DATA_S(ydot)) == 0 ? 0 : -1;
}

/* The position of the mass in absolute terms (nm1 integrates s - s_e). */
static double position(const struct galerkin *g, const double *y)
{
    return g->model == MODEL_NM1 ? g->se + y[0] : y[0];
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

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* The check_retval idiom of the SUNDIALS examples: every call checked,
 * one message naming it. */
#define CHECK(call)                                                          \
    do {                                                                     \
        int retval_ = (call);                                                \
        if (retval_ < 0) {                                                   \
            snprintf(why, sizeof why, "%s failed: %s", #call,                \
                     CVodeGetReturnFlagName(retval_));                       \
            goto done;                                                       \
        }                                                                    \
    } while (0)
#define CHECK_PTR(p)                                                         \
    do {                                                                     \
        if (!(p)) {                                                          \
            snprintf(why, sizeof why, "SUNDIALS allocation failed: %s", #p); \
            goto done;                                                       \
        }                                                                    \
    } while (0)

const char *galerkin_integrate(struct galerkin *g, const double *y0,
                               const struct integrate_opts *o,
                               integrate_row_fn *row, void *ctx,
                               struct integrate_stats *st)
{
    static char why[1024];
    why[0] = '\0';
    cvode_message[0] = '\0';
    int n = galerkin_size(g);
    SUNContext sun = NULL;
    N_Vector y = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    memset(st, 0, sizeof *st);

    CHECK(SUNContext_Create(NULL, &sun));
    CHECK_PTR(y = N_VNew_Serial(n, sun));
    memcpy(NV_DATA_S(y), y0, n * sizeof *y0);
    CHECK_PTR(mem = CVodeCreate(o->bdf ? CV_BDF : CV_ADAMS, sun));
    CHECK(CVodeSetErrHandlerFn(mem, keep_message, NULL));
    CHECK(CVodeInit(mem, rhs, 0, y));
    CHECK(CVodeSStolerances(mem, o->rtol, o->atol));
    CHECK(CVodeSetUserData(mem, g));
    CHECK(CVodeSetMaxNumSteps(mem, o->max_steps));
    CHECK(CVodeRootInit(mem, 2, ends_of_beam));
    CHECK_PTR(A = SUNDenseMatrix(n, n, sun));
    CHECK_PTR(LS = SUNLinSol_Dense(y, A, sun));
    CHECK(CVodeSetLinearSolver(mem, LS, A));

    row(ctx, 0, y0);
    long outputs = (long)floor(o->t_end / o->dt_out * (1 + 1e-12));
    double started = seconds(), reported = started;
    for (long i = 1; i <= outputs; i++) {
        double tout = i * o->dt_out, t;
        int flag = CVode(mem, tout, y, &t, CV_NORMAL);
        if (flag == CV_ROOT_RETURN) {
            snprintf(why, sizeof why,
                     "the mass left the beam (s = %.6g) at t = %.9g: the "
                     "motion is too large for the model; reduce s0 or vt0",
                     position(g, NV_DATA_S(y)), t);
            goto done;
        }
        if (flag < 0) {
            snprintf(why, sizeof why, "CVODE failed at t = %.9g with %s%s%s%s",
                     t, CVodeGetReturnFlagName(flag),
                     flag == CV_TOO_MUCH_WORK
                         ? ": more than max_steps steps in one output "
                           "interval; raise max_steps, reduce dt_out or "
                           "loosen rtol"
                     : flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE
                         ? ": repeated step failures; loosen rtol or atol"
                     : flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR
                         ? ": the equations for the accelerations became "
                           "singular (the beam's slope at the mass is too "
                           "large for the model); reduce vt0 or s0 - se"
                         : "",
                     cvode_message[0] ? "; CVODE says: " : "", cvode_message);
            goto done;
        }
        row(ctx, tout, NV_DATA_S(y));
        if (o->progress && seconds() - reported > 2) {
            reported = seconds();
            fprintf(stderr, "%s: t = %.6g of %.6g (%.0f%%), %.0f s\n",
                    err_program(), tout, o->t_end, 100 * tout / o->t_end,
                    reported - started);
        }
    }

    CHECK(CVodeGetNumSteps(mem, &st->steps));
    CHECK(CVodeGetNumRhsEvals(mem, &st->rhs));
    CHECK(CVodeGetNumJacEvals(mem, &st->jac));
    CHECK(CVodeGetNumLinSolvSetups(mem, &st->setups));
    CHECK(CVodeGetNumErrTestFails(mem, &st->error_fails));
    CHECK(CVodeGetNumNonlinSolvIters(mem, &st->nonlin_iters));
    CHECK(CVodeGetNumNonlinSolvConvFails(mem, &st->nonlin_fails));
    CHECK(CVodeGetLastStep(mem, &st->last_step));
    CHECK(CVodeGetLastOrder(mem, &st->order));
    st->mean_step = st->steps ? outputs * o->dt_out / st->steps : 0;

done:
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&sun);
    return why[0] ? why : NULL;
}
