#include "obs_track/sim/empirical_gramian.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

// One sample's term of W: dY^T dY dt with dY the outputs' differences of the +-epsilon
// perturbations of the horizontal position. empirical_gramian() adds these up, so the online
// score is bit-identical to its window sum (tests/sim/test_empirical_gramian.cpp). The
// perturbed states and dY live in `scratch`, reused from sample to sample: of the eleven
// allocations a term made, the four of the measurements are left (a third of its cost gone,
// the arithmetic unchanged).
Eigen::Matrix2d gramian_term(const Vehicle& vehicle, const TargetPath& target, const SampleRecord& s, double dt,
                             double epsilon, GramianScratch& scratch) {
  const TargetState tg = target.at(s.t);
  Eigen::MatrixXd& dY = scratch.dY;
  for (int axis = 0; axis < 2; ++axis) {
    scratch.plus = s.true_state;
    scratch.minus = s.true_state;
    scratch.plus[axis] += epsilon;
    scratch.minus[axis] -= epsilon;
    const Eigen::VectorXd y_plus = vehicle.measure(scratch.plus, tg), y_minus = vehicle.measure(scratch.minus, tg);
    if (axis == 0) dY.resize(y_plus.size(), 2);
    dY.col(axis) = y_plus - y_minus;
  }
  return dY.transpose() * dY * dt;
}

}  // namespace

EmpiricalGramianWindow::EmpiricalGramianWindow(const Vehicle& vehicle, const TargetPath& target, double dt,
                                               const EmpiricalGramianSettings& settings)
    : vehicle_(vehicle),
      target_(target),
      dt_(dt),
      epsilon_(settings.epsilon),
      window_(static_cast<std::size_t>(std::max(1, settings.window))) {}

double EmpiricalGramianWindow::add(const SampleRecord& sample) {
  const std::size_t n = window_;
  if (terms_.size() < n) {
    terms_.push_back(gramian_term(vehicle_, target_, sample, dt_, epsilon_, scratch_));  // count_ % n == count_ here
  } else {
    terms_[count_ % n] = gramian_term(vehicle_, target_, sample, dt_, epsilon_, scratch_);
  }
  ++count_;
  const std::size_t in_window = std::min(count_, n);
  Eigen::Matrix2d W = Eigen::Matrix2d::Zero();
  for (std::size_t j = count_ - in_window; j < count_; ++j) W += terms_[j % n];
  return inverse_condition_symmetric_2x2(W / (4.0 * epsilon_ * epsilon_));
}

Eigen::Matrix2d empirical_gramian(const Vehicle& vehicle, const TargetPath& target,
                                  const std::vector<SampleRecord>& samples, std::size_t first, std::size_t last,
                                  double dt, double epsilon) {
  Eigen::Matrix2d W = Eigen::Matrix2d::Zero();
  GramianScratch scratch;
  for (std::size_t j = first; j <= last; ++j) W += gramian_term(vehicle, target, samples[j], dt, epsilon, scratch);
  return W / (4.0 * epsilon * epsilon);
}

std::vector<double> empirical_gramian_inverse_condition(const Vehicle& vehicle, const TargetPath& target,
                                                        const std::vector<SampleRecord>& samples, double dt,
                                                        const EmpiricalGramianSettings& settings) {
  std::vector<double> out;
  out.reserve(samples.size());
  EmpiricalGramianWindow window(vehicle, target, dt, settings);
  for (const SampleRecord& s : samples) out.push_back(window.add(s));
  return out;
}

}  // namespace obs_track
