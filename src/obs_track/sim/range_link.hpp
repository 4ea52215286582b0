#pragma once
// The acoustic link between the range instrument and the estimator (docs/model/estimation.md,
// "Ranges as an acoustic link"): when each ping is sent, whether it is lost, when it arrives and
// whether it came back off a multipath. Everything counts samples, never accumulated times.
//
// Ping n is due at sample k0 + n kp (kp the period's samples) and sent at that sample plus a
// jitter of [-j, j] samples. At each ping the link draws, from its own stream and always in the
// same order (so that changing one setting does not shift the others' draws): the next ping's
// jitter, the loss, the delay, the multipath flag and the multipath range. A lost ping never
// arrives; a kept one arrives d samples later with the range measured at its sample, or, off a
// multipath, with the true range plus an exponential excess path (bias) or a uniform draw over
// the modem's reach (uniform). Bursty losses follow a two-state Gilbert-Elliott chain stepped
// once per ping: from a loss the next is lost with probability 1 - 1/L (mean burst L), and the
// chance of entering a burst is set so that the long-run loss rate is `dropout`.

#include <cstdint>
#include <vector>

#include "obs_track/math/uniform_stream.hpp"
#include "obs_track/sim/loss_chain.hpp"
#include "obs_track/sim/ranging_params.hpp"

namespace obs_track {

// A range that reaches the estimator: the sample it was measured at, and its value.
struct RangeArrival {
  long measured = 0;
  double range = 0.0;
};

// What the link did at a sample: a ping sent, lost, off a multipath.
struct PingEvent {
  bool sent = false, lost = false, multipath = false;
};

class RangeLink {
 public:
  RangeLink(const RangingParams& params, double dt, std::uint64_t seed);

  // At sample k: whether a ping is sent at k (then `measured_range`, the instrument's noisy range,
  // becomes a multipath return's when the ping is one, and `true_range` is what that return adds
  // its excess path to), and the ranges arriving at k, oldest measurement first, into `arrivals`.
  PingEvent at(long k, double true_range, double& measured_range, std::vector<RangeArrival>& arrivals);

  // The most samples a range can be late: 0 when every range arrives at its own sample.
  long max_delay() const { return max_delay_; }
  long pings() const { return pings_; }
  long dropped() const { return dropped_; }
  long outliers() const { return outliers_; }

 private:
  long jitter_draw();
  RangingParams p_;
  long first_, every_, jitter_, delay_, delay_spread_, max_delay_;
  UniformStream draws_;
  LossChain losses_;
  long next_slot_ = 0;   // the due sample of the next ping
  long next_ping_ = 0;   // its sample, jitter included
  std::vector<RangeArrival> pending_;  // in flight, by arrival sample (measured + its delay)
  std::vector<long> pending_arrival_;
  long pings_ = 0, dropped_ = 0, outliers_ = 0;
};

}  // namespace obs_track
