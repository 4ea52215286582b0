#pragma once
// The settings a calibration varies: each a scenario key with bounds, searched on [0, 1] (the
// search's coordinate u), linearly or on a log scale between the bounds. A key that is a list
// (ekf.process_std, initial.estimate_offset) is varied as one scale factor on a base list:
// value * base[i] for each item, so its proportions stay as given.

#include <string>
#include <vector>

namespace obs_track::calibration {

enum class Scale { linear, log };
const char* to_string(Scale scale);

struct Parameter {
  std::string name;  // the log's column; default: the key
  std::string key;   // the scenario key, as --set takes it
  Scale scale = Scale::linear;
  double min = 0, max = 0;
  double start = 0;                // where the search begins (usually today's default)
  std::vector<double> factor_of;   // non-empty: the key is this list times the value
};

// What is wrong with a parameter's bounds ("" when nothing): min < max, both finite, min > 0
// on a log scale, min <= start <= max.
std::string bounds_problem(const Parameter& parameter);

// A double as the shortest text that reads back as the same double (std::to_chars): "0.2", "1e-05".
std::string exact_number(double value);

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // The parameters must have passed bounds_problem.
  explicit ParameterSpace(std::vector<Parameter> parameters) : parameters_(std::move(parameters)) {}

  std::size_t size() const { return parameters_.size(); }
  const std::vector<Parameter>& parameters() const { return parameters_; }

  // u in [0, 1] for a value within the bounds; linear in the value, or in its logarithm.
  double to_unit(std::size_t i, double value) const;
  // The value at u (clamped to [0, 1]); the bounds exactly at 0 and 1, and the start exactly at
  // to_unit(start), so that the search's first point is the start to the bit.
  double from_unit(std::size_t i, double u) const;
  std::vector<double> unit_start() const;
  std::vector<double> start() const;

  // "KEY=TEXT" for --set: "noise.range_std=0.2", "ekf.process_std=[0.003, 0.003, 0.01, 0.005]".
  std::string override_text(std::size_t i, double value) const;
  // The YAML text of the key's value alone ("0.2", "[0.003, ...]").
  std::string value_text(std::size_t i, double value) const;
  std::vector<std::string> overrides(const std::vector<double>& values) const;

 private:
  std::vector<Parameter> parameters_;
};

}  // namespace obs_track::calibration
