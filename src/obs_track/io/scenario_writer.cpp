// scenario_to_yaml (declared in scenario_loader.hpp): the resolved scenario written back.
// Written by hand rather than with YAML::Emitter, for the layout (sections, flow lists) and the
// number format; the keys and their order are those of scenario_schema.cpp.

#include <charconv>
#include <array>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "obs_track/io/scenario_loader.hpp"

#ifndef OBS_TRACK_VERSION
#define OBS_TRACK_VERSION "unknown"
#endif

namespace obs_track::io {
namespace {

// The shortest text that reads back as the same double (0.2, not 0.20000000000000001).
std::string real(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  // Keep it a YAML float, not an integer, so the type is obvious to a reader.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string reals(std::span<const double> values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + real(values[i]);
  return text + "]";
}

// Double-quoted YAML, so any name (one reading like a number, or holding ": ") stays text.
std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A comment ends at the line's end: a control character in `text` (a newline in a path, say)
// would let the rest be read as YAML.
std::string one_line(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return out;
}

// Block-style YAML, one "key: value" per line, sections indented by two spaces.
class Writer {
 public:
  void line(std::string_view key, std::string_view value) {
    text_.append(2 * depth_, ' ').append(key).append(": ").append(value).append("\n");
  }
  void open(std::string_view key) {
    text_.append(2 * depth_, ' ').append(key).append(":\n");
    ++depth_;
  }
  void close() { --depth_; }
  void comment(std::string_view text) { text_.append("# ").append(one_line(text)).append("\n"); }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
  std::size_t depth_ = 0;
};

void write_vehicle(Writer& out, const Scenario& s) {
  out.open("vehicle");
  out.line("type", to_string(s.vehicle));
  switch (s.vehicle) {
    case VehicleKind::unicycle:
      out.line("speed_max", real(s.unicycle.speed_max));
      out.line("turn_rate_max", real(s.unicycle.turn_rate_max));
      out.line("accel_max", real(s.unicycle.accel_max));
      break;
  }
  out.close();
}

void write_target(Writer& out, const Scenario& s) {
  out.open("target");
  out.line("type", to_string(s.target));
  switch (s.target) {
    case TargetKind::figure8:
      out.line("amplitude_x", real(s.figure8.amplitude_x));
      out.line("amplitude_y", real(s.figure8.amplitude_y));
      out.line("period", real(s.figure8.period));
      out.line("center", reals(std::array{s.figure8.center_x, s.figure8.center_y}));
      break;
  }
  out.close();
}

void write_initial(Writer& out, const InitialConditions& initial) {
  out.open("initial");
  out.line("relative_position", reals(initial.relative_position));
  out.line("heading", real(initial.heading));
  out.line("speed", real(initial.speed));
  out.line("estimate_offset", reals(initial.estimate_offset));
  out.close();
}

void write_noise(Writer& out, const NoiseParams& noise) {
  out.open("noise");
  out.line("seed", std::to_string(noise.seed));
  out.line("range_std", real(noise.range_std));
  out.line("heading_std", real(noise.heading_std));
  out.line("speed_std", real(noise.speed_std));
  out.close();
}

void write_ekf(Writer& out, const EkfParams& ekf) {
  out.open("ekf");
  out.line("process_std", reals(ekf.process_std));
  out.line("initial_std", reals(ekf.initial_std));
  out.line("measurement_std", reals(ekf.measurement_std));
  out.close();
}

void write_controller(Writer& out, const Scenario& s) {
  out.open("controller");
  out.line("nominal", to_string(s.nominal));
  out.open("one_step_mpc");
  out.line("turn_rate_grid", std::to_string(s.one_step_mpc.turn_rate_grid));
  out.line("turn_rate_tolerance", real(s.one_step_mpc.turn_rate_tolerance));
  out.close();
  out.close();
}

void write_filter(Writer& out, const Scenario& s) {
  out.open("filter");
  out.line("type", to_string(s.filter));
  out.line("gamma", real(s.cbf.gamma));
  out.close();
}

void write_simulation(Writer& out, const SimulationParams& simulation) {
  out.open("simulation");
  out.line("duration", real(simulation.duration));
  out.line("dt", real(simulation.dt));
  out.close();
}

void write_integrator(Writer& out, const IntegratorParams& integrator) {
  out.open("integrator");
  out.line("method", to_string(integrator.method));
  out.line("rtol", real(integrator.rtol));
  out.line("atol", real(integrator.atol));
  out.line("max_steps", std::to_string(integrator.max_steps));
  out.close();
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  Writer out;
  out.comment("Resolved by obs_track " OBS_TRACK_VERSION ": every setting written out, so loading this file gives the same scenario.");
  if (!s.source_path.empty()) out.comment("From: " + s.source_path);
  out.line("schema_version", std::to_string(s.schema_version));
  out.line("name", quoted(s.name));
  write_vehicle(out, s);
  write_target(out, s);
  write_initial(out, s.initial);
  write_noise(out, s.noise);
  write_ekf(out, s.ekf);
  write_controller(out, s);
  write_filter(out, s);
  out.line("feedback", to_string(s.feedback));
  write_simulation(out, s.simulation);
  write_integrator(out, s.integrator);
  return out.take();
}

}  // namespace obs_track::io
