#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "obs_track/io/calibration_file.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "test_support.hpp"

using namespace obs_track::calibration;

namespace {

// A valid file with two parameters; `extra` is appended at the top level, `parameter` replaces
// the second parameter's lines.
std::string spec_text(const std::string& extra = "", const std::string& parameter = "") {
  const std::string dir = obs_track::test::source_path("scenarios/paper/table1/");
  return "calibration_version: 1\n"
         "paper: " + dir + "paper.csv\n"
         "scenarios:\n"
         "  - " + dir + "state_nocbf.yaml\n"
         "  - " + dir + "output_cbf.yaml\n"
         "seeds: 1-2\n"
         "set: {simulation.duration: 10}\n"
         "distance: {floor: 0.001, weights: {track_err_min_m: 0.5}}\n"
         "search: {algorithm: sbplx, max_evaluations: 3}\n"
         "parameters:\n"
         "  - {key: noise.heading_std, min: 0.002, max: 0.2, scale: log, start: 0.02}\n" +
         (parameter.empty() ? "  - {key: filter.gamma, min: 0.02, max: 0.5, scale: log, start: 0.1}\n" : parameter) +
         extra;
}

std::vector<std::string> errors_of(const std::string& text) {
  try {
    load_calibration_spec_text(text, "spec.yaml");
  } catch (const obs_track::io::ScenarioError& e) {
    return e.errors();
  }
  return {};
}

bool located(const std::string& line) { return std::regex_search(line, std::regex("^spec\\.yaml:[0-9]+:[0-9]+: ")); }

}  // namespace

TEST_CASE("a calibration file is read with its defaults filled in", "[calibration]") {
  const CalibrationSpec spec = load_calibration_spec_text(spec_text(), "some/dir/spec.yaml");
  CHECK(spec.name == "spec");
  CHECK(spec.scenario_names == std::vector<std::string>{"table1/state_nocbf", "table1/output_cbf"});
  CHECK(spec.seeds == std::vector<std::uint64_t>{1, 2});
  CHECK(spec.settings == std::vector<std::string>{"simulation.duration=10"});
  CHECK(spec.space.size() == 2);
  CHECK(spec.space.parameters()[0].name == "noise.heading_std");
  CHECK(spec.search.max_evaluations == 3);
  CHECK(spec.search.initial_step == 0.25);
  CHECK(spec.distance.weight_of("track_err_min_m") == 0.5);
  // The paper's columns, in the summary's order (docs/reference/output-columns.md).
  CHECK(spec.columns == std::vector<std::string>{"est_err_max_m", "est_err_mean_m", "track_err_max_m", "track_err_mean_m",
                                                 "track_err_min_m", "obs_score_s"});
}

TEST_CASE("an unknown key in a calibration file is one located line with a suggestion", "[calibration]") {
  const auto top = errors_of(spec_text("max_evaluation: 3\n"));
  REQUIRE(top.size() == 1);
  CHECK(located(top[0]));
  CHECK(top[0].find("unknown key 'max_evaluation'") != std::string::npos);
  const auto inner = errors_of(spec_text("", "  - {key: filter.gamma, min: 0.02, max: 0.5, sclae: log, start: 0.1}\n"));
  REQUIRE(inner.size() == 1);
  CHECK(located(inner[0]));
  CHECK(inner[0].find("unknown key 'parameters[1].sclae' (did you mean 'scale'?)") != std::string::npos);
}

TEST_CASE("bad bounds in a calibration file are located at the parameter", "[calibration]") {
  const auto reversed = errors_of(spec_text("", "  - {key: filter.gamma, min: 0.5, max: 0.02, start: 0.1}\n"));
  REQUIRE(reversed.size() == 1);
  CHECK(located(reversed[0]));
  CHECK(reversed[0].find("parameters[1]: expected min < max") != std::string::npos);
  const auto log_zero = errors_of(spec_text("", "  - {key: filter.gamma, min: 0, max: 0.5, scale: log, start: 0.1}\n"));
  REQUIRE(log_zero.size() == 1);
  CHECK(log_zero[0].find("expected min > 0 on a log scale") != std::string::npos);
  const auto outside = errors_of(spec_text("", "  - {key: filter.gamma, min: 0.02, max: 0.5, start: 0.9}\n"));
  REQUIRE(outside.size() == 1);
  CHECK(outside[0].find("expected start within") != std::string::npos);
  // A bound the scenario itself refuses (filter.gamma is at most 1000) is reported at the bound.
  const auto refused = errors_of(spec_text("", "  - {key: filter.gamma, min: 0.02, max: 5000, start: 0.1}\n"));
  REQUIRE(!refused.empty());
  CHECK(located(refused[0]));
  CHECK(refused[0].find("parameters[1].max:") != std::string::npos);
  CHECK(refused[0].find("refuses 5000") != std::string::npos);
  // An unknown scenario key as a parameter.
  const auto unknown = errors_of(spec_text("", "  - {key: filter.gama, min: 0.02, max: 0.5, start: 0.1}\n"));
  REQUIRE(!unknown.empty());
  CHECK(unknown[0].find("filter.gama") != std::string::npos);
}

TEST_CASE("wrong types and missing keys in a calibration file are located", "[calibration]") {
  const auto type = errors_of(std::regex_replace(spec_text(), std::regex("max_evaluations: 3"), "max_evaluations: many"));
  REQUIRE(type.size() == 1);
  CHECK(located(type[0]));
  CHECK(type[0].find("search.max_evaluations: expected") != std::string::npos);
  const std::string no_seeds = std::regex_replace(spec_text(), std::regex("seeds: 1-2\n"), "");
  const auto missing = errors_of(no_seeds);
  REQUIRE(missing.size() == 1);
  CHECK(missing[0].find("seeds: missing") != std::string::npos);
  const auto algorithm = errors_of(std::regex_replace(spec_text(), std::regex("algorithm: sbplx"), "algorithm: cobyla"));
  REQUIRE(algorithm.size() == 1);
  INFO(algorithm[0]);
  CHECK(located(algorithm[0]));
  CHECK(algorithm[0].find("search.algorithm: expected one of 'sbplx', 'bobyqa', 'neldermead', got 'cobyla'") != std::string::npos);
  const auto weight = errors_of(std::regex_replace(spec_text(), std::regex("track_err_min_m: 0.5"), "track_err_minn: 0.5"));
  REQUIRE(weight.size() == 1);
  CHECK(weight[0].find("unknown column 'track_err_minn'") != std::string::npos);
}
