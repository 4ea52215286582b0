#include "obs_track/sim/communicated_target.hpp"

namespace obs_track {

CommunicatedTarget::CommunicatedTarget(const TargetLinkParams& p, double dt, std::uint64_t seed, const TargetPath& path)
    : link_(as_ranging(p), dt, seed),
      path_(path),
      dt_(dt),
      last_state_(path.at(0.0)),
      path_known_(p.period == 0.0 && p.dropout == 0.0 && p.delay == 0.0) {}

int CommunicatedTarget::at(long k) {
  double unused = 0.0;
  link_.at(k, 0.0, unused, arrivals_);
  for (const RangeArrival& a : arrivals_) {
    ++messages_;
    if (a.measured >= last_) {
      last_ = a.measured;
      last_state_ = path_.at(static_cast<double>(a.measured) * dt_);
    }
  }
  return static_cast<int>(arrivals_.size());
}

TargetState CommunicatedTarget::known(double t) const {
  if (path_known_) return path_.at(t);
  const double age = t - static_cast<double>(last_) * dt_;
  if (age == 0.0) return last_state_;
  TargetState s = last_state_;
  s.position = last_state_.position + age * last_state_.velocity;
  s.acceleration = Eigen::Vector2d::Zero();
  return s;
}

}  // namespace obs_track
