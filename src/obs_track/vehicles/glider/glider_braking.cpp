#include "obs_track/vehicles/glider/glider_braking.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <utility>

#include "obs_track/sim/rk4_step.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/settled_glide_cache.hpp"

namespace obs_track {

GliderBrakingRun simulate_glider_braking(const GliderParams& p, const GliderInput& glide, const GliderInput& brake,
                                         double horizon) {
  const Glider glider(p);
  std::unique_ptr<Plant> plant = glider.make_plant();
  const int n = glider.state_size();
  Eigen::VectorXd x(n);
  pack_glider_state(settled_glide(p, glide), x.data());
  if (p.actuators.slew_limits) pack_glider_actuators(glide, x.data());
  plant->hold(Eigen::Vector3d(brake.m0, brake.rp1, brake.delta));
  plant->begin_segment(0.0, x.data());

  auto inertial_velocity = [&](const Eigen::VectorXd& s) {
    const GliderState g = unpack_glider_state(s.data());
    return Eigen::Vector3d(g.rotation * g.velocity);
  };
  const Eigen::Vector3d v0 = inertial_velocity(x);
  GliderBrakingRun run{glide, brake, v0.norm(), 0.0, 0.0, false};
  const Eigen::Vector3d e = v0 / run.speed;

  const double h = 0.01;
  Rk4Workspace rk4(n);
  double along = run.speed;  // e . (R v)
  const long steps = std::lround(horizon / h);
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * h;
    rk4_step(*plant, t, h, x, rk4);
    const double next = e.dot(inertial_velocity(x));
    if (next <= 0.0) {
      // The zero crossing inside the step, by linear interpolation of the speed along e.
      const double f = along / (along - next);
      run.distance += 0.5 * along * f * h;
      run.time = t + f * h;
      run.stopped = true;
      return run;
    }
    run.distance += 0.5 * (along + next) * h;
    along = next;
  }
  run.time = horizon;
  return run;
}

std::vector<GliderBrakingRun> glider_braking_runs(const GliderParams& p) {
  std::vector<GliderBrakingRun> runs;
  for (const double m0 : {0.03, -0.03, 0.06, -0.06, p.m0_max, -p.m0_max}) {
    const GliderInput glide{m0, m0 / 6.0, 0.0};
    const double sign = m0 > 0.0 ? 1.0 : -1.0;
    for (const double delta : {0.0, p.delta_max})
      runs.push_back(simulate_glider_braking(p, glide, {-sign * p.m0_max, -sign * p.rp1_max, delta}));
  }
  return runs;
}

namespace {

double measure(const GliderParams& p) {
  const std::vector<GliderBrakingRun> runs = glider_braking_runs(p);
  double worst = std::numeric_limits<double>::infinity();
  // Runs come in pairs per glide (tail 0, tail at its limit): the better of each pair counts.
  for (std::size_t i = 0; i + 1 < runs.size(); i += 2)
    worst = std::min(worst, std::max(runs[i].deceleration(), runs[i + 1].deceleration()));
  return worst;
}

std::mutex cache_mutex;
std::deque<std::pair<GliderParams, double>> cache;

}  // namespace

double glider_braking_deceleration(const GliderParams& p) {
  {
    const std::lock_guard<std::mutex> guard(cache_mutex);
    for (const auto& [params, a] : cache)
      if (params == p) return a;
  }
  const double a = measure(p);
  const std::lock_guard<std::mutex> guard(cache_mutex);
  cache.emplace_back(p, a);
  if (cache.size() > 8) cache.pop_front();
  return a;
}

}  // namespace obs_track
