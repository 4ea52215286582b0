#include "obs_track/sim/range_link.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/sim/sample_count.hpp"

namespace obs_track {

RangeLink::RangeLink(const RangingParams& p, double dt, std::uint64_t seed)
    : p_(p),
      first_(samples_of(p.first_ping, dt)),
      every_(p.period > 0.0 ? std::max(1L, samples_of(p.period, dt)) : 1),
      jitter_(samples_of(p.jitter, dt)),
      delay_(samples_of(p.delay, dt)),
      delay_spread_(samples_of(p.delay_spread, dt)),
      max_delay_(delay_ + delay_spread_),
      draws_(seed),
      losses_(p.dropout_model, p.dropout, p.burst_length) {
  losses_.start(draws_);
  next_slot_ = first_;
  next_ping_ = std::max(0L, next_slot_ + jitter_draw());
}

long RangeLink::jitter_draw() {
  const double u = draws_.next();
  if (jitter_ == 0) return 0;
  return std::min(jitter_, static_cast<long>(std::floor(u * static_cast<double>(2 * jitter_ + 1))) - jitter_);
}

PingEvent RangeLink::at(long k, double true_range, double& measured_range, std::vector<RangeArrival>& arrivals) {
  arrivals.clear();
  PingEvent event;
  if (k == next_ping_) {
    ++pings_;
    event.sent = true;
    const double loss = draws_.next(), delay = draws_.next(), multipath = draws_.next(), excess = draws_.next();
    const bool lost = losses_.lost(loss);
    if (multipath < p_.outlier) {
      ++outliers_;
      event.multipath = true;
      measured_range = p_.outlier_model == OutlierModel::bias ? true_range - p_.outlier_bias * std::log1p(-excess)
                                                              : p_.outlier_reach * excess;
    }
    if (lost) {
      ++dropped_;
      event.lost = true;
    } else {
      const long d = delay_ + std::min(delay_spread_, static_cast<long>(std::floor(delay * static_cast<double>(delay_spread_ + 1))));
      pending_.push_back({k, measured_range});
      pending_arrival_.push_back(k + d);
    }
    next_slot_ += every_;
    next_ping_ = next_slot_ + jitter_draw();
  }
  for (std::size_t i = 0; i < pending_.size();) {
    if (pending_arrival_[i] == k) {
      arrivals.push_back(pending_[i]);
      pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(i));
      pending_arrival_.erase(pending_arrival_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  std::sort(arrivals.begin(), arrivals.end(), [](const RangeArrival& a, const RangeArrival& b) { return a.measured < b.measured; });
  return event;
}

}  // namespace obs_track
