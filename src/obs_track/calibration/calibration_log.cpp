#include "obs_track/calibration/calibration_log.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "obs_track/io/yaml_numbers.hpp"

#include "obs_track/io/results_csv.hpp"

namespace obs_track::calibration {

namespace {

std::string number(double v) {
  std::string out;
  io::append_number(out, v);
  return out;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  if (seeds.empty()) return out;
  out += std::to_string(seeds.front());
  if (seeds.size() > 1) {
    out += '-';
    out += std::to_string(seeds.back());
  }
  return out;
}

// Appends ",TEXT" (one CSV field after others). GCC 12 warns falsely (-Wrestrict) on
// "," + std::string, so the pieces are appended one by one.
void field(std::string& out, const std::string& text) {
  out += ',';
  out += text;
}

}  // namespace

std::string evaluations_csv(const CalibrationSpec& spec, const CalibrationResult& result) {
  std::string out = "evaluation";
  for (const Parameter& p : spec.space.parameters()) field(out, io::csv_field(p.name));
  if (!result.evaluations.empty())
    for (const Cell& c : result.evaluations.front().distance.cells) field(out, io::csv_field(c.scenario + ":" + c.column));
  out += ",runs_failed,distance,wall_time_s\n";
  for (const EvaluationRecord& e : result.evaluations) {
    out += std::to_string(e.index);
    for (double v : e.values) field(out, exact_number(v));
    for (const Cell& c : e.distance.cells) field(out, number(c.ours));
    field(out, std::to_string(e.runs_failed));
    field(out, exact_number(e.distance.distance));
    char wall[32];
    std::snprintf(wall, sizeof wall, ",%.3f\n", e.wall_time_s);
    out += wall;
  }
  return out;
}

std::string cells_csv(const CalibrationSpec&, const CalibrationResult& result) {
  std::string out = "scenario,column,paper,weight,start,log_ratio_start,best,log_ratio_best\n";
  if (result.evaluations.empty()) return out;
  const auto& start = result.evaluations.front().distance.cells;
  const auto& best = result.evaluations[result.best].distance.cells;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const Cell& s = start[i];
    out += io::csv_field(s.scenario);
    for (const std::string& f : {s.column, number(s.paper), number(s.weight), number(s.ours), number(s.log_ratio),
                                 number(best[i].ours), number(best[i].log_ratio)})
      field(out, f);
    out += '\n';
  }
  return out;
}

std::string best_csv(const CalibrationSpec& spec, const CalibrationResult& result) {
  std::string out = "name,key,scale,min,max,start,best,set\n";
  if (result.evaluations.empty()) return out;
  const EvaluationRecord& best = result.evaluations[result.best];
  for (std::size_t i = 0; i < spec.space.size(); ++i) {
    const Parameter& p = spec.space.parameters()[i];
    out += io::csv_field(p.name);
    for (const std::string& f : {io::csv_field(p.key), std::string(to_string(p.scale)), exact_number(p.min),
                                 exact_number(p.max), exact_number(p.start), exact_number(best.values[i]),
                                 io::csv_field(spec.space.value_text(i, best.values[i]))})
      field(out, f);
    out += '\n';
  }
  return out;
}

std::string summary_csv(const CalibrationSpec& spec, const CalibrationResult& result) {
  std::string out =
      "name,algorithm,parameters,evaluations,best_evaluation,distance_start,distance_best,stop_reason,seeds,runs,"
      "runs_failed,wall_time_s\n";
  int failed = 0;
  for (const EvaluationRecord& e : result.evaluations) failed += e.runs_failed;
  const std::size_t runs = result.evaluations.size() * spec.scenario_paths.size() * spec.seeds.size();
  const bool any = !result.evaluations.empty();
  out += io::csv_field(spec.name);
  for (const std::string& f :
       {std::string(to_string(spec.search.algorithm)), std::to_string(spec.space.size()),
        std::to_string(result.evaluations.size()), any ? std::to_string(result.evaluations[result.best].index) : "",
        any ? exact_number(result.evaluations.front().distance.distance) : "",
        any ? exact_number(result.evaluations[result.best].distance.distance) : "", result.stop_reason,
        seeds_text(spec.seeds), std::to_string(runs), std::to_string(failed)})
    field(out, f);
  out += ',';
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.1f\n", result.wall_time_s);
  return out + wall;
}

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  // The log's fields are numbers and names without commas, but a name may be quoted.
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

}  // namespace

std::vector<LoggedEvaluation> read_evaluations_csv(const CalibrationSpec& spec, const std::string& text) {
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const std::vector<std::string> names = split_fields(header);
  const std::size_t n = spec.space.size();
  // evaluation, the parameters, the cells, runs_failed, distance, wall_time_s
  bool ok = names.size() >= n + 4 && names.front() == "evaluation" && names[names.size() - 3] == "runs_failed" &&
            names[names.size() - 2] == "distance" && names.back() == "wall_time_s";
  for (std::size_t i = 0; ok && i < n; ++i) ok = names[1 + i] == spec.space.parameters()[i].name;
  std::vector<std::pair<std::string, std::string>> cells;
  for (std::size_t c = n + 1; ok && c + 3 < names.size(); ++c) {
    const auto colon = names[c].rfind(':');
    ok = colon != std::string::npos;
    if (ok) cells.emplace_back(names[c].substr(0, colon), names[c].substr(colon + 1));
  }
  if (!ok) throw std::runtime_error("its header is not that of this calibration file's log");
  std::vector<LoggedEvaluation> out;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> f = split_fields(line);
    if (f.size() != names.size()) break;  // a line cut short
    LoggedEvaluation e;
    for (std::size_t i = 0; i < n; ++i) e.values.push_back(f[1 + i]);
    auto real = [&](const std::string& t) {
      const auto v = io::parse_real(t);
      if (!v) throw std::runtime_error("row " + std::to_string(out.size() + 1) + ": '" + t + "' is not a number");
      return *v;
    };
    for (std::size_t c = 0; c < cells.size(); ++c) e.means[cells[c].first][cells[c].second] = real(f[n + 1 + c]);
    e.runs_failed = static_cast<int>(real(f[f.size() - 3]));
    e.distance = real(f[f.size() - 2]);
    e.wall_time_s = real(f.back());
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace obs_track::calibration
