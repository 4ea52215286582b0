// The fuzzer's properties (fuzz/scenario_properties.hpp) on every input it ever failed on
// (tests/fuzz_regressions/, one file each, named after what it found) and on the bundled
// scenarios, so a finding, once fixed, stays fixed in the ordinary suite without clang.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "data_file_properties.hpp"
#include "scenario_properties.hpp"
#include "sweep_properties.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> files_under(const std::string& relative) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(obs_track::test::source_path(relative)))
    if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every past fuzzer finding now satisfies the loader's properties", "[io][fuzz]") {
  const std::vector<fs::path> findings = files_under("tests/fuzz_regressions");
  REQUIRE(!findings.empty());
  for (const fs::path& f : findings) {
    INFO(f.filename().string());
    const auto problem = obs_track::fuzz::check_scenario_properties(bytes_of(f));
    CHECK(problem.value_or("") == "");
  }
}

TEST_CASE("the fuzzer's seeds, the bundled scenarios and configs, satisfy the properties", "[io][fuzz]") {
  std::vector<fs::path> seeds = files_under("scenarios");
  for (const fs::path& c : files_under("configs")) seeds.push_back(c);
  for (const fs::path& f : seeds) {
    if (f.extension() != ".yaml") continue;
    INFO(f.string());
    const auto problem = obs_track::fuzz::check_scenario_properties(bytes_of(f));
    CHECK(problem.value_or("") == "");
  }
}

TEST_CASE("the properties catch what they claim to", "[io][fuzz]") {
  using obs_track::fuzz::check_scenario_properties;
  // Problems are fine, as long as each is one located line.
  CHECK_FALSE(check_scenario_properties("schema_version: 2\n").has_value());
  CHECK_FALSE(check_scenario_properties(std::string("schema_version: 1\n\0filter.gama=1", 31)).has_value());
  // Overrides after the NUL are applied: a bad one is reported at its --set argument.
  const obs_track::fuzz::FuzzInput in = obs_track::fuzz::split_input(std::string("a\0b=1\0c=2", 9));
  CHECK(in.text == "a");
  CHECK(in.overrides == std::vector<std::string>{"b=1", "c=2"});
}

TEST_CASE("every past sweep-fuzzer finding and every bundled sweep file satisfy the sweep properties", "[sweep][fuzz]") {
  // Findings of fuzz/sweep_file_fuzzer.cpp, and the fuzzer's seeds: the bundled study files.
  std::vector<fs::path> inputs = files_under("tests/fuzz_regressions_sweep");
  for (const fs::path& f : files_under("scenarios/studies"))
    if (f.extension() == ".yaml") inputs.push_back(f);
  REQUIRE(inputs.size() >= 4);
  for (const fs::path& f : inputs) {
    INFO(f.string());
    const auto problem = obs_track::fuzz::check_sweep_properties(bytes_of(f));
    CHECK(problem.value_or("") == "");
  }
}

TEST_CASE("every past data-file finding and every bundled data file satisfy the data readers' properties", "[fuzz]") {
  using obs_track::fuzz::DataReader;
  // Per reader: the fuzzer's seeds (the bundled files where there are any) and its findings.
  const std::pair<DataReader, std::vector<fs::path>> readers[] = {
      {DataReader::track, files_under("scenarios/examples/tracks")},
      {DataReader::paper, {}},
      {DataReader::sweep_dir, {}},
  };
  std::size_t checked = 0;
  for (auto [reader, inputs] : readers) {
    const char* name = reader == DataReader::track ? "track" : reader == DataReader::paper ? "paper" : "sweep_dir";
    for (const fs::path& f : files_under(std::string("tests/fuzz_regressions_data/") + name)) inputs.push_back(f);
    if (reader == DataReader::paper)
      for (const fs::path& f : files_under("scenarios"))
        if (f.filename() == "paper.csv") inputs.push_back(f);
    CHECK_FALSE(inputs.empty());
    for (const fs::path& f : inputs) {
      INFO(name << ": " << f.string());
      const auto problem = obs_track::fuzz::check_data_file_properties(reader, bytes_of(f));
      CHECK(problem.value_or("") == "");
      ++checked;
    }
  }
  // A broken file of each kind reads as a located refusal, not a pass by accident.
  CHECK(obs_track::fuzz::check_track_properties("t,x,y\n0,0,0\n").value_or("") == "");
  CHECK(obs_track::fuzz::check_paper_properties("scenario,est_err_max_m\nx,0.5abc\n").value_or("") == "");
  CHECK(obs_track::fuzz::check_sweep_dir_properties("run,name\n1x,a\n").value_or("") == "");
  CHECK(checked >= 5);
}
