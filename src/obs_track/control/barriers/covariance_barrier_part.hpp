#pragma once
// The EKF-covariance barrier as a registered part (barrier_registry.hpp): its parameters, keys
// and builder (covariance_barrier.cpp). It needs the estimator's covariance model.

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/covariance_barrier_params.hpp"

namespace obs_track {

struct CovarianceBarrierPart {
  using Params = CovarianceBarrierParams;
  static constexpr const char* description =
      "h = trace_max - trace(P_pos) of the EKF, exponential CBF on the continuous Riccati equation";
  static constexpr RangeBound range_bound = RangeBound::none;
  static constexpr VehicleCapability needs = VehicleCapability::covariance_model;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    k.boolean("enabled", p.enabled, "enforce this barrier");
    k.real("trace_max", p.trace_max, KeyRange::positive.at_most(1e8, "m^2: a std of 10 km"), "m^2",
           "bound on trace of the EKF's position covariance");
    k.real("rate", p.rate, barrier_bounds::kRate, "1/s", "repeated pole of the exponential CBF");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
