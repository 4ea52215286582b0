#include "obs_track/sim/empirical_gramian.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

Eigen::Matrix2d empirical_gramian(const Vehicle& vehicle, const TargetPath& target,
                                  const std::vector<SampleRecord>& samples, std::size_t first, std::size_t last,
                                  double dt, double epsilon) {
  Eigen::Matrix2d W = Eigen::Matrix2d::Zero();
  for (std::size_t j = first; j <= last; ++j) {
    const SampleRecord& s = samples[j];
    const TargetState tg = target.at(s.t);
    Eigen::MatrixXd dY;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::VectorXd plus = s.true_state, minus = s.true_state;
      plus[axis] += epsilon;
      minus[axis] -= epsilon;
      const Eigen::VectorXd d = vehicle.measure(plus, tg) - vehicle.measure(minus, tg);
      if (axis == 0) dY.resize(d.size(), 2);
      dY.col(axis) = d;
    }
    W += dY.transpose() * dY * dt;
  }
  return W / (4.0 * epsilon * epsilon);
}

std::vector<double> empirical_gramian_inverse_condition(const Vehicle& vehicle, const TargetPath& target,
                                                        const std::vector<SampleRecord>& samples, double dt,
                                                        const EmpiricalGramianSettings& settings) {
  std::vector<double> out;
  out.reserve(samples.size());
  const std::size_t n = static_cast<std::size_t>(std::max(1, settings.window));
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t first = k + 1 >= n ? k + 1 - n : 0;
    out.push_back(inverse_condition_symmetric_2x2(
        empirical_gramian(vehicle, target, samples, first, k, dt, settings.epsilon)));
  }
  return out;
}

}  // namespace obs_track
