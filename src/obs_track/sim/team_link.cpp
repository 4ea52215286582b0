#include "obs_track/sim/team_link.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/sim/sample_count.hpp"

namespace obs_track {

TeamLink::TeamLink(const TeamLinkParams& p, const std::vector<std::vector<int>>& hears,
                   const std::vector<std::vector<int>>& follows, int states, double dt, std::uint64_t seed)
    : first_(samples_of(p.first_message, dt)),
      every_(std::max(1L, samples_of(p.period, dt))),
      latency_(samples_of(p.latency, dt)),
      draws_(seed) {
  for (std::size_t i = 0; i < hears.size(); ++i)
    for (int j : hears[i]) edges_.push_back({static_cast<int>(i), j, true, false});
  // A followed tracker's messages: the edge the hearer already has, or one of their own after
  // every fusion edge (so that the fusion's draws come first, in the same order).
  for (std::size_t i = 0; i < follows.size(); ++i) {
    for (int j : follows[i]) {
      auto same = std::find_if(edges_.begin(), edges_.end(),
                               [&](const TeamEdge& e) { return e.hearer == static_cast<int>(i) && e.sender == j; });
      if (same != edges_.end()) same->coordinates = true;
      else edges_.push_back({static_cast<int>(i), j, false, true});
    }
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    chains_.emplace_back(p.dropout_model, p.dropout, p.burst_length);
    chains_.back().start(draws_);
  }
  lost_.assign(edges_.size(), 0);
  const bool coordination = std::any_of(follows.begin(), follows.end(), [](const auto& f) { return !f.empty(); });
  const int values = states + states * (states + 1) / 2 + (coordination ? 2 : 0);
  bytes_ = kTeamMessageHeaderBytes + 8 * values;
  if (p.message_budget > 0.0 && bytes_ > p.message_budget) {
    floats_ = true;  // the schema refused a budget below the floats' size
    bytes_ = kTeamMessageHeaderBytes + 4 * values;
  }
}

const std::vector<char>& TeamLink::draw_losses() {
  for (std::size_t e = 0; e < edges_.size(); ++e) lost_[e] = chains_[e].lost(draws_.next()) ? 1 : 0;
  return lost_;
}

}  // namespace obs_track
