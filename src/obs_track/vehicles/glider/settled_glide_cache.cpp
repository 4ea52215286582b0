#include "obs_track/vehicles/glider/settled_glide_cache.hpp"

#include <deque>
#include <mutex>

namespace obs_track {

namespace {

struct Entry {
  GliderParams params;
  GliderInput input;
  double settle_time;
  GliderState state;

  bool matches(const GliderParams& p, const GliderInput& u, double t) const {
    return params == p && input.m0 == u.m0 && input.rp1 == u.rp1 && input.delta == u.delta && settle_time == t;
  }
};

constexpr std::size_t kEntries = 16;

std::mutex cache_mutex;
std::deque<Entry> cache;  // newest last

}  // namespace

GliderState settled_glide(const GliderParams& p, const GliderInput& u, double settle_time) {
  {
    const std::lock_guard<std::mutex> guard(cache_mutex);
    for (const Entry& e : cache)
      if (e.matches(p, u, settle_time)) return e.state;
  }
  // Computed outside the lock: two threads may both compute a new set at once (the same state),
  // but no run waits for another's settling.
  const GliderState state = settle_glider(p, u, settle_time);
  const std::lock_guard<std::mutex> guard(cache_mutex);
  for (const Entry& e : cache)
    if (e.matches(p, u, settle_time)) return state;
  cache.push_back({p, u, settle_time, state});
  if (cache.size() > kEntries) cache.pop_front();
  return state;
}

}  // namespace obs_track
