#include "obs_track/calibration/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <system_error>

namespace obs_track::calibration {

const char* to_string(Scale scale) { return scale == Scale::log ? "log" : "linear"; }

std::string exact_number(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);  // the shortest text that reads back exactly
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string bounds_problem(const Parameter& p) {
  if (!std::isfinite(p.min) || !std::isfinite(p.max)) return "expected finite bounds";
  if (!(p.min < p.max))
    return "expected min < max, got min " + exact_number(p.min) + " and max " + exact_number(p.max);
  if (p.scale == Scale::log && !(p.min > 0.0))
    return "expected min > 0 on a log scale, got min " + exact_number(p.min);
  if (!(p.start >= p.min && p.start <= p.max))
    return "expected start within [min, max] = [" + exact_number(p.min) + ", " + exact_number(p.max) + "], got " +
           exact_number(p.start);
  return "";
}

double ParameterSpace::to_unit(std::size_t i, double value) const {
  const Parameter& p = parameters_[i];
  if (p.scale == Scale::log) return (std::log(value) - std::log(p.min)) / (std::log(p.max) - std::log(p.min));
  return (value - p.min) / (p.max - p.min);
}

double ParameterSpace::from_unit(std::size_t i, double u) const {
  const Parameter& p = parameters_[i];
  u = std::clamp(u, 0.0, 1.0);
  if (u == 0.0) return p.min;
  if (u == 1.0) return p.max;
  if (u == to_unit(i, p.start)) return p.start;
  const double v = p.scale == Scale::log ? std::exp(std::log(p.min) + u * (std::log(p.max) - std::log(p.min)))
                                         : p.min + u * (p.max - p.min);
  return std::clamp(v, p.min, p.max);
}

std::vector<double> ParameterSpace::unit_start() const {
  std::vector<double> u;
  for (std::size_t i = 0; i < size(); ++i) u.push_back(to_unit(i, parameters_[i].start));
  return u;
}

std::vector<double> ParameterSpace::start() const {
  std::vector<double> v;
  for (const Parameter& p : parameters_) v.push_back(p.start);
  return v;
}

std::string ParameterSpace::value_text(std::size_t i, double value) const {
  const Parameter& p = parameters_[i];
  if (p.factor_of.empty()) return exact_number(value);
  std::string text = "[";
  for (std::size_t k = 0; k < p.factor_of.size(); ++k) text += (k ? ", " : "") + exact_number(value * p.factor_of[k]);
  return text + "]";
}

std::string ParameterSpace::override_text(std::size_t i, double value) const {
  return parameters_[i].key + "=" + value_text(i, value);
}

std::vector<std::string> ParameterSpace::overrides(const std::vector<double>& values) const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(override_text(i, values[i]));
  return out;
}

}  // namespace obs_track::calibration
