// Hardening, second round, class 7: a property test over every numeric scenario key.
// The keys and their declared ranges come from the schema itself (io::read_scenario with a
// MapReader that records each numeric key it reads), not from a list kept here, so a new key is
// tested the day it is declared. For each key of each vehicle, the values at and just past each
// end of its range and the special doubles (nan, inf, -inf, -0, 1e308, 5e-324) must end as the
// obs_track executable would end them, and only in one of three ways:
//   exit 2: every problem one line, located at the file or the --set argument;
//   exit 3: the run threw (a solver failure, a non-finite result) with a one-line reason;
//   exit 0: every result column finite, or NaN by design (the columns of an absent barrier).
// Runs are three samples long (simulation.duration = 2 dt), so a few thousand cases take
// seconds. Each key also gets draws inside its declared range and outside it: one each by
// default, N each with OBS_TRACK_NUMERIC_KEY_DRAWS=N (scripts/fuzz.sh runs it so). A value
// outside must be refused (exit 2) with the key's path in its one line.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/io/map_reader.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/scenario_schema.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/metrics.hpp"
#include "test_support.hpp"

namespace {

using obs_track::io::NumericKey;

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The numeric keys the schema reads for the scenario `text` (its vehicle and sections).
std::vector<NumericKey> numeric_keys(const std::string& text) {
  obs_track::io::Diagnostics diagnostics("keys");
  const YAML::Node root = YAML::Load(text);
  obs_track::io::MapReader reader(diagnostics, root, "", root.Mark());
  std::vector<NumericKey> keys;
  reader.record_numeric_keys(&keys);
  obs_track::Scenario scenario;
  obs_track::io::read_scenario(reader, scenario);
  return keys;
}

std::string real_text(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// An integer's text plus `delta` (-1, 0, +1), exactly: bounds reach 2^64 - 1 and -2^63.
std::string integer_text(const std::string& bound, int delta) {
  const bool negative = bound.front() == '-';
  __int128 v = 0;
  for (char c : bound.substr(negative ? 1 : 0)) v = v * 10 + (c - '0');
  if (negative) v = -v;
  v += delta;
  const bool below = v < 0;
  unsigned __int128 u = below ? static_cast<unsigned __int128>(-v) : static_cast<unsigned __int128>(v);
  std::string out;
  do {
    out.insert(out.begin(), static_cast<char>('0' + static_cast<int>(u % 10)));
    u /= 10;
  } while (u != 0);
  return below ? "-" + out : out;
}

// The values tried for `key`: each end, just past it, and the special doubles; then `draws`
// values inside its declared range (log-uniform over the magnitudes, either sign where it
// allows) and `draws` outside it (beyond the upper end by up to 1e3 times, below the lower).
// Each value with whether it lies outside the declared range (and so must be refused).
struct Value {
  std::string text;
  bool outside = false;
};

std::vector<Value> values_for(const NumericKey& key, std::mt19937_64& rng, int draws) {
  std::vector<Value> values{{".nan", true}, {"nan", false}, {".inf", true}, {"-.inf", true}, {"-0", false},
                            {"1e308", true}, {"5e-324", false}, {"-5e-324", false}};
  if (key.integer) {
    for (const std::string* bound : {&key.min_text, &key.max_text})
      for (int delta : {-1, 0, 1}) values.push_back({integer_text(*bound, delta), false});
    values[values.size() - 6].outside = values.back().outside = true;  // min - 1, max + 1
    return values;
  }
  const double lo = key.min, hi = key.max;
  values.push_back({real_text(lo), key.min_open});
  values.push_back({real_text(std::nextafter(lo, -INFINITY)), true});
  values.push_back({real_text(hi), key.max_open});
  values.push_back({real_text(std::nextafter(hi, INFINITY)), true});
  if (key.min_open) values.push_back({real_text(std::nextafter(lo, INFINITY))});  // the least value inside (0, max]
  if (key.max_open) values.push_back({real_text(std::nextafter(hi, -INFINITY))});  // the largest inside [0, 1)
  const double top = std::max(std::abs(lo), std::abs(hi));
  const double bottom = lo > 0 ? lo : 1e-300;
  std::uniform_real_distribution<double> exponent(std::log10(bottom), std::log10(top));
  std::uniform_real_distribution<double> beyond(0.0, 3.0);
  for (int i = 0; i < draws; ++i) {
    double v = std::pow(10.0, exponent(rng));
    if (lo < 0 && (rng() & 1)) v = -v;
    values.push_back({real_text(std::clamp(v, lo, hi))});
    // Outside: past the upper end, or below the lower end (a negative value where it has none).
    const double out = (rng() & 1) ? hi * std::pow(10.0, beyond(rng)) + 1.0 : (lo > 0 ? lo / 2 : lo - 1.0 - std::abs(lo) * beyond(rng));
    values.push_back({real_text(out), true});
  }
  return values;
}

// "ekf.process_std[2]" -> the override of the whole list with every item at the value.
std::string override_for(const NumericKey& key, const std::string& value, const std::map<std::string, int>& list_sizes) {
  const std::size_t bracket = key.path.find('[');
  if (bracket == std::string::npos) return key.path + "=" + value;
  const std::string list = key.path.substr(0, bracket);
  std::string items;
  for (int i = 0; i < list_sizes.at(list); ++i) items += (i ? ", " : "") + value;
  return list + "=[" + items + "]";
}

struct Tally {
  int rejected = 0, failed = 0, ok = 0;
};

// One case as the executable would end it; a broken property fails the test with its input.
// `refused_key`: the value lies outside the key's range, so it must be refused with a line
// naming the key.
void check_case(const std::string& text, const std::string& name, const std::vector<std::string>& overrides, Tally& tally,
                const std::string& refused_key = "") {
  INFO(name << " --set " << overrides.back());
  const std::vector<std::string> problems = obs_track::io::validate_scenario_text(text, name, overrides);
  if (!refused_key.empty()) {
    REQUIRE(!problems.empty());
    CHECK(std::any_of(problems.begin(), problems.end(),
                      [&](const std::string& p) { return p.find(": " + refused_key) != std::string::npos; }));
  }
  if (!problems.empty()) {
    for (const std::string& p : problems) {
      INFO(p);
      CHECK(p.find('\n') == std::string::npos);
      CHECK((p.rfind(name + ":", 0) == 0 || p.rfind("--set ", 0) == 0));
    }
    ++tally.rejected;
    return;
  }
  const obs_track::Scenario scenario = obs_track::io::load_scenario_text(text, name, overrides);
  try {
    const obs_track::RunRecord record = obs_track::run_closed_loop(scenario);
    const obs_track::RunMetrics metrics = obs_track::compute_metrics(record);
    const auto nonfinite = obs_track::nonfinite_column(metrics, record.labels.barrier_names);
    if (nonfinite) {
      ++tally.failed;  // checked_metrics throws here: exit 3 with this reason
      return;
    }
    ++tally.ok;
  } catch (const std::exception& e) {  // what `obs_track run` catches: exit 3
    INFO(e.what());
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
    CHECK(!std::string(e.what()).empty());
    ++tally.failed;
  }
}

}  // namespace

TEST_CASE("every numeric key at and past the ends of its range, and the special doubles, end in exit 0, 2 or 3",
          "[io][hardening][numeric_keys]") {
  const char* env = std::getenv("OBS_TRACK_NUMERIC_KEY_DRAWS");
  const int draws = env ? std::atoi(env) : 1;
  std::mt19937_64 rng(13);
  int cases = 0;
  // One scenario per vehicle with every key, and per vehicle its observability MPC with the
  // MPC's own keys, so that each key is tried where the code that uses it runs (the MPC's runs
  // cost 50 times more a sample: only its section is tried there). The target paths other than
  // the default figure-8, and the barriers the paper's cases leave off (stopping_distance),
  // are tried on their own section: their keys are read only where they are chosen.
  struct Case {
    std::string label, text, prefix;
  };
  const auto file_text = [](const char* file) { return read_all(obs_track::test::source_path(file)); };
  const std::string unicycle = file_text("scenarios/paper/table1/output_cbf.yaml");
  const std::string track = obs_track::test::source_path("scenarios/examples/tracks/survey_boat.csv");
  std::vector<Case> cases_to_try{
      {"scenarios/paper/table1/output_cbf.yaml", unicycle, ""},
      {"scenarios/paper/table2/output_cbf.yaml", file_text("scenarios/paper/table2/output_cbf.yaml"), ""},
      {"scenarios/auv/output_cbf.yaml", file_text("scenarios/auv/output_cbf.yaml"), ""},
      {"scenarios/paper/table3/unicycle_optimize.yaml", file_text("scenarios/paper/table3/unicycle_optimize.yaml"),
       "controller.observability_mpc."},
      {"scenarios/paper/table3/glider_optimize.yaml", file_text("scenarios/paper/table3/glider_optimize.yaml"),
       "controller.observability_mpc."}};
  for (const char* stopping : {"scenarios/studies/min_range/unicycle_stopping_output.yaml",
                               "scenarios/studies/min_range/glider_stopping_state.yaml",
                               "scenarios/studies/min_range/auv_stopping_output.yaml"})
    cases_to_try.push_back({stopping, file_text(stopping), "filter.barriers.stopping_distance."});
  // table1 with each other target path (the scenario has no target section of its own).
  REQUIRE(unicycle.find("\ntarget:") == std::string::npos);
  for (const std::string target : {"circle", "line", "waypoints", "lissajous", "meander", "recorded"}) {
    const std::string section = "\ntarget:\n  type: " + target + (target == "recorded" ? "\n  file: '" + track + "'" : "") + "\n";
    cases_to_try.push_back({"table1 with target " + target, unicycle + section, "target."});
  }
  for (const Case& c : cases_to_try) {
    const std::string& text = c.text;
    const std::string& prefix = c.prefix;
    const std::string& file = c.label;
    const obs_track::Scenario base = obs_track::io::load_scenario_text(text, "base.yaml");
    const std::string short_run = "simulation.duration=" + real_text(2 * base.simulation.dt);
    const std::vector<NumericKey> keys = numeric_keys(text);
    REQUIRE(keys.size() > 40);  // the schema's keys for this vehicle, items of lists one each
    // The keys of the section under test are read: a renamed section would otherwise test nothing.
    REQUIRE(std::any_of(keys.begin(), keys.end(), [&](const NumericKey& k) { return k.path.starts_with(prefix); }));
    std::map<std::string, int> list_sizes;
    for (const NumericKey& k : keys)
      if (const std::size_t b = k.path.find('['); b != std::string::npos) ++list_sizes[k.path.substr(0, b)];
    Tally tally;
    std::set<std::string> done;
    for (const NumericKey& key : keys) {
      const std::string list = key.path.substr(0, key.path.find('['));
      if (!list.starts_with(prefix) || !done.insert(list).second) continue;  // a list once, all its items together
      const bool duration_key = key.path == "simulation.duration";
      for (const Value& value : values_for(key, rng, draws)) {
        std::vector<std::string> overrides;
        if (!duration_key) overrides.push_back(short_run);
        overrides.push_back(override_for(key, value.text, list_sizes));
        check_case(text, "base.yaml", overrides, tally, value.outside ? list : "");
        ++cases;
      }
    }
    // The waypoints' points are a list of pairs, which the schema does not list among the
    // numeric keys: the special doubles and the ends of their magnitude bound in one coordinate.
    if (text.find("type: waypoints") != std::string::npos) {
      const std::vector<std::pair<std::string, bool>> coordinates{
          {".nan", true}, {".inf", true}, {"-.inf", true}, {"1e308", true}, {"-0", false}, {"5e-324", false},
          {real_text(obs_track::kMaxMagnitude), false}, {real_text(-obs_track::kMaxMagnitude), false},
          {real_text(std::nextafter(obs_track::kMaxMagnitude, INFINITY)), true}};
      for (const auto& [v, outside] : coordinates) {
        check_case(text, "base.yaml", {short_run, "target.points=[[0, 0], [" + v + ", 1], [2, 2]]"}, tally,
                   outside ? "target.points" : "");
        ++cases;
      }
    }
    INFO(file);
    CHECK(tally.rejected > 0);
    CHECK(tally.ok > 0);
    std::printf("numeric keys of %s%s: %zu keys, %d refused (exit 2), %d failed runs (exit 3), %d finite runs (exit 0)\n",
                file.c_str(), prefix.empty() ? "" : (" (" + prefix + "*)").c_str(), done.size(), tally.rejected, tally.failed, tally.ok);
  }
  CHECK(cases > 300);
}
