#include "obs_track/calibration/search.hpp"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>

namespace obs_track::calibration {

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::sbplx: return "sbplx";
    case Algorithm::bobyqa: return "bobyqa";
    case Algorithm::neldermead: return "neldermead";
  }
  return "?";
}

namespace {

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  switch (a) {
    case Algorithm::bobyqa: return nlopt::LN_BOBYQA;
    case Algorithm::neldermead: return nlopt::LN_NELDERMEAD;
    case Algorithm::sbplx: break;
  }
  return nlopt::LN_SBPLX;
}

struct Context {
  const std::function<double(const std::vector<double>&)>* objective;
  std::exception_ptr error;
  int evaluations = 0;
  std::vector<double> best;
  double best_value = 0;
  int max_evaluations = 0;
};

double trampoline(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Context*>(data);
  // NLopt's own count can overrun maxeval by a point on some methods: never evaluate more.
  if (c->evaluations >= c->max_evaluations) return c->best_value;
  std::vector<double> u(x, x + n);
  double value = 0;
  try {
    value = (*c->objective)(u);
  } catch (...) {
    c->error = std::current_exception();
    throw nlopt::forced_stop();
  }
  ++c->evaluations;
  if (c->evaluations == 1 || value < c->best_value) {
    c->best = u;
    c->best_value = value;
  }
  return value;
}

}  // namespace

SearchOutcome minimise(const std::vector<double>& start, const SearchSettings& settings,
                       const std::function<double(const std::vector<double>&)>& objective) {
  SearchOutcome out;
  if (start.empty()) {
    out.best_value = objective({});
    out.evaluations = 1;
    out.stop_reason = "no parameters";
    return out;
  }
  const unsigned n = static_cast<unsigned>(start.size());
  nlopt::opt opt(nlopt_algorithm(settings.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(std::vector<double>(n, settings.initial_step));
  opt.set_maxeval(settings.max_evaluations);
  opt.set_xtol_abs(std::vector<double>(n, settings.x_tolerance));
  Context context{&objective, nullptr, 0, {}, 0.0, settings.max_evaluations};
  opt.set_min_objective(trampoline, &context);
  std::vector<double> x = start;
  for (double& v : x) v = std::clamp(v, 0.0, 1.0);
  double value = 0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(x, value);
  } catch (const nlopt::forced_stop&) {
    if (context.error) std::rethrow_exception(context.error);
    result = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  }
  if (context.error) std::rethrow_exception(context.error);
  out.best_unit = context.best;
  out.best_value = context.best_value;
  out.evaluations = context.evaluations;
  switch (result) {
    case nlopt::MAXEVAL_REACHED: out.stop_reason = "max_evaluations"; break;
    case nlopt::XTOL_REACHED: out.stop_reason = "x_tolerance"; break;
    case nlopt::ROUNDOFF_LIMITED: out.stop_reason = "roundoff_limited"; break;
    default: out.stop_reason = "converged"; break;
  }
  if (context.evaluations >= settings.max_evaluations) out.stop_reason = "max_evaluations";
  return out;
}

}  // namespace obs_track::calibration
