#pragma once
// Ranges between trackers (docs/model/teams.md, "Ranges between trackers"): at the scheduled
// samples k0 + n kp every tracker that another ranges broadcasts a ranging message (its estimated
// position, covariance and depth, team_params.hpp); each tracker that ranges it measures the
// message's travel time. Per pair (ranger, ranged), in a fixed order: a loss draw by the pair's own
// chain (sim/loss_chain.hpp) and a Gaussian noise draw, at every scheduled sample whatever
// happens, from two streams of their own, so no draw depends on the controller or on a loss.

#include <cstdint>
#include <vector>

#include "obs_track/math/gaussian.hpp"
#include "obs_track/math/uniform_stream.hpp"
#include "obs_track/sim/loss_chain.hpp"
#include "obs_track/sim/team_params.hpp"

namespace obs_track {

// `ranger` measures its range to `ranged`.
struct TrackerRangePair {
  int ranger = 0, ranged = 0;
};

// One pair's draws at a scheduled sample.
struct TrackerRangeDraw {
  bool lost = false;
  double noise = 0.0;  // standard normal
};

class TrackerRanging {
 public:
  // `ranges_to[i]`: the trackers whose range tracker i measures.
  TrackerRanging(const TrackerRangeParams& params, const std::vector<std::vector<int>>& ranges_to, double dt,
                 std::uint64_t loss_seed, std::uint64_t noise_seed);

  bool any() const { return !pairs_.empty(); }
  bool scheduled(long k) const { return any() && k >= first_ && (k - first_) % every_ == 0; }
  const std::vector<TrackerRangePair>& pairs() const { return pairs_; }
  // The trackers that broadcast a ranging message at a scheduled sample (those another ranges).
  const std::vector<int>& senders() const { return senders_; }
  // At a scheduled sample: each pair's loss and noise (pairs() order).
  const std::vector<TrackerRangeDraw>& draw();

 private:
  long first_, every_;
  std::vector<TrackerRangePair> pairs_;
  std::vector<int> senders_;
  UniformStream losses_;
  GaussianStream noise_;
  std::vector<LossChain> chains_;
  std::vector<TrackerRangeDraw> draws_;
};

}  // namespace obs_track
