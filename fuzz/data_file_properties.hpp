#pragma once
// What must hold for ANY input to the readers of the data files beside the scenarios, checked by
// data_file_fuzzer on every input and by tests/regression/test_fuzz_regressions.cpp on every
// input it ever found a problem with (tests/fuzz_regressions_data/<reader>/):
//   - track: a recorded target's track file, read through a scenario that names it (the way a
//     user's file is read); every problem is one line, located at the scenario's key, at most
//     kMaxProblemChars long (an excerpt of the file, never the file); a track that loads gives a
//     finite target at every sample of the run;
//   - paper: `table --paper`'s values file; it loads, or throws one located line of at most
//     kMaxProblemChars; every value it gives is finite;
//   - sweep_dir: a sweep directory's own files read back (plan.csv, then, after the first line
//     "==result==", the first run's result.csv); `collect` over it returns its counts or throws
//     one line naming the directory's file, of at most kMaxProblemChars.
// Every reader must return: no crash, no hang, no sanitizer report, no exception of another
// kind. The files are written into a scratch directory of the process's own.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/paper_values.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/sweep/run_store.hpp"
#include "obs_track/targets/recorded_track.hpp"

namespace obs_track::fuzz {

enum class DataReader { track, paper, sweep_dir };

inline std::optional<DataReader> data_reader_named(std::string_view name) {
  if (name == "track") return DataReader::track;
  if (name == "paper") return DataReader::paper;
  if (name == "sweep_dir") return DataReader::sweep_dir;
  return std::nullopt;
}

// The longest problem a reader may print: an excerpt of what it read, never the whole of it
// (io/diagnostics.hpp keeps a scenario's problems under 600 characters).
inline constexpr std::size_t kMaxProblemChars = 1000;

inline const std::filesystem::path& data_scratch() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("obs_track_data_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::optional<std::string> problem_shape(const std::string& problem, const std::string& located_at) {
  if (problem.find('\n') != std::string::npos || problem.find('\r') != std::string::npos)
    return "a problem spans several lines: " + problem.substr(0, 2000);
  if (problem.rfind(located_at, 0) != 0) return "a problem is not located at '" + located_at + "': " + problem.substr(0, 2000);
  if (problem.size() > kMaxProblemChars)
    return "a problem of " + std::to_string(problem.size()) + " characters: " + problem.substr(0, 300);
  return std::nullopt;
}

inline std::optional<std::string> check_track_properties(std::string_view bytes) {
  const std::filesystem::path dir = data_scratch();
  write_bytes(dir / "track.csv", bytes);
  const std::string name = (dir / "track_scenario.yaml").string();
  const std::string text =
      "schema_version: 1\ntarget:\n  type: recorded\n  file: track.csv\nsimulation:\n  duration: 20\n";
  std::vector<std::string> problems;
  try {
    problems = io::validate_scenario_text(text, name);
  } catch (const std::exception& e) {
    return std::string("the reader threw: ") + e.what();
  }
  for (const std::string& p : problems)
    if (auto bad = problem_shape(p, name)) return bad;
  if (!problems.empty()) return std::nullopt;
  const Scenario s = io::load_scenario_text(text, name);
  const RecordedTrack track(s.target.as<RecordedTrackParams>());
  for (double t = 0.0; t <= s.simulation.duration; t += s.simulation.dt) {
    const TargetState q = track.at(t);
    if (!q.position.allFinite() || !q.velocity.allFinite() || !q.acceleration.allFinite() || !std::isfinite(q.depth))
      return "a track that loads gives a non-finite target at t = " + std::to_string(t);
  }
  return std::nullopt;
}

inline std::optional<std::string> check_paper_properties(std::string_view bytes) {
  const std::filesystem::path path = data_scratch() / "paper.csv";
  write_bytes(path, bytes);
  try {
    for (const auto& [scenario, values] : read_paper_values(path.string()))
      for (const auto& [column, value] : values)
        if (!std::isfinite(value)) return "a non-finite value read for " + scenario + "." + column;
  } catch (const std::runtime_error& e) {
    return problem_shape(e.what(), path.string());
  } catch (const std::exception& e) {
    return std::string("the reader threw something other than runtime_error: ") + e.what();
  }
  return std::nullopt;
}

inline std::optional<std::string> check_sweep_dir_properties(std::string_view bytes) {
  const std::filesystem::path dir = data_scratch() / "sweep";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  constexpr std::string_view kMark = "\n==result==\n";
  const std::size_t mark = bytes.find(kMark);
  const std::string_view plan_text = bytes.substr(0, mark);
  write_bytes(dir / "plan.csv", plan_text);
  if (mark != std::string_view::npos) {
    try {
      const sweep::SweepPlan plan = sweep::parse_plan_csv(std::string(plan_text));
      if (!plan.runs.empty()) {
        const std::filesystem::path run = sweep::run_directory(dir, plan.runs.front());
        std::filesystem::create_directories(run);
        write_bytes(run / "result.csv", bytes.substr(mark + kMark.size()));
      }
    } catch (const std::runtime_error&) {
      // collect below meets the same plan and must say so itself
    }
  }
  try {
    sweep::collect_tables(dir);
  } catch (const std::runtime_error& e) {
    return problem_shape(e.what(), dir.string());
  } catch (const std::exception& e) {
    return std::string("collect threw something other than runtime_error: ") + e.what();
  }
  return std::nullopt;
}

inline std::optional<std::string> check_data_file_properties(DataReader reader, std::string_view bytes) {
  switch (reader) {
    case DataReader::track: return check_track_properties(bytes);
    case DataReader::paper: return check_paper_properties(bytes);
    case DataReader::sweep_dir: return check_sweep_dir_properties(bytes);
  }
  return std::nullopt;
}

}  // namespace obs_track::fuzz
