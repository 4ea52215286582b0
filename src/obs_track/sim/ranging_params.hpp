#pragma once
// When the range reaches the estimator (ranging section), declared once: an acoustic modem
// ranges every few seconds, not at every control sample. The noise of the range is still drawn
// at every sample (the noise streams do not depend on the schedule's settings beyond which
// draws are used); the estimator updates on the range only at the schedule's samples
// (Estimator::update's MeasurementContext). The default, every sample, is the paper's.

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct RangingParams {
  double period = 0.0;      // s; 0: every sample
  double first_ping = 0.0;  // s, the time of the first range
};

template <class Keys>
void declare_keys(Keys& keys, RangingParams& p) {
  keys.real("period", p.period, KeyRange::non_negative.at_most(1e4, "s: a range every three hours locates nothing"), "s",
            "time between ranges (a whole number of simulation.dt); 0: a range at every sample");
  keys.real("first_ping", p.first_ping, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "the time of the first range (a whole number of simulation.dt, before simulation.duration)");
}

// Whether sample k carries a range: k >= k0 and (k - k0) a multiple of the period's samples, by
// integer counts (never by comparing accumulated times).
struct RangingSchedule {
  long first = 0, every = 1;
  RangingSchedule(const RangingParams& p, double dt)
      : first(static_cast<long>(p.first_ping / dt + 0.5)),
        every(p.period > 0.0 ? static_cast<long>(p.period / dt + 0.5) : 1) {}
  bool fresh(long k) const { return k >= first && (k - first) % every == 0; }
};

}  // namespace obs_track
