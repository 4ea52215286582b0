#pragma once
// The target as the tracker knows it in the paper's problem when its position comes over an
// acoustic link (target_link): the last message that arrived, the target's true state at the
// sample it was sent, extrapolated at its velocity to the present (acceleration 0 while it is
// extrapolated). At the start the tracker knows the target's state at t = 0. With a message
// sent and delivered at every sample and none lost (the default) the tracker knows the target's
// path itself, as in the paper: the true target at any time, the next sample's included.

#include <cstdint>
#include <vector>

#include "obs_track/sim/range_link.hpp"
#include "obs_track/sim/target_link_params.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

class CommunicatedTarget {
 public:
  CommunicatedTarget(const TargetLinkParams& params, double dt, std::uint64_t seed, const TargetPath& path);

  // At sample k: takes the messages arriving now; returns how many did.
  int at(long k);
  // The known target at time t, from what has arrived by now (also for a time just ahead: the
  // prediction's next sample).
  TargetState known(double t) const;
  long messages() const { return messages_; }

 private:
  RangeLink link_;
  const TargetPath& path_;
  double dt_;
  std::vector<RangeArrival> arrivals_;
  long last_ = 0;           // the sample of the last message received
  TargetState last_state_;  // the target then
  long messages_ = 0;
  bool path_known_;
};

}  // namespace obs_track
