#pragma once
// How the target's position reaches the tracker in the paper's problem (target_link section),
// declared once: the communicated target goes over the same kind of acoustic link as the ranges
// (sim/range_link.hpp): a message every `period`, lost with probability `dropout` (alone or in
// bursts), arriving `delay` later. Between messages the tracker extrapolates the last one at its
// velocity (docs/model/estimation.md, "The communicated target over the link"). The default, the
// true target at every sample, is the paper's.

#include "obs_track/sim/ranging_params.hpp"

namespace obs_track {

struct TargetLinkParams {
  double period = 0.0;  // s; 0: every sample
  double dropout = 0.0;
  DropoutModel dropout_model = DropoutModel::independent;
  double burst_length = 1.0;
  double delay = 0.0;  // s
};

template <class Keys>
void declare_keys(Keys& keys, TargetLinkParams& p) {
  keys.real("period", p.period, KeyRange::non_negative.at_most(1e4, "s: a message every three hours"), "s",
            "time between the target's messages (a whole number of simulation.dt); 0: at every sample");
  keys.real("dropout", p.dropout, KeyRange::unit_interval, "1", "probability that a message is lost");
  keys.choice("dropout_model", p.dropout_model, kDropoutModels,
              "independent or bursty (a Gilbert-Elliott chain, mean burst burst_length), as ranging.dropout_model");
  keys.real("burst_length", p.burst_length, KeyRange::between(1.0, 1e6, "messages: a burst longer than any run"),
            "messages", "mean length of a run of lost messages (bursty; at least 1)");
  keys.real("delay", p.delay, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "time from a message's sending to its arrival, rounded to samples");
}

// The link's settings as the range link takes them.
inline RangingParams as_ranging(const TargetLinkParams& p) {
  RangingParams r;
  r.period = p.period;
  r.dropout = p.dropout;
  r.dropout_model = p.dropout_model;
  r.burst_length = p.burst_length;
  r.delay = p.delay;
  return r;
}

}  // namespace obs_track
