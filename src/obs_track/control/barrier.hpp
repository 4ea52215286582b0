#pragma once
// A control barrier function for the CBF filter (paper Eq. 17, generalised to several
// barriers): each barrier h(x) >= 0 states its condition at the current sample as
//
//   drift + gain . u + remainder(u) >= 0,   remainder(u) = u^T curvature u / 2,
//
// where drift collects everything that does not depend on the input: the drift part of the
// derivative and the class-K term (gamma h for a first-order barrier, Eq. 17; the lower-order
// terms of an exponential CBF for a relative-degree-2 barrier). gain is the affine part of the
// derivative in u, and remainder the non-affine part: zero (an empty curvature) for the
// unicycle, whose barriers are all affine in u; for the glider the tail angle enters through
// its drag, quadratically and exactly so (Eq. 22 with the model of docs/model/glider.md), so a quadratic form
// states it without approximation. The filters know barriers only through this interface:
// adding a barrier touches neither the loop nor the vehicles.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

// Hard barriers are constraints of the QP; a soft one gets a slack s >= 0 on its condition,
// drift + gain . u + s >= 0, paid for with penalty s^2 in the QP's objective (whose other
// term is ||u - u_nom||^2, in the inputs' units squared).
struct BarrierSoftness {
  bool soft = false;
  double penalty = 1e4;
};

struct BarrierCondition {
  double value = 0.0;  // h at the filter's state (the barrier holds when >= 0)
  double drift = 0.0;
  Eigen::VectorXd gain;
  Eigen::MatrixXd curvature;  // empty: the condition is affine in u

  bool affine() const { return curvature.size() == 0; }
  // The condition's left-hand side at u (>= 0 where it holds).
  double at(const Eigen::VectorXd& u) const {
    return drift + gain.dot(u) + (affine() ? 0.0 : 0.5 * u.dot(curvature * u));
  }
};

class Barrier {
 public:
  virtual ~Barrier() = default;
  // The barrier's name as it appears in column names: barrier_<name>_value, ...
  virtual const char* name() const = 0;
  virtual BarrierCondition condition(const Feedback& feedback) const = 0;
  // A safety barrier (min_range) outranks the observability ones: when the hard barriers
  // cannot all hold, the filter gives up observability first (multi_barrier_filter.hpp).
  virtual bool safety() const { return false; }
  const BarrierSoftness& softness() const { return softness_; }

 protected:
  explicit Barrier(BarrierSoftness softness) : softness_(softness) {}

 private:
  BarrierSoftness softness_;
};

using BarrierList = std::vector<std::unique_ptr<Barrier>>;

// The barriers' names in list order (a filter's barrier_names()).
inline std::vector<std::string> barrier_names(const BarrierList& barriers) {
  std::vector<std::string> names;
  for (const auto& b : barriers) names.emplace_back(b->name());
  return names;
}

}  // namespace obs_track
