#include "obs_track/sim/measurement_history.hpp"

#include <stdexcept>

namespace obs_track {

MeasurementHistory::MeasurementHistory(long window) : samples_(static_cast<std::size_t>(window + 1)) {}

void MeasurementHistory::record(long k, const Estimator& before, const Eigen::VectorXd& y,
                                const MeasurementContext& context) {
  Sample& s = at(k);
  s.k = k;
  if (s.before) s.before->restore(before);
  else s.before = before.clone();
  s.y = y;
  s.context = context;
  s.steps.clear();
}

void MeasurementHistory::record_step(long k, Step step) {
  Sample& s = at(k);
  if (s.k != k) throw std::logic_error("MeasurementHistory: a step for a sample not recorded");
  s.steps.push_back(std::move(step));
}

void MeasurementHistory::record_prediction(long k, const Eigen::VectorXd& u, double dt, const TargetState& now,
                                           const TargetState& next) {
  Sample& s = at(k);
  s.u = u;
  s.dt = dt;
  s.now = now;
  s.next = next;
}

void MeasurementHistory::deliver(long j, Eigen::Index range_index, double range) {
  Sample& s = at(j);
  if (s.k != j) throw std::logic_error("MeasurementHistory: a range older than the window arrived");
  s.y[range_index] = range;
  s.context.range.fresh = true;
  s.just_delivered = true;
}

int MeasurementHistory::update(long from, long k, Estimator& estimator) {
  if (from < k) estimator.restore(*at(from).before);
  int rejected = 0;
  for (long j = from; j <= k; ++j) {
    Sample& s = at(j);
    if (j > from) s.before->restore(estimator);  // its earlier samples changed
    estimator.update(s.y, s.context);
    if (s.just_delivered) rejected += estimator.last_update().rejected ? 1 : 0;
    s.just_delivered = false;
    if (j == k) break;  // sample k's own steps come after this call
    for (const Step& step : s.steps) step(estimator);
    estimator.predict(s.u, s.dt, s.now, s.next);
  }
  return rejected;
}

}  // namespace obs_track
