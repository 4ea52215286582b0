#pragma once
// Which finite numbers a scenario key takes (NaN and infinities never): an interval, closed or
// open at each end, and why its bounds are where they are. Declared beside the parts' parameter
// structs (no YAML here); io/map_reader.hpp checks a value against it, and the reference
// (`obs_track keys`, docs/reference/scenario-keys.md) prints it.
//
// Each key's range comes from what the key means (a probability in [0, 1], a distance that is
// not negative) and from what the models and numerics can do with it (a gain of 1e6 makes the
// closed loop stiffer than any sample period resolves, a tolerance below double precision is
// never met). The bounds are generous: every bundled scenario and sweep is far inside them.
// Where no tighter bound is argued, a magnitude of at most kMaxMagnitude applies.

#include <string>

namespace obs_track {

// No scenario value needs more than this (the largest in the paper are tens of metres and
// seconds); the models multiply values together (det(O_p)^2 is a product of up to twelve range
// and speed factors), so 1e9 keeps every product far from double's overflow at 1.8e308
// (1e9^12 = 1e108), where a value of 1e30 already gives an infinity.
inline constexpr double kMaxMagnitude = 1e9;

struct KeyRange {
  double min = -kMaxMagnitude, max = kMaxMagnitude;
  bool min_open = false, max_open = false;
  const char* why = "";  // the reason for the bounds, "" for the bare magnitude bound

  // The four shapes most keys start from; each has the magnitude bound until narrowed.
  static const KeyRange any, positive, non_negative, unit_interval;

  // [lo, hi] with `why` saying where the bounds come from.
  static constexpr KeyRange between(double lo, double hi, const char* why) { return {lo, hi, false, false, why}; }
  // [-bound, bound].
  static constexpr KeyRange within(double bound, const char* why) { return {-bound, bound, false, false, why}; }

  // This range with its upper end at `upper` (closed), and the reason.
  constexpr KeyRange at_most(double upper, const char* reason) const {
    KeyRange r = *this;
    r.max = upper;
    r.max_open = false;
    r.why = reason;
    return r;
  }
  // This range with its lower end at `lower` (closed), and the reason: for tolerances and
  // perturbations that double precision cannot resolve below it.
  constexpr KeyRange at_least(double lower, const char* reason) const {
    KeyRange r = *this;
    r.min = lower;
    r.min_open = false;
    r.why = reason;
    return r;
  }
  // This range open at its upper end ([0, 1) from [0, 1]).
  constexpr KeyRange below(double upper, const char* reason) const {
    KeyRange r = at_most(upper, reason);
    r.max_open = true;
    return r;
  }

  constexpr bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  // Whether the upper end is only the magnitude bound (no bound of the key's own).
  constexpr bool magnitude_bound_only() const { return max == kMaxMagnitude && !max_open; }

  // " > 0", " >= 0", "" (any), " in [0, 1]", " in (0, 3600]", " in [-1e+06, 1e+06]": as in
  // "expected a number > 0" and "a list of 3 numbers in (0, 10]".
  std::string text() const;

  bool operator==(const KeyRange&) const = default;
};

inline constexpr KeyRange KeyRange::any{-kMaxMagnitude, kMaxMagnitude, false, false, ""};
inline constexpr KeyRange KeyRange::positive{0.0, kMaxMagnitude, true, false, ""};
inline constexpr KeyRange KeyRange::non_negative{0.0, kMaxMagnitude, false, false, ""};
inline constexpr KeyRange KeyRange::unit_interval{0.0, 1.0, false, false, ""};

}  // namespace obs_track
