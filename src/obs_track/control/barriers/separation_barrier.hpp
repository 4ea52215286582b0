#pragma once
// The separation barrier (docs/model/barriers.md, "Team barriers"): a team's trackers keep a
// distance d from each other,
//
//   h_j = ||p - p_j||^2 - d^2 >= 0   for every other tracker j,
//
// shared between the two trackers of each pair, as reciprocal collision avoidance shares it.
// Over a horizon T, with displacements delta and delta_j, h_j becomes
//   h_j + 2 (p - p_j) . (delta - delta_j) + ||delta - delta_j||^2,
// whose last term is never negative. Each tracker answers for its own displacement, predicted
// with its input held (look_ahead.hpp):
//
//   c_j(u) = 2 (p - p_j) . delta(u) + h_j / 2 >= 0,
//
// so that, both doing so, h_j stays at least 0 over the horizon; standing still always meets it
// (at once for a vehicle commanded in speed). It holds only if the other trackers run it too.
// The pairs' conditions enter as one row, their smooth minimum m - log(sum_j exp(-k (c_j - m))) / k
// (m = min_j c_j, k = 10 / d^2), which lies below every c_j by at most log(N - 1) d^2 / 10:
// meeting it meets them all. It is linearised about the input and checked exactly there.
// Without other trackers (a tracker alone, which the schema refuses) there is nothing to keep:
// h = 0, always met.

#include <vector>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/separation_barrier_params.hpp"

namespace obs_track {

class SeparationBarrier final : public Barrier {
 public:
  SeparationBarrier(double distance, double horizon, BarrierSoftness softness)
      : Barrier(softness), distance_(distance), horizon_(horizon) {}
  const char* name() const override { return "separation"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  double value(const BarrierContext& context) const override;
  // A collision is worse than a poorer geometry: given up after the observability barriers.
  bool outranks_observability() const override { return true; }
  bool linearised() const override { return true; }
  ExactCheck exact(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  BarrierCondition condition_about(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  // Standing still: the input of the box nearest zero (for a vehicle commanded in speed, a stop,
  // which meets the condition wherever h >= 0).
  Eigen::VectorXd fallback_input(const BarrierContext& context) const override;
  std::optional<PairKeeping> pair_keeping() const override { return PairKeeping{distance_, horizon_}; }

 private:
  // The smooth minimum of the pairs' conditions ahead with u held.
  double ahead(const BarrierContext& context, const Eigen::VectorXd& u) const;
  static constexpr double kSharpness = 10.0;
  double distance_, horizon_;
  mutable std::vector<double> conditions_;  // storage kept from call to call
};

}  // namespace obs_track
