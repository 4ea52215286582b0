#pragma once
// The team_information barrier's parameters (filter.barriers.team_information), plain values: its class
// (team_information_barrier.hpp) and the tests name them without its part (team_information_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct TeamInformationBarrierParams {  // h = det(sum_k u_k u_k^T) / (N^2 / 4) - level, ahead
  bool enabled = false;
  double level = 0.5;              // the least share of the evenly spread team's information
  double horizon = 3.0;            // s
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
