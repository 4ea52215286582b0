#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/covariance_barrier_part.hpp"

#include <stdexcept>

#include "obs_track/control/barriers/motion_condition.hpp"
#include "obs_track/estimation/estimator.hpp"

namespace obs_track {

CovarianceBarrier::CovarianceBarrier(std::shared_ptr<const CovarianceModel> model, double trace_max, double rate,
                                     BarrierSoftness softness)
    : Barrier(softness), model_(std::move(model)), trace_max_(trace_max), rate_(rate) {
  if (!model_) throw std::invalid_argument("covariance barrier: the estimator supplies no covariance model");
}

BarrierCondition CovarianceBarrier::condition(const BarrierContext& ctx) const {
  const TraceRates r = model_->rates(ctx.feedback, ctx.motion);
  const double h = trace_max_ + r.g[0];
  // drift + sum_{k < r} binom(r, k) lambda^(r-k) h^(k), highest k first.
  static constexpr double kBinomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  double drift = r.drift;
  for (int k = r.order - 1; k >= 0; --k) {
    double coefficient = kBinomial[r.order][k];
    for (int i = k; i < r.order; ++i) coefficient *= rate_;
    drift += coefficient * (k == 0 ? h : r.g[static_cast<std::size_t>(k)]);
  }
  BarrierCondition c = motion_condition(ctx.motion, h, drift, r.acceleration_weight);
  if (r.gain.size() != 0) c.gain += r.gain;
  return c;
}

std::unique_ptr<Barrier> CovarianceBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<CovarianceBarrier>(c.estimator ? c.estimator->covariance_model(c.dt) : nullptr, p.trace_max,
                                             p.rate, softness_of(p));
}

}  // namespace obs_track
