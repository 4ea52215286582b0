#include "obs_track/io/calibration_file.hpp"
#include "obs_track/io/yaml_syntax.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/io/map_reader.hpp"
#include "obs_track/io/overrides.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/sweep_file.hpp"
#include "obs_track/io/yaml_numbers.hpp"
#include "obs_track/report/paper_values.hpp"
#include "obs_track/sim/metrics.hpp"

namespace obs_track::calibration {

namespace {

namespace fs = std::filesystem;

bool one_line(const std::string& text) {
  return std::none_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

std::optional<double> plain_real(const YAML::Node& node) {
  if (!node.IsScalar() || io::is_quoted(node)) return std::nullopt;
  const auto v = io::parse_real(node.Scalar());
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

class SpecReader {
 public:
  SpecReader(io::Diagnostics& diagnostics, CalibrationSpec& spec) : d_(diagnostics), spec_(spec) {}

  void read(const YAML::Node& root) {
    io::MapReader reader(d_, root, "", root.Mark());
    int version = 0;
    if (!reader.has("calibration_version"))
      reader.report("calibration_version", "calibration_version: missing (expected 'calibration_version: 1')");
    reader.integer("calibration_version", version, 1, 1);
    reader.text("name", spec_.name);
    if (!one_line(spec_.name)) {
      reader.report("name", "name: expected text without line breaks or control characters");
      spec_.name.clear();
    }
    std::string paper;
    if (!reader.has("paper")) reader.report("paper", "paper: missing (expected the path of the paper's CSV)");
    reader.text("paper", paper);
    if (reader.has("paper") && !reader.refused("paper") && paper.empty())
      reader.report("paper", "paper: expected the path of the paper's CSV, got an empty text");
    if (!paper.empty()) spec_.paper_path = resolve(paper);
    if (!reader.has("scenarios")) reader.report("scenarios", "scenarios: missing (expected a list of scenario files)");
    else scenarios(root["scenarios"]);
    if (!reader.has("seeds")) reader.report("seeds", "seeds: missing (expected N or A-B)");
    else seeds(root["seeds"]);
    if (reader.has("set")) settings(root["set"]);
    if (auto section = reader.section("distance")) distance(*section, root["distance"]);
    if (auto section = reader.section("search")) search(*section);
    if (reader.has("parameters")) parameters(root["parameters"]);
    reader.finish();
    if (!spec_.paper_path.empty()) read_paper(reader);
    if (d_.empty()) check_against_scenarios();
  }

 private:
  std::string resolve(const std::string& relative) const {
    return (fs::path(spec_.path).parent_path() / relative).lexically_normal().string();
  }

  void report(const YAML::Node& node, const std::string& message) { d_.report_in_file(node.Mark(), message); }

  void scenarios(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0)
      return report(node, "scenarios: expected a non-empty list of scenario files, got " + io::describe(node));
    std::set<std::string> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      const std::string where = "scenarios[" + std::to_string(i) + "]";
      if (!item.IsScalar() || item.Scalar().empty() || !one_line(item.Scalar())) {
        report(item, where + ": expected the path of a scenario file, got " + io::describe(item));
        continue;
      }
      const std::string path = resolve(item.Scalar());
      if (!seen.insert(path).second) {
        report(item, where + ": " + item.Scalar() + " is listed twice");
        continue;
      }
      spec_.scenario_paths.push_back(path);
      scenario_nodes_.push_back(item);
    }
  }

  void seeds(const YAML::Node& node) {
    const auto parsed = node.IsScalar() && !io::is_quoted(node) ? sweep::parse_seeds(node.Scalar()) : std::nullopt;
    if (!parsed)
      return report(node, "seeds: expected an integer N or a range A-B with 0 <= A <= B (at most " +
                              std::to_string(sweep::kMaxSeeds) + " seeds), got " + io::describe(node));
    spec_.seeds = *parsed;
  }

  void settings(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsMap()) return report(node, "set: expected a map of scenario keys to values, got " + io::describe(node));
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar().empty() || !one_line(it->first.Scalar())) {
        report(it->first, "set: expected a scenario key such as noise.range_std, got " + io::describe(it->first));
        continue;
      }
      const std::string key = it->first.Scalar();
      if (key == "noise.seed" || key == "schema_version") {
        report(it->first, "set: " + key + " cannot be set here (the seeds are 'seeds: A-B')");
        continue;
      }
      const std::string text = io::override_text(it->second);
      if (!one_line(text)) {
        report(it->second, "set." + key + ": expected a value without line breaks or control characters");
        continue;
      }
      if (!set_keys_.insert(key).second) {
        report(it->first, "set: the key '" + key + "' is given twice");
        continue;
      }
      spec_.settings.push_back(key + "=" + text);
    }
  }

  void distance(io::MapReader& reader, const YAML::Node& node) {
    reader.real("floor", spec_.distance.floor, io::Range::positive);
    if (reader.has("weights")) {
      const YAML::Node w = node["weights"];
      if (!w.IsMap()) {
        report(w, "distance.weights: expected a map of column names to weights >= 0, got " + io::describe(w));
      } else {
        for (auto it = w.begin(); it != w.end(); ++it) {
          const std::string column = it->first.IsScalar() ? it->first.Scalar() : "";
          const auto v = plain_real(it->second);
          if (!is_metric_column(column)) {
            report(it->first, "distance.weights: unknown column '" + column + "' (expected a column of the summary, "
                                                                            "docs/reference/output-columns.md)");
          } else if (!v || *v < 0.0) {
            report(it->second, "distance.weights." + column + ": expected a number >= 0, got " + io::describe(it->second));
          } else if (!spec_.distance.weights.emplace(column, *v).second) {
            report(it->first, "distance.weights: the column '" + column + "' is given twice");
          }
        }
      }
    }
    if (reader.has("columns")) {
      const YAML::Node c = node["columns"];
      if (!c.IsSequence() || c.size() == 0) {
        report(c, "distance.columns: expected a non-empty list of column names, got " + io::describe(c));
      } else {
        for (std::size_t i = 0; i < c.size(); ++i) {
          const std::string column = c[i].IsScalar() ? c[i].Scalar() : "";
          if (!is_metric_column(column))
            report(c[i], "distance.columns[" + std::to_string(i) + "]: unknown column " + io::describe(c[i]));
          else
            columns_.insert(column);
        }
        columns_given_ = true;
      }
    }
    reader.finish();
  }

  static bool is_metric_column(const std::string& name) {
    for (const MetricColumn& c : metric_columns())
      if (c.name == name && !c.clock_dependent()) return true;
    return false;
  }

  void search(io::MapReader& reader) {
    reader.choice("algorithm", spec_.search.algorithm, kAlgorithms);
    reader.integer("max_evaluations", spec_.search.max_evaluations, 1, kMaxEvaluations);
    reader.real("initial_step", spec_.search.initial_step,
                io::Range::between(1e-6, 1.0, "a step in the unit coordinate, at most the whole range"));
    reader.real("x_tolerance", spec_.search.x_tolerance,
                io::Range::between(1e-12, 1.0, "a tolerance in the unit coordinate"));
    reader.finish();
  }

  void parameters(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsSequence()) return report(node, "parameters: expected a list of parameters, got " + io::describe(node));
    std::vector<Parameter> list;
    std::set<std::string> names, keys;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string where = "parameters[" + std::to_string(i) + "]";
      const YAML::Node item = node[i];
      if (!item.IsMap()) {
        report(item, where + ": expected a map with key, min, max, start (and scale, name, factor_of), got " +
                         io::describe(item));
        continue;
      }
      const std::size_t before = d_.messages().size();
      io::MapReader r(d_, item, where, item.Mark());
      Parameter p;
      for (const char* required : {"key", "min", "max", "start"})
        if (!r.has(required)) r.report(required, where + "." + required + ": missing");
      r.text("key", p.key);
      r.text("name", p.name);
      r.choice("scale", p.scale, std::array{Scale::linear, Scale::log});
      r.real("min", p.min);
      r.real("max", p.max);
      r.real("start", p.start);
      if (r.has("factor_of")) {
        const YAML::Node f = item["factor_of"];
        bool ok = f.IsSequence() && f.size() > 0;
        for (std::size_t k = 0; ok && k < f.size(); ++k) {
          const auto v = plain_real(f[k]);
          if (v) p.factor_of.push_back(*v);
          else ok = false;
        }
        if (!ok) {
          report(f, where + ".factor_of: expected a non-empty list of numbers (the key's base list), got " +
                        io::describe(f));
          p.factor_of.clear();
        }
      }
      r.finish();
      if (d_.messages().size() != before) continue;
      if (p.key.empty() || !one_line(p.key)) {
        r.report("key", where + ".key: expected a scenario key such as noise.range_std");
        continue;
      }
      if (p.name.empty()) p.name = p.key;
      if (!one_line(p.name) || p.name.find(',') != std::string::npos || p.name.find('"') != std::string::npos) {
        r.report("name", where + ".name: expected a column name without commas, quotes or line breaks");
        continue;
      }
      if (p.key == "noise.seed" || p.key == "schema_version" || set_keys_.count(p.key)) {
        r.report("key", where + ".key: '" + p.key + "' cannot be a parameter" +
                            (set_keys_.count(p.key) ? " (it is fixed under 'set')" : ""));
        continue;
      }
      if (!keys.insert(p.key).second) {
        r.report("key", where + ".key: the key '" + p.key + "' is a parameter twice");
        continue;
      }
      if (!names.insert(p.name).second) {
        r.report("name", where + ".name: the name '" + p.name + "' is used twice");
        continue;
      }
      if (const std::string problem = bounds_problem(p); !problem.empty()) {
        const char* at = !(p.min < p.max) || (p.scale == Scale::log && !(p.min > 0.0)) ? "min" : "start";
        r.report(at, where + ": " + problem);
        continue;
      }
      list.push_back(std::move(p));
      parameter_nodes_.push_back(item);
    }
    if (spec_.search.algorithm == Algorithm::bobyqa && list.size() == 1)
      report(node, "parameters: search.algorithm bobyqa needs at least 2 parameters (use sbplx or neldermead)");
    spec_.space = ParameterSpace(std::move(list));
  }

  void read_paper(io::MapReader& reader) {
    try {
      spec_.paper = read_paper_values(spec_.paper_path);
    } catch (const std::exception& e) {
      reader.report("paper", std::string("paper: ") + e.what());
    }
  }

  // Loads every scenario with the fixed values and the parameters at their starts, then each
  // parameter at its bounds, and checks that the paper has a row for each scenario.
  void check_against_scenarios() {
    const ParameterSpace& space = spec_.space;
    auto overrides_with = [&](std::size_t i, double value) {
      std::vector<std::string> o = spec_.settings;
      std::vector<double> values = space.start();
      if (i < values.size()) values[i] = value;
      for (const std::string& s : space.overrides(values)) o.push_back(s);
      return o;
    };
    std::set<std::string> names;
    for (std::size_t s = 0; s < spec_.scenario_paths.size(); ++s) {
      const std::string& path = spec_.scenario_paths[s];
      const YAML::Node& item = scenario_nodes_[s];
      const std::string where = "scenarios[" + std::to_string(s) + "]";
      Scenario scenario;
      try {
        scenario = io::load_scenario(path, overrides_with(space.size(), 0.0));
      } catch (const io::ScenarioError& e) {
        report(item, where + ": " + path + " with the fixed values and the starts: " + e.errors().front());
        continue;
      }
      spec_.scenario_names.push_back(scenario.name);
      if (!names.insert(scenario.name).second)
        report(item, where + ": a second scenario named '" + scenario.name + "' (each scenario is one row of the table)");
      if (!spec_.paper.count(scenario.name))
        report(item, where + ": the paper's CSV " + spec_.paper_path + " has no row '" + scenario.name + "'");
      for (std::size_t i = 0; i < space.size(); ++i) {
        const Parameter& p = space.parameters()[i];
        for (const char* bound : {"min", "max"}) {
          const double value = bound[1] == 'i' ? p.min : p.max;
          const std::string where = "parameters[" + std::to_string(i) + "]." + bound;
          if (refused_bounds_.count(where)) continue;  // once, at the first scenario that refuses it
          try {
            io::load_scenario(path, overrides_with(i, value));
          } catch (const io::ScenarioError& e) {
            refused_bounds_.insert(where);
            report(parameter_nodes_[i][bound],
                   where + ": " + path + " refuses " + space.value_text(i, value) + ": " + e.errors().front());
          }
        }
      }
    }
    // The distance's columns: those asked for (or all), where the paper gives a value.
    for (const MetricColumn& c : metric_columns()) {
      if (c.clock_dependent() || (columns_given_ && !columns_.count(c.name))) continue;
      bool in_paper = false;
      for (const std::string& n : spec_.scenario_names)
        if (auto p = spec_.paper.find(n); p != spec_.paper.end() && p->second.count(c.name)) in_paper = true;
      if (in_paper) spec_.columns.push_back(c.name);
    }
    double weight = 0.0;
    for (const std::string& c : spec_.columns) weight += spec_.distance.weight_of(c);
    if (d_.empty() && !(weight > 0.0))
      d_.report_in_file(YAML::Mark::null_mark(), "distance: no column of the paper's table has a weight > 0");
  }

  io::Diagnostics& d_;
  CalibrationSpec& spec_;
  std::vector<YAML::Node> scenario_nodes_, parameter_nodes_;
  std::set<std::string> set_keys_, columns_, refused_bounds_;
  bool columns_given_ = false;
};

CalibrationSpec spec_from_text(const std::optional<std::string>& text, const std::string& path, io::Diagnostics& d) {
  CalibrationSpec spec;
  spec.path = path;
  spec.name = fs::path(path).stem().string();
  if (text) {
    YAML::Node root;
    bool parsed = true;
    try {
      root = YAML::Load(*text);
    } catch (const YAML::Exception& e) {
      d.report_in_file(e.mark, io::yaml_syntax_problem(e));
      parsed = false;
    }
    if (parsed && !root.IsMap()) {
      d.report_in_file(root.Mark(), "expected a map with calibration_version, paper, scenarios, seeds and parameters, got " +
                                        io::describe(root));
    } else if (parsed) {
      SpecReader(d, spec).read(root);
    }
  }
  if (!d.empty()) throw io::ScenarioError(d.messages());
  return spec;
}

}  // namespace

CalibrationSpec load_calibration_spec(const std::string& path) {
  io::Diagnostics diagnostics(path);
  const std::optional<std::string> text = io::read_input_text(path, diagnostics, "the calibration file");
  return spec_from_text(text, path, diagnostics);
}

CalibrationSpec load_calibration_spec_text(const std::string& text, const std::string& path) {
  io::Diagnostics diagnostics(path);
  return spec_from_text(text, path, diagnostics);
}

}  // namespace obs_track::calibration
