// scenario_to_yaml (declared in scenario_loader.hpp): the resolved scenario written back.
// Written by hand rather than with YAML::Emitter, for the layout (sections, flow lists) and the
// number format; the keys and their order are those of scenario_schema.cpp.

#include <charconv>
#include <filesystem>
#include <vector>
#include <array>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "obs_track/io/declared_keys.hpp"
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

std::string boolean(bool value) { return value ? "true" : "false"; }

// --- each section writes the keys of the scenario's vehicle only, as the schema reads them.

void write_unicycle(Writer& out, const UnicycleParams& p) {
  out.line("speed_max", real(p.speed_max));
  out.line("turn_rate_max", real(p.turn_rate_max));
  out.line("accel_max", real(p.accel_max));
}

void write_glider(Writer& out, const GliderParams& p) {
  out.line("g", real(p.g));
  out.line("rho", real(p.rho));
  out.line("mass", reals(p.mass));
  out.line("movable_mass", real(p.movable_mass));
  out.line("offset_mass", real(p.offset_mass));
  out.line("offset_mass_z", real(p.offset_mass_z));
  out.line("inertia", reals(p.inertia));
  out.line("rate_damping", reals(p.rate_damping));
  out.line("area", real(p.area));
  out.line("cd0", real(p.cd0));
  out.line("cd_alpha", real(p.cd_alpha));
  out.line("cd_delta", real(p.cd_delta));
  out.line("cfs_beta", real(p.cfs_beta));
  out.line("cfs_delta", real(p.cfs_delta));
  out.line("cl0", real(p.cl0));
  out.line("cl_alpha", real(p.cl_alpha));
  out.line("lift_cos_alpha", boolean(p.lift_cos_alpha));
  out.line("cm0", real(p.cm0));
  out.line("cmp_alpha", real(p.cmp_alpha));
  out.line("cmr_beta", real(p.cmr_beta));
  out.line("cmy_beta", real(p.cmy_beta));
  out.line("cmy_delta", real(p.cmy_delta));
  out.line("kq", reals(p.kq));
  out.line("m0_max", real(p.m0_max));
  out.line("rp1_max", real(p.rp1_max));
  out.line("delta_max", real(p.delta_max));
  out.open("actuators");
  out.line("slew_limits", boolean(p.actuators.slew_limits));
  out.line("pump_rate", real(p.actuators.pump_rate));
  out.line("mass_rate", real(p.actuators.mass_rate));
  out.line("tail_rate", real(p.actuators.tail_rate));
  out.line("gain", real(p.actuators.gain));
  out.close();
}

void write_vehicle(Writer& out, const Scenario& s) {
  out.open("vehicle");
  out.line("type", to_string(s.vehicle));
  switch (s.vehicle) {
    case VehicleKind::unicycle: write_unicycle(out, s.unicycle); break;
    case VehicleKind::glider: write_glider(out, s.glider); break;
  }
  out.close();
}

// Writes keys a part declares once (targets/): each as "key: value" in its own format.
struct KeyWriter {
  Writer& out;
  void real(const char* key, double v, KeyRange, const char*, const char*) { out.line(key, obs_track::io::real(v)); }
  template <std::size_t N>
  void reals(const char* key, const std::array<double, N>& v, KeyRange, const char*, const char*) {
    out.line(key, obs_track::io::reals(v));
  }
  void boolean(const char* key, bool v, const char*) { out.line(key, v ? "true" : "false"); }
  void text(const char* key, const std::string& v, const char*) { out.line(key, obs_track::io::quoted(std::string_view(v))); }
  void points(const char* key, const std::vector<std::array<double, 2>>& v, std::size_t, const char*, const char*) {
    std::string text = "[";
    for (std::size_t i = 0; i < v.size(); ++i) text += (i == 0 ? "" : ", ") + obs_track::io::reals(v[i]);
    out.line(key, text + "]");
  }
};

void write_target(Writer& out, const Scenario& s) {
  out.open("target");
  out.line("type", to_string(s.target.type));
  // The recorded track's file is written as the absolute path that was read, so that the
  // resolved scenario runs from anywhere.
  TargetSpec spec = s.target;
  if (spec.type == TargetKind::recorded && !spec.recorded.resolved.empty()) {
    spec.recorded.file = std::filesystem::absolute(spec.recorded.resolved).lexically_normal().string();
  }
  KeyWriter keys{out};
  declare_target_keys(keys, spec);
  out.close();
}

void write_initial(Writer& out, const Scenario& s) {
  out.open("initial");
  out.line("relative_position", reals(s.initial.relative_position));
  out.line("heading", real(s.initial.heading));
  switch (s.vehicle) {
    case VehicleKind::unicycle: out.line("speed", real(s.initial.speed)); break;
    case VehicleKind::glider:
      out.line("depth", real(s.glider_initial.depth));
      out.line("trim_m0", real(s.glider_initial.trim_m0));
      out.line("trim_rp1", real(s.glider_initial.trim_rp1));
      break;
  }
  out.line("estimate_offset", reals(s.initial.estimate_offset));
  out.close();
}

void write_noise(Writer& out, const Scenario& s) {
  out.open("noise");
  out.line("seed", std::to_string(s.noise.seed));
  switch (s.vehicle) {
    case VehicleKind::unicycle:
      out.line("range_std", real(s.noise.range_std));
      out.line("heading_std", real(s.noise.heading_std));
      out.line("speed_std", real(s.noise.speed_std));
      break;
    case VehicleKind::glider:
      out.line("range_std", real(s.glider_noise.range_std));
      out.line("depth_std", real(s.glider_noise.depth_std));
      out.line("attitude_std", real(s.glider_noise.attitude_std));
      out.line("velocity_std", real(s.glider_noise.velocity_std));
      out.line("rate_std", real(s.glider_noise.rate_std));
      break;
  }
  out.close();
}

void write_ekf(Writer& out, const Scenario& s) {
  out.open("ekf");
  switch (s.vehicle) {
    case VehicleKind::unicycle:
      out.line("process_std", reals(s.ekf.process_std));
      out.line("initial_std", reals(s.ekf.initial_std));
      out.line("measurement_std", reals(s.ekf.measurement_std));
      break;
    case VehicleKind::glider:
      out.line("process_std", real(s.glider_ekf.process_std));
      out.line("initial_std", real(s.glider_ekf.initial_std));
      out.line("range_std", real(s.glider_ekf.range_std));
      break;
  }
  out.close();
}

void write_one_step_mpc(Writer& out, const OneStepMpcParams& p) {
  out.open("one_step_mpc");
  out.line("turn_rate_grid", std::to_string(p.turn_rate_grid));
  out.line("turn_rate_tolerance", real(p.turn_rate_tolerance));
  out.close();
}

void write_observability_mpc(Writer& out, const ObservabilityMpcParams& p, VehicleKind vehicle) {
  out.open("observability_mpc");
  out.line("horizon", std::to_string(p.horizon));
  out.line("beta", real(p.beta));
  out.line("metric", to_string(p.metric));
  out.line("max_evaluations", std::to_string(p.max_evaluations));
  out.line("tolerance", real(p.tolerance));
  if (vehicle == VehicleKind::glider) out.line("prediction_step", real(p.prediction_step));
  out.close();
}

void write_backstepping(Writer& out, const BacksteppingParams& p) {
  out.open("backstepping");
  out.line("k_o", real(p.k_o));
  out.line("c", real(p.c));
  out.line("k_z", real(p.k_z));
  out.line("k_1", real(p.k_1));
  out.line("k_xi", real(p.k_xi));
  out.line("k_3", real(p.k_3));
  out.line("k_eta", real(p.k_eta));
  out.line("lookahead", real(p.lookahead));
  out.line("turn_gain", real(p.turn_gain));
  out.line("pitch_ref", real(p.pitch_ref));
  out.line("depth_top", real(p.depth_top));
  out.line("depth_bottom", real(p.depth_bottom));
  out.line("depth_rate", real(p.depth_rate));
  out.line("depth_reference", to_string(p.depth_reference));
  out.close();
}

void write_controller(Writer& out, const Scenario& s) {
  out.open("controller");
  out.line("nominal", to_string(s.nominal));
  switch (s.vehicle) {
    case VehicleKind::unicycle:
      write_one_step_mpc(out, s.one_step_mpc);
      write_observability_mpc(out, s.observability_mpc, s.vehicle);
      break;
    case VehicleKind::glider:
      write_backstepping(out, s.backstepping);
      write_observability_mpc(out, s.observability_mpc, s.vehicle);
      break;
  }
  out.close();
}

template <class Params>
void write_softness(Writer& out, const Params& p) {
  out.line("soft", boolean(p.soft));
  out.line("penalty", real(p.penalty));
}

void write_barriers(Writer& out, const BarrierParams& b, VehicleKind vehicle) {
  out.open("barriers");
  out.open("det_op");
  out.line("enabled", boolean(b.det_op.enabled));
  out.line("margin", real(b.det_op.margin));
  write_softness(out, b.det_op);
  if (vehicle == VehicleKind::glider) out.line("input", to_string(b.det_op.input));
  out.close();
  out.open("inverse_condition");
  out.line("enabled", boolean(b.inverse_condition.enabled));
  out.line("threshold", real(b.inverse_condition.threshold));
  write_softness(out, b.inverse_condition);
  out.close();
  out.open("covariance");
  out.line("enabled", boolean(b.covariance.enabled));
  out.line("trace_max", real(b.covariance.trace_max));
  out.line("rate", real(b.covariance.rate));
  write_softness(out, b.covariance);
  out.close();
  out.open("min_range");
  out.line("enabled", boolean(b.min_range.enabled));
  out.line("distance", real(b.min_range.distance));
  out.line("buffer", real(b.min_range.buffer));
  out.line("estimate_sigmas", real(b.min_range.estimate_sigmas));
  out.line("rate", real(b.min_range.rate));
  write_softness(out, b.min_range);
  out.close();
  out.close();
}

void write_filter(Writer& out, const Scenario& s) {
  out.open("filter");
  out.line("type", to_string(s.filter));
  out.line("gamma", real(s.cbf.gamma));
  write_barriers(out, s.cbf.barriers, s.vehicle);
  out.open("solver");
  out.line("weighting", to_string(s.cbf.solver.weighting));
  out.line("grid", std::to_string(s.cbf.solver.grid));
  out.line("max_evaluations", std::to_string(s.cbf.solver.max_evaluations));
  out.line("tolerance", real(s.cbf.solver.tolerance));
  out.line("fallback_penalty", real(s.cbf.solver.fallback_penalty));
  out.close();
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

void write_scores(Writer& out, const ScoreParams& scores) {
  out.open("scores");
  out.line("gramian_window", std::to_string(scores.gramian_window));
  out.line("gramian_perturbation", real(scores.gramian_perturbation));
  out.close();
}

// Only when a fault is injected: a resolved ordinary scenario never mentions this testing aid.
void write_fault(Writer& out, const FaultInjection& fault) {
  if (!fault.nonfinite_derivative_at) return;
  out.open("fault");
  out.line("nonfinite_derivative_at", real(*fault.nonfinite_derivative_at));
  out.close();
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  Writer out;
  out.comment("Resolved by obs_track " OBS_TRACK_VERSION ": every setting written out, so loading this file gives the same scenario.");
  if (!s.source_path.empty()) out.comment("From: " + s.source_path);
  out.line("schema_version", std::to_string(s.schema_version));
  out.line("name", obs_track::io::quoted(s.name));
  write_vehicle(out, s);
  write_target(out, s);
  write_initial(out, s);
  write_noise(out, s);
  write_ekf(out, s);
  write_controller(out, s);
  write_filter(out, s);
  out.line("feedback", to_string(s.feedback));
  write_simulation(out, s.simulation);
  write_integrator(out, s.integrator);
  write_scores(out, s.scores);
  write_fault(out, s.fault);
  return out.take();
}

namespace {

std::string range_text(KeyRange range) {
  switch (range) {
    case KeyRange::any: return "any";
    case KeyRange::positive: return "> 0";
    case KeyRange::non_negative: return ">= 0";
    case KeyRange::unit_interval: return "[0, 1]";
  }
  return "?";
}

// Lists each declaration with its default (formatted as the resolved scenario writes it).
struct KeyLister {
  std::string section, prefix;
  std::vector<DeclaredKey>& out;
  void add(const char* key, std::string value, const char* unit, std::string range, const char* meaning) {
    out.push_back({section, prefix + key, std::move(value), unit, std::move(range), meaning});
  }
  void real(const char* key, double v, KeyRange r, const char* unit, const char* meaning) {
    add(key, obs_track::io::real(v), unit, range_text(r), meaning);
  }
  template <std::size_t N>
  void reals(const char* key, const std::array<double, N>& v, KeyRange r, const char* unit, const char* meaning) {
    add(key, obs_track::io::reals(v), unit, range_text(r) + " each", meaning);
  }
  void boolean(const char* key, bool v, const char* meaning) { add(key, v ? "true" : "false", "-", "true or false", meaning); }
  void text(const char* key, const std::string& v, const char* meaning) {
    add(key, v.empty() ? "(none)" : obs_track::io::quoted(std::string_view(v)), "-", "text", meaning);
  }
  void points(const char* key, const std::vector<std::array<double, 2>>& v, std::size_t min_count, const char* unit,
              const char* meaning) {
    std::string text = "[";
    for (std::size_t i = 0; i < v.size(); ++i) text += (i == 0 ? "" : ", ") + obs_track::io::reals(v[i]);
    add(key, text + "]", unit, "at least " + std::to_string(min_count) + " points", meaning);
  }
};

}  // namespace

std::vector<DeclaredKey> declared_keys() {
  std::vector<DeclaredKey> out;
  for (TargetKind kind : kTargetKinds) {
    TargetSpec spec;
    spec.type = kind;
    KeyLister lister{std::string("target (type: ") + to_string(kind) + ")", "target.", out};
    declare_target_keys(lister, spec);
  }
  return out;
}

}  // namespace obs_track::io
