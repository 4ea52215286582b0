#include "obs_track/targets/meander.hpp"

#include <cmath>

namespace obs_track {

TargetState Meander::at(double t) const {
  const double w = p_.angular_rate;
  TargetState s;
  for (int i = 0; i < 2; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double a = w * t + p_.phase[k];
    s.position[i] = p_.start[k] + p_.drift[k] * t + p_.amplitude[k] * std::sin(a);
    s.velocity[i] = p_.drift[k] + p_.amplitude[k] * w * std::cos(a);
    s.acceleration[i] = -p_.amplitude[k] * w * w * std::sin(a);
  }
  s.depth = p_.depth;
  return s;
}

}  // namespace obs_track
