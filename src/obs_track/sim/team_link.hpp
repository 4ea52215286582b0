#pragma once
// The team's acoustic link (docs/model/teams.md, "The link"): every tracker broadcasts at the
// scheduled samples k0 + n kp; each hearer's copy of a message is lost or kept by its own loss
// chain (sim/loss_chain.hpp), drawn at every scheduled sample for every edge in a fixed order
// whether or not the message is sent (event-triggered sending then shifts no other draw), and
// arrives `latency` samples later. Its size: an 8-byte header, then the estimate's mean and the
// upper triangle of its covariance, in doubles, or in floats when doubles exceed the budget.

#include <cstdint>
#include <vector>

#include "obs_track/math/uniform_stream.hpp"
#include "obs_track/sim/loss_chain.hpp"
#include "obs_track/sim/team_params.hpp"

namespace obs_track {

// One directed edge: `sender`'s messages to `hearer`, whose estimate the hearer fuses (`fuses`:
// the sender is in its `hears`) and whose path parameter it follows (`coordinates`: in its
// `follows`, when the coordination travels over the link).
struct TeamEdge {
  int hearer = 0, sender = 0;
  bool fuses = true, coordinates = false;
};

class TeamLink {
 public:
  // `hears[i]`: the trackers whose estimates tracker i fuses; `follows[i]`: those whose path
  // parameters it hears (empty unless the coordination travels over the link: a message then also
  // holds its sender's gamma and rate); `states`: the estimate's size. An edge for each pair, the
  // hears first: with no follows the edges and their draws are the fusion's alone.
  TeamLink(const TeamLinkParams& params, const std::vector<std::vector<int>>& hears,
           const std::vector<std::vector<int>>& follows, int states, double dt, std::uint64_t seed);

  bool scheduled(long k) const { return k >= first_ && (k - first_) % every_ == 0; }
  long latency() const { return latency_; }
  const std::vector<TeamEdge>& edges() const { return edges_; }
  // At a scheduled sample: whether each edge's copy is lost (edges() order). Draws once per edge.
  const std::vector<char>& draw_losses();
  // The bytes of one message, and whether its values go as floats.
  int message_bytes() const { return bytes_; }
  bool in_floats() const { return floats_; }

 private:
  long first_, every_, latency_;
  std::vector<TeamEdge> edges_;
  UniformStream draws_;
  std::vector<LossChain> chains_;
  std::vector<char> lost_;
  int bytes_ = 0;
  bool floats_ = false;
};

}  // namespace obs_track
