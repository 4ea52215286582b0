#pragma once
// How ranges reach the estimator (ranging section), declared once: an acoustic modem ranges
// every few seconds, not at every control sample; its pings jitter, drop (alone or in bursts),
// arrive late, and some come back off a multipath. The range's Gaussian noise is still drawn at
// every sample, and the link's own randomness comes from a stream of its own, drawn the same way
// at every ping whatever the settings and the controller (sim/range_link.hpp). The defaults, a
// range at every sample delivered at once and clean, are the paper's.

#include <array>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

enum class DropoutModel { independent, bursty };
inline constexpr std::array kDropoutModels{DropoutModel::independent, DropoutModel::bursty};
constexpr const char* to_string(DropoutModel m) { return m == DropoutModel::independent ? "independent" : "bursty"; }

enum class OutlierModel { bias, uniform };
inline constexpr std::array kOutlierModels{OutlierModel::bias, OutlierModel::uniform};
constexpr const char* to_string(OutlierModel m) { return m == OutlierModel::bias ? "bias" : "uniform"; }

struct RangingParams {
  double period = 0.0;      // s; 0: every sample
  double first_ping = 0.0;  // s, the time of the first range
  double jitter = 0.0;      // s, each ping off its slot by a uniform draw in [-jitter, jitter]
  double dropout = 0.0;     // probability that a ping is lost
  DropoutModel dropout_model = DropoutModel::independent;
  double burst_length = 1.0;  // pings, the mean length of a run of losses (bursty)
  double delay = 0.0;         // s, from the ping to its arrival at the estimator
  double delay_spread = 0.0;  // s, a uniform extra delay in [0, delay_spread]
  double outlier = 0.0;       // probability that a ping returns off a multipath
  OutlierModel outlier_model = OutlierModel::bias;
  double outlier_bias = 20.0;   // m, the mean of the exponential excess path (bias)
  double outlier_reach = 1000.0;  // m, the modem's reach (uniform)
};

template <class Keys>
void declare_keys(Keys& keys, RangingParams& p) {
  keys.real("period", p.period, KeyRange::non_negative.at_most(1e4, "s: a range every three hours locates nothing"), "s",
            "time between pings (a whole number of simulation.dt); 0: a range at every sample");
  keys.real("first_ping", p.first_ping, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "the time of the first ping (a whole number of simulation.dt, within the run)");
  keys.real("jitter", p.jitter, KeyRange::non_negative.at_most(1e4, "s: as period"), "s",
            "each ping off its slot by a uniform draw in [-jitter, jitter], rounded to samples (below period / 2)");
  keys.real("dropout", p.dropout, KeyRange::unit_interval, "1", "probability that a ping is lost (the mean loss rate)");
  keys.choice("dropout_model", p.dropout_model, kDropoutModels,
              "independent (each ping lost alone) or bursty (a two-state Gilbert-Elliott chain over the pings with the "
              "loss rate `dropout` and mean burst length `burst_length`)");
  keys.real("burst_length", p.burst_length, KeyRange::between(1.0, 1e6, "pings: a burst longer than any run"), "pings",
            "mean length of a run of lost pings (bursty; at least 1)");
  keys.real("delay", p.delay, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "time from a ping to its arrival at the estimator, rounded to samples; the estimator re-processes its "
            "history from the ping's time");
  keys.real("delay_spread", p.delay_spread, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "a uniform extra delay in [0, delay_spread] per ping");
  keys.real("outlier", p.outlier, KeyRange::unit_interval, "1", "probability that a ping returns off a multipath");
  keys.choice("outlier_model", p.outlier_model, kOutlierModels,
              "bias (the true range plus an exponential excess path of mean outlier_bias) or uniform (a draw over "
              "[0, outlier_reach])");
  keys.real("outlier_bias", p.outlier_bias, KeyRange::positive.at_most(1e6, "m: a thousand kilometres"), "m",
            "mean excess path of a multipath return (bias)");
  keys.real("outlier_reach", p.outlier_reach, KeyRange::positive.at_most(1e6, "m: a thousand kilometres"), "m",
            "the modem's reach (uniform)");
}

}  // namespace obs_track
