#pragma once
// A barrier on the estimator's error covariance (the paper's future work): keep the position
// block bounded, h = c_max - trace(P_pos) >= 0.
//
// Choice: the trace rather than lambda_max. Both bound the same thing (lambda_max <= trace <=
// 2 lambda_max for the 2x2 block), but the trace is smooth everywhere while lambda_max has a
// kink where the two eigenvalues meet, which an orbiting tracker crosses; a barrier needs
// the derivative.
//
// The estimator supplies how its covariance evolves (estimation/covariance_model.hpp): the
// rates of g = -trace(P_pos) up to its relative degree r along the vehicle's relative motion,
// the last in the input. The barrier is then h = c_max + g, enforced as the exponential CBF
// with an r-fold pole at -lambda (`rate`):
//   sum_k binom(r, k) lambda^(r-k) h^(k) >= 0,
// i.e. h'' + 2 lambda h' + lambda^2 h for the unicycle's EKF (r = 2) and
// h''' + 3 lambda h'' + 3 lambda^2 h' + lambda^3 h for the glider's (r = 3). When the initial
// covariance already violates the bound, the condition pulls h back toward it at that rate.

#include <memory>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/covariance_barrier_params.hpp"
#include "obs_track/estimation/covariance_model.hpp"

namespace obs_track {

class CovarianceBarrier final : public Barrier {
 public:
  CovarianceBarrier(std::shared_ptr<const CovarianceModel> model, double trace_max, double rate,
                    BarrierSoftness softness);
  const char* name() const override { return "covariance"; }
  BarrierCondition condition(const BarrierContext& context) const override;

 private:
  std::shared_ptr<const CovarianceModel> model_;
  double trace_max_;
  double rate_;
};

}  // namespace obs_track
