#pragma once
// A second, estimator-independent measure of observability: the empirical observability
// Gramian (the method of emgr and pybounds) over a sliding window of the recorded run.
//
// For the window of `window` samples ending at sample k (fewer at the start of the run), the
// window's initial horizontal position is perturbed by +-epsilon along x and y (position is
// what range-only tracking cannot measure), the vehicle is re-simulated with the recorded
// inputs, and the outputs are differenced:
//   W_k = sum_j dY_j^T dY_j dt / (4 epsilon^2),  dY_j = [y_j(+eps e_x) - y_j(-eps e_x), same for e_y],
// a 2x2 matrix. Re-simulation is exact without integrating: neither vehicle's dynamics depend
// on its horizontal position (they are invariant to horizontal translation), so the perturbed
// run under the same inputs is the recorded one shifted by the perturbation, and
// y_j(delta) = measure(x_j + delta, target_j). (tests/sim/test_empirical_gramian.cpp checks this
// against an actual re-simulation of the unicycle.)
//
// The score is W's inverse condition number lambda_min / lambda_max (W is symmetric positive
// semi-definite, so its singular values are its eigenvalues), integrated over the run by the
// trapezoid rule: `obs_score_gramian_s`. Unlike the paper's score on O_p (an instantaneous
// test on the linearisation), W sums the range's sensitivities over the window, which for
// range are the line-of-sight directions: it is well conditioned when the line of sight turns
// within the window, which is what range-only localisation needs, however close the tracker is.

#include <Eigen/Core>
#include <vector>

#include "obs_track/math/observability.hpp"
#include "obs_track/sim/score_params.hpp"
#include "obs_track/sim/run_record.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

// The scenario's `scores` section sets both (ScoreParams, whose defaults these are).
struct EmpiricalGramianSettings {
  int window = ScoreParams{}.gramian_window;           // samples (2 s at 5 Hz)
  double epsilon = ScoreParams{}.gramian_perturbation;  // m, the perturbation of the window's initial position
};

// W over samples [first, last] of the record (inclusive).
Eigen::Matrix2d empirical_gramian(const Vehicle& vehicle, const TargetPath& target,
                                  const std::vector<SampleRecord>& samples, std::size_t first, std::size_t last,
                                  double dt, double epsilon);

// Room for one sample's term (the perturbed states, dY), kept from sample to sample.
struct GramianScratch {
  Eigen::VectorXd plus, minus;
  Eigen::MatrixXd dY;
};

// The score as the run goes: add() takes each sample in order and returns lambda_min /
// lambda_max of W for the window ending at it. Each sample's term dY^T dY dt is computed once
// (the window used to recompute all of its terms at every sample) and kept in a ring of the
// window's length; W is summed over the ring in sample order, oldest first, as
// empirical_gramian() sums it, so the score is bit-identical to it.
class EmpiricalGramianWindow {
 public:
  EmpiricalGramianWindow(const Vehicle& vehicle, const TargetPath& target, double dt,
                         const EmpiricalGramianSettings& settings);
  double add(const SampleRecord& sample);

 private:
  const Vehicle& vehicle_;
  const TargetPath& target_;
  double dt_, epsilon_;
  std::size_t window_;
  // Ring of the last `window_` terms. It grows as samples come: a window longer than the run
  // (allowed, up to the work limit) must not allocate for samples that never come.
  std::vector<Eigen::Matrix2d> terms_;
  std::size_t count_ = 0;
  GramianScratch scratch_;
};

// lambda_min / lambda_max of W for the window ending at each sample.
std::vector<double> empirical_gramian_inverse_condition(const Vehicle& vehicle, const TargetPath& target,
                                                        const std::vector<SampleRecord>& samples, double dt,
                                                        const EmpiricalGramianSettings& settings);

}  // namespace obs_track
