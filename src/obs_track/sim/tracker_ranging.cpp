#include "obs_track/sim/tracker_ranging.hpp"

#include <algorithm>

#include "obs_track/sim/sample_count.hpp"

namespace obs_track {

TrackerRanging::TrackerRanging(const TrackerRangeParams& p, const std::vector<std::vector<int>>& ranges_to, double dt,
                               std::uint64_t loss_seed, std::uint64_t noise_seed)
    : first_(samples_of(p.first_range, dt)),
      every_(std::max(1L, samples_of(p.period, dt))),
      losses_(loss_seed),
      noise_(noise_seed) {
  for (std::size_t i = 0; i < ranges_to.size(); ++i)
    for (int j : ranges_to[i]) pairs_.push_back({static_cast<int>(i), j});
  for (const TrackerRangePair& pair : pairs_) {
    if (std::find(senders_.begin(), senders_.end(), pair.ranged) == senders_.end()) senders_.push_back(pair.ranged);
    chains_.emplace_back(p.dropout_model, p.dropout, p.burst_length);
    chains_.back().start(losses_);
  }
  std::sort(senders_.begin(), senders_.end());
  draws_.resize(pairs_.size());
}

const std::vector<TrackerRangeDraw>& TrackerRanging::draw() {
  for (std::size_t e = 0; e < pairs_.size(); ++e) {
    draws_[e].lost = chains_[e].lost(losses_.next());
    draws_[e].noise = noise_.next();
  }
  return draws_;
}

}  // namespace obs_track
