#pragma once
// Whether each message of an acoustic link is lost (docs/model/estimation.md, "Ranges as an
// acoustic link"): independently with probability `dropout`, or in bursts by a two-state
// Gilbert-Elliott chain stepped once per message. From a loss the next is lost with probability
// 1 - 1/L (mean burst L); the chance of entering a burst is set so that the long-run loss rate is
// `dropout`: enter = p / (L (1 - p)). The ranging link and the team's link each hold one per
// channel; the draws come from the link's own stream.

#include <algorithm>

#include "obs_track/math/uniform_stream.hpp"
#include "obs_track/sim/ranging_params.hpp"

namespace obs_track {

class LossChain {
 public:
  LossChain(DropoutModel model, double dropout, double burst_length)
      : bursty_(model == DropoutModel::bursty && dropout > 0.0), dropout_(dropout) {
    if (bursty_) {
      const double leave = 1.0 / burst_length;
      stay_in_burst_ = 1.0 - leave;
      enter_burst_ = dropout >= 1.0 ? 1.0 : std::min(1.0, dropout * leave / (1.0 - dropout));
    }
  }
  // The chain starts in its stationary distribution: one draw, for a bursty chain only.
  void start(UniformStream& draws) {
    if (bursty_) in_burst_ = draws.next() < dropout_;
  }
  // Whether the message whose loss draw is `u` (uniform in [0, 1)) is lost.
  bool lost(double u) {
    if (!bursty_) return u < dropout_;
    in_burst_ = u < (in_burst_ ? stay_in_burst_ : enter_burst_);
    return in_burst_;
  }

 private:
  bool bursty_;
  double dropout_;
  double enter_burst_ = 0.0, stay_in_burst_ = 0.0;
  bool in_burst_ = false;
};

}  // namespace obs_track
