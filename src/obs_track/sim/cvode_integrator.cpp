#include "obs_track/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace obs_track {

struct CvodeIntegrator::Impl {
  OdeSystem& system;
  IntegratorParams params;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* cvode = nullptr;
  bool initialised = false;
  std::string last_message;  // CVODE's own error text, kept for our exception
  // The earliest time at which the right-hand side came back non-finite in this call, if it
  // did: CVODE only sees "recoverable failure" and retries, so its message alone would not say why.
  double nonfinite_rhs_at = std::numeric_limits<double>::quiet_NaN();

  Impl(OdeSystem& s, const IntegratorParams& p) : system(s), params(p) {}

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->system.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    for (int i = 0; i < self->system.size(); ++i) {
      if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) {
        if (!(self->nonfinite_rhs_at <= t)) self->nonfinite_rhs_at = t;  // NaN (none yet) or later
        return 1;  // recoverable: CVODE retries with a smaller step
      }
    }
    return 0;
  }

  static int events(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    static_cast<Impl*>(user)->system.events(t, N_VGetArrayPointer(y), g);
    return 0;
  }

  static void error_handler(int, const char* module, const char* function, char* msg, void* user) {
    static_cast<Impl*>(user)->last_message = std::string(module) + "." + function + ": " + msg;
  }

  std::string failure(int flag, const char* call) const {
    std::ostringstream os;
    os << "integrator failure in " << call << " (flag " << flag << ")";
    if (!last_message.empty()) os << ": " << last_message;
    if (!std::isnan(nonfinite_rhs_at)) {
      os.precision(10);
      os << " (the right-hand side was non-finite from t = " << nonfinite_rhs_at << " s)";
    }
    return os.str();
  }

  void check(int flag, const char* call, double t) {
    if (flag < 0) throw IntegrationError(failure(flag, call), t);
  }

  // A failed CVode call: the time and state it had reached (its last successful step), so the
  // report points at where the solution broke down rather than at the start of the sample.
  [[noreturn]] void fail_in_cvode(int flag, double t_start) {
    double reached = t_start;
    Eigen::VectorXd state;
    if (CVodeGetCurrentTime(cvode, &reached) == CV_SUCCESS) {
      N_Vector at = N_VClone(y);
      if (at && CVodeGetDky(cvode, reached, 0, at) == CV_SUCCESS) {
        state = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(at), system.size());
      }
      if (at) N_VDestroy(at);
    } else {
      reached = t_start;
    }
    throw IntegrationError(failure(flag, "CVode"), reached, std::move(state));
  }

  void create(double t0) {
    const int n = system.size();
    if (SUNContext_Create(nullptr, &context) != 0) throw IntegrationError("SUNContext_Create failed", t0);
    y = N_VNew_Serial(n, context);
    if (!y) throw IntegrationError("N_VNew_Serial failed", t0);
    const bool adams = params.method == IntegratorMethod::adams;
    cvode = CVodeCreate(adams ? CV_ADAMS : CV_BDF, context);
    if (!cvode) throw IntegrationError("CVodeCreate failed", t0);
    check(CVodeSetErrHandlerFn(cvode, error_handler, this), "CVodeSetErrHandlerFn", t0);
    check(CVodeInit(cvode, rhs, t0, y), "CVodeInit", t0);
    check(CVodeSetUserData(cvode, this), "CVodeSetUserData", t0);
    check(CVodeSStolerances(cvode, params.rtol, params.atol), "CVodeSStolerances", t0);
    check(CVodeSetMaxNumSteps(cvode, params.max_steps), "CVodeSetMaxNumSteps", t0);
    if (adams) {
      // Non-stiff: fixed-point iteration needs no Jacobian.
      nonlinear_solver = SUNNonlinSol_FixedPoint(y, 0, context);
      if (!nonlinear_solver) throw IntegrationError("SUNNonlinSol_FixedPoint failed", t0);
      check(CVodeSetNonlinearSolver(cvode, nonlinear_solver), "CVodeSetNonlinearSolver", t0);
    } else {
      jacobian = SUNDenseMatrix(n, n, context);
      linear_solver = SUNLinSol_Dense(y, jacobian, context);
      if (!jacobian || !linear_solver) throw IntegrationError("dense linear solver creation failed", t0);
      check(CVodeSetLinearSolver(cvode, linear_solver, jacobian), "CVodeSetLinearSolver", t0);
    }
    if (system.event_count() > 0)
      check(CVodeRootInit(cvode, system.event_count(), events), "CVodeRootInit", t0);
    initialised = true;
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorParams& params)
    : impl_(std::make_unique<Impl>(system, params)) {}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::advance(double t0, double t1, Eigen::VectorXd& x) {
  Impl& m = *impl_;
  const int n = m.system.size();
  if (!m.initialised) m.create(t0);
  double* y = N_VGetArrayPointer(m.y);
  std::copy(x.data(), x.data() + n, y);
  m.nonfinite_rhs_at = std::numeric_limits<double>::quiet_NaN();  // a retried step that then succeeded is no failure
  m.system.begin_segment(t0, y);

  double t = t0;
  std::vector<int> which(std::max(1, m.system.event_count()));
  // Each pass integrates to t1 or to the next event; an event switches the plant's mode and
  // restarts the method from the event time.
  for (int restarts = 0; t < t1; ++restarts) {
    if (restarts > 16) throw IntegrationError("more than 16 events within one sample", t);
    m.check(CVodeReInit(m.cvode, t, m.y), "CVodeReInit", t);
    m.check(CVodeSetStopTime(m.cvode, t1), "CVodeSetStopTime", t);
    double reached = t;
    const int flag = CVode(m.cvode, t1, m.y, &reached, CV_NORMAL);
    if (flag < 0) m.fail_in_cvode(flag, t);
    long nsteps = 0, nrhs = 0;
    m.check(CVodeGetNumSteps(m.cvode, &nsteps), "CVodeGetNumSteps", t);
    m.check(CVodeGetNumRhsEvals(m.cvode, &nrhs), "CVodeGetNumRhsEvals", t);
    stats_.steps += nsteps;
    stats_.rhs_evaluations += nrhs;
    t = reached;
    if (flag == CV_ROOT_RETURN) {
      m.check(CVodeGetRootInfo(m.cvode, which.data()), "CVodeGetRootInfo", t);
      m.system.on_event(t, y, which.data());
      ++stats_.events;
    } else {
      t = t1;  // CV_SUCCESS or CV_TSTOP_RETURN: the stop time was reached exactly
    }
  }
  m.system.end_segment(t1, y);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(y[i])) throw IntegrationError("integrator produced a non-finite state", t1);
  }
  std::copy(y, y + n, x.data());
}

}  // namespace obs_track
