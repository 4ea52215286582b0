#pragma once
// The joint solve's settings (team.joint, control/joint_solve.hpp) and their keys, declared once.

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct JointSolveParams {
  // Each pair's separation is asked at this many times evenly over the horizon T (T/K, 2T/K, ...,
  // T) with the inputs held. One is the per-tracker barrier's form (at T alone), which two
  // trackers can meet while closing in between; too many puts rows so soon ahead that no input
  // reaches them (a vehicle commanded in acceleration moves u T^2 / 2 in T).
  int look_ahead_points = 4;
  // The penalty on a given-up row's slack, in units of its condition divided by its gain's norm.
  double fallback_penalty = 1e6;
};

template <class Keys>
void declare_keys(Keys& keys, JointSolveParams& p) {
  keys.integer("look_ahead_points", p.look_ahead_points, 1, 50, "-",
               "times over the separation's horizon at which each pair's distance is asked (1: at the horizon "
               "alone, the per-tracker form)");
  keys.real("fallback_penalty", p.fallback_penalty, KeyRange::positive.at_most(1e12, "1"), "1",
            "penalty on a given-up row's slack, in units of its condition over its gain's norm");
}

}  // namespace obs_track
