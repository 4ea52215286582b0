// obs_track._core: the simulator's runs for Python (pybind11), without files in between.
//
// It uses only the library's narrow public entry points: io::load_scenario and
// io::validate_scenario (the scenario and --set path of the command line), run_closed_loop with
// a SampleSink of its own, io::timeseries_header for the column names (so they are the CSV's by
// construction), metric_columns for the summary, check_finite and work_limit_problem for the
// command line's promises, parallel_for for the threads, and io::declared_keys for keys().
// The messages of its errors are the command line's (src/cli/), word for word; the Python side
// (obs_track/_api.py) adds the checks of the arguments the command line parses itself.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "obs_track/io/declared_keys.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/scenario/run_work.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/team_record.hpp"

namespace py = pybind11;
using namespace obs_track;

namespace {

// Bad input (exit code 2): a scenario's problems, one line each, or a limit exceeded.
struct BadInput : std::runtime_error {
  explicit BadInput(std::vector<std::string> lines) : std::runtime_error(join(lines)), errors(std::move(lines)) {}
  static std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
    return out;
  }
  std::vector<std::string> errors;
};

// A run failed (exit code 3).
struct RunFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// This file no longer matches the library's timeseries layout: a bug, never a failed run.
struct OutOfDate : std::logic_error {
  using std::logic_error::logic_error;
};

// One timeseries column as the sink fills it: numbers, integers or texts.
struct Column {
  enum class Kind { unset, real, integer, text } kind = Kind::unset;
  std::vector<double> reals;
  std::vector<std::int64_t> integers;
  std::vector<const char*> texts;  // to_string's static strings
};

// Keeps every sample's fields in the order of io::timeseries_header (io/results_csv.cpp,
// append_timeseries_row), at full precision. The names come from timeseries_header itself;
// a row with another count of fields than the header (the CSV gained a column this file does
// not know) throws rather than mislabel a column.
class ArraySink final : public SampleSink {
 public:
  explicit ArraySink(std::size_t expected_rows = 0) : expected_rows_(expected_rows) {}

  void begin(const RunLabels& labels) override {
    names_.clear();
    std::string header = io::timeseries_header(labels);
    if (!header.empty() && header.back() == '\n') header.pop_back();
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = header.find(',', start);
      names_.push_back(header.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    columns_.assign(names_.size(), Column{});
    for (Column& c : columns_) c.reals.reserve(expected_rows_);  // most columns are numbers
  }

  void add(const SampleRecord& s) override {
    next_ = 0;
    real(s.t);
    reals(s.true_state);
    reals(s.derived);
    for (double v : {s.target_position.x(), s.target_position.y(), s.true_relative.x(), s.true_relative.y(),
                     s.true_relative_velocity.x(), s.true_relative_velocity.y()})
      real(v);
    reals(s.estimate);
    reals(s.measurement);
    reals(s.u_nominal);
    reals(s.u);
    for (double v : {s.true_relative.norm(), (s.estimated_relative - s.true_relative).norm(), s.barrier_true,
                     s.barrier_filter, s.filter_residual, s.inv_cond_true, s.inv_cond_estimate, s.inv_cond_full})
      real(v);
    text(to_string(s.filter_status));
    text(to_string(s.nominal_solve.status));
    integer(s.nominal_solve.evaluations);
    real(s.ekf_pos_var_max);
    real(s.gramian_inv_cond);
    for (const BarrierReport& b : s.barriers) {
      real(b.value);
      real(b.residual);
      real(b.slack);
      integer(b.active ? 1 : 0);
    }
    integer(s.range_fresh ? 1 : 0);
    integer(s.range_rejected);
    real(s.nis);
    integer(s.nis_dof);
    for (double v : {s.nees_position, s.nees, s.target_err, s.pursuit_err}) real(v);
    if (next_ != columns_.size())
      throw OutOfDate("obs_track._core: a timeseries row has " + std::to_string(next_) + " fields for " +
                             std::to_string(columns_.size()) + " columns: python/src/core.cpp is out of date with "
                             "io::append_timeseries_row");
  }

  const std::vector<std::string>& names() const { return names_; }
  std::vector<Column>& columns() { return columns_; }

 private:
  Column& slot(Column::Kind kind) {
    if (next_ >= columns_.size())
      throw OutOfDate("obs_track._core: a timeseries row has more fields than io::timeseries_header has "
                             "columns: python/src/core.cpp is out of date with io::append_timeseries_row");
    Column& c = columns_[next_++];
    if (c.kind == Column::Kind::unset) c.kind = kind;
    return c;
  }
  void real(double v) { slot(Column::Kind::real).reals.push_back(v); }
  void reals(const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) real(v[i]);
  }
  void integer(std::int64_t v) { slot(Column::Kind::integer).integers.push_back(v); }
  void text(const char* v) { slot(Column::Kind::text).texts.push_back(v); }

  std::size_t expected_rows_;
  std::vector<std::string> names_;
  std::vector<Column> columns_;
  std::size_t next_ = 0;
};

// What one run gives back, built without the GIL and turned into Python objects with it.
// A team's rows as its files hold them (io/team_writer.hpp): the team's timeseries.csv and the
// long form trackers.csv, column by column, the values from the writer's own functions.
class TeamArraySink final : public TeamSink {
 public:
  void begin(const TeamLabels& labels) override {
    headings_.clear();
    for (const RunLabels& l : labels.trackers) headings_.push_back(io::heading_index(l));
    team_.assign(io::team_row_columns().size(), {});
    trackers_.assign(io::tracker_row_columns().size() - 2, {});  // but tracker and filter_status
    tracker_numbers_.clear();
    statuses_.clear();
  }
  void add(const TeamSample& ts, const std::vector<const SampleRecord*>& rows) override {
    team_[0].push_back(ts.t);
    const io::TeamRowValues team = io::team_row_values(ts);
    for (std::size_t c = 0; c < team.size(); ++c) team_[c + 1].push_back(team[c]);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      trackers_[0].push_back(rows[i]->t);
      const io::TrackerRowValues v = io::tracker_row_values(*rows[i], i < headings_.size() ? headings_[i] : -1);
      for (std::size_t c = 0; c < v.size(); ++c) trackers_[c + 1].push_back(v[c]);
      tracker_numbers_.push_back(static_cast<std::int64_t>(i + 1));
      statuses_.push_back(to_string(rows[i]->filter_status));
    }
    if (team_.size() != team.size() + 1 || trackers_.size() != std::tuple_size_v<io::TrackerRowValues> + 1)
      throw OutOfDate("obs_track._core: a team row's fields no longer match io::team_row_columns and "
                      "io::tracker_row_columns: python/src/core.cpp is out of date");
  }
  std::vector<std::vector<double>> team_, trackers_;  // trackers_: t, then x ... est_err
  std::vector<std::int64_t> tracker_numbers_;
  std::vector<const char*> statuses_;

 private:
  std::vector<long> headings_;
};

struct Outcome {
  std::string scenario;  // the path as given
  std::uint64_t seed = 0;
  std::optional<RunResult> result;
  bool is_team = false;            // a scenario with trackers:
  std::optional<TeamResult> team;
  std::string error;  // the command line's message when it failed
  std::optional<ArraySink> rows;
  std::optional<TeamArraySink> team_rows;
};

Scenario load(const std::string& path, const std::vector<std::string>& overrides, bool force) {
  try {
    return io::load_scenario(path, overrides, force ? LimitPolicy::lift : LimitPolicy::enforce);
  } catch (const io::ScenarioError& e) {
    throw BadInput(e.errors());
  }
}

void check_work(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force) {
  if (force) return;
  if (const std::optional<std::string> problem = work_limit_problem(scenarios, runs_each))
    throw BadInput({std::string("obs_track ") + command + ": " + *problem});
}

// One run, as `obs_track run` does it (src/cli/run_command.cpp) without the files; never throws.
// A team's run as `obs_track run` makes it (src/cli/run_command.cpp): every tracker's results
// finite, or the run failed.
void simulate_team(const Scenario& sc, Outcome& out, bool keep_rows) {
  try {
    if (keep_rows) {
      out.team_rows.emplace();
      out.team = run_team(sc, *out.team_rows);
    } else {
      DiscardingTeamSink discard;
      out.team = run_team(sc, discard);
    }
    for (const RunResult& r : out.team->trackers) check_finite(r.metrics, r.labels.barrier_names);
  } catch (const OutOfDate&) {
    throw;
  } catch (const std::exception& e) {
    out.team.reset();
    out.team_rows.reset();
    out.error = out.scenario + ": run failed (seed " + std::to_string(sc.noise.seed) + "): " + e.what();
  }
}

void simulate(const Scenario& sc, Outcome& out, bool keep_rows) {
  out.is_team = sc.is_team();
  if (out.is_team) return simulate_team(sc, out, keep_rows);
  try {
    if (keep_rows) {
      const double samples = sc.simulation.duration / sc.simulation.dt + 2.0;  // t = 0, dt, ..., duration
      out.rows.emplace(samples > 0 && samples < 1e7 ? static_cast<std::size_t>(samples) : 0);
      out.result = run_closed_loop(sc, *out.rows);
    } else {
      DiscardingSink discard;
      out.result = run_closed_loop(sc, discard);
    }
    check_finite(out.result->metrics, out.result->labels.barrier_names);  // exit 0 promises finite results
  } catch (const OutOfDate&) {
    throw;  // not a failed run
  } catch (const std::exception& e) {  // RunError, NonfiniteResult, std::bad_alloc
    out.result.reset();
    out.rows.reset();
    out.error = out.scenario + ": run failed (seed " + std::to_string(sc.noise.seed) + "): " + e.what();
  }
}

py::dict labels_dict(const RunLabels& l) {
  py::dict d;
  d["vehicle"] = l.vehicle;
  d["controller"] = l.controller;
  d["filter"] = l.filter;
  d["feedback"] = l.feedback;
  d["barriers"] = l.barrier_names;
  return d;
}

template <class T>
py::array_t<T> to_array(std::vector<T>&& v) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owned->size())}, {static_cast<py::ssize_t>(sizeof(T))},
                        owned->data(), free);
}

py::dict columns_dict(const std::vector<std::string>& names, std::vector<std::vector<double>>& values) {
  py::dict series;
  for (std::size_t c = 0; c < names.size(); ++c) series[names[c].c_str()] = to_array(std::move(values[c]));
  return series;
}

// A team's run: the summary.csv's row (the team's columns, then tracker<i>_ of every tracker's)
// at full precision, the labels of each tracker, and with the rows the team's timeseries and the
// trackers' long form, each with its columns in the files' order.
py::dict team_to_python(Outcome& o, py::dict d) {
  const TeamResult& r = *o.team;
  py::dict labels;
  labels["estimation"] = r.labels.estimation;
  labels["fusion"] = r.labels.fusion;
  py::list trackers;
  for (const RunResult& t : r.trackers) trackers.append(labels_dict(t.labels));
  labels["trackers"] = trackers;
  d["labels"] = labels;
  py::dict summary;
  for (const io::TeamMetricColumn& c : io::team_metric_columns()) summary[c.name] = r.metrics.*c.member;
  for (std::size_t i = 0; i < r.trackers.size(); ++i) {
    const std::string prefix = "tracker" + std::to_string(i + 1) + "_";
    for (const MetricColumn& c : metric_columns()) summary[(prefix + c.name).c_str()] = c.of(r.trackers[i].metrics);
  }
  d["summary"] = summary;
  if (o.team_rows) {
    TeamArraySink& rows = *o.team_rows;
    d["columns"] = io::team_row_columns();
    d["timeseries"] = columns_dict(io::team_row_columns(), rows.team_);
    const std::vector<std::string>& all = io::tracker_row_columns();
    std::vector<std::string> numeric;
    for (const std::string& c : all)
      if (c != "tracker" && c != "filter_status") numeric.push_back(c);
    py::dict long_form = columns_dict(numeric, rows.trackers_);
    long_form["tracker"] = to_array(std::move(rows.tracker_numbers_));
    py::list statuses(rows.statuses_.size());
    for (std::size_t k = 0; k < rows.statuses_.size(); ++k) statuses[k] = py::str(rows.statuses_[k]);
    long_form["filter_status"] = py::module_::import("numpy").attr("array")(statuses, "object");
    d["tracker_columns"] = all;
    d["trackers"] = long_form;
  }
  return d;
}

py::dict to_python(Outcome& o) {
  py::dict d;
  d["scenario"] = o.scenario;
  d["seed"] = o.seed;
  d["ok"] = o.result.has_value() || o.team.has_value();
  d["error"] = o.error;
  d["team"] = o.is_team;
  if (o.team) return team_to_python(o, d);
  if (!o.result) return d;
  d["labels"] = labels_dict(o.result->labels);
  py::dict summary;
  for (const MetricColumn& c : metric_columns()) summary[c.name.c_str()] = c.of(o.result->metrics);
  d["summary"] = summary;
  if (o.rows) {
    py::module_ numpy = py::module_::import("numpy");
    py::dict series;
    py::list names;
    std::vector<Column>& columns = o.rows->columns();
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const std::string& name = o.rows->names()[i];
      names.append(name);
      Column& c = columns[i];
      if (c.kind == Column::Kind::integer) {
        series[name.c_str()] = to_array(std::move(c.integers));
      } else if (c.kind == Column::Kind::text) {
        // A few distinct statuses (to_string's static strings): one str object each.
        std::vector<std::pair<const char*, py::str>> known;
        py::list texts(c.texts.size());
        for (std::size_t k = 0; k < c.texts.size(); ++k) {
          auto it = std::find_if(known.begin(), known.end(), [&](const auto& e) { return e.first == c.texts[k]; });
          if (it == known.end()) it = known.insert(known.end(), {c.texts[k], py::str(c.texts[k])});
          texts[k] = it->second;
        }
        series[name.c_str()] = numpy.attr("array")(texts, "object");
      } else {
        series[name.c_str()] = to_array(std::move(c.reals));  // a run of no samples: an empty column
      }
    }
    d["columns"] = names;
    d["timeseries"] = series;
  }
  return d;
}

py::dict run(const std::string& path, std::optional<std::uint64_t> seed, const std::vector<std::string>& overrides,
             bool force, bool timeseries) {
  Outcome out;
  {
    py::gil_scoped_release release;
    Scenario sc = load(path, overrides, force);
    if (seed) sc.noise.seed = *seed;
    check_work("run", {sc}, 1.0, force);
    out.scenario = path;
    out.seed = sc.noise.seed;
    simulate(sc, out, timeseries);
  }
  if (!out.result && !out.team) throw RunFailed(out.error);
  return to_python(out);
}

// Every scenario over every seed (scenario-major, seeds fastest, as `obs_track table`), on `jobs`
// threads; failed runs come back with their error.
py::list run_many(const std::vector<std::string>& paths, const std::vector<std::uint64_t>& seeds,
                  const std::vector<std::string>& overrides, int jobs, bool force, bool timeseries) {
  std::vector<Outcome> outcomes;
  {
    py::gil_scoped_release release;
    std::vector<Scenario> scenarios;
    std::vector<std::string> errors;
    for (const std::string& p : paths) {
      try {
        scenarios.push_back(load(p, overrides, force));
      } catch (const BadInput& e) {
        errors.insert(errors.end(), e.errors.begin(), e.errors.end());
      }
    }
    if (!errors.empty()) throw BadInput(errors);
    check_work("table", scenarios, static_cast<double>(seeds.size()), force);
    std::vector<Scenario> runs;
    outcomes.resize(paths.size() * seeds.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t k = 0; k < seeds.size(); ++k) {
        runs.push_back(scenarios[i]);
        runs.back().noise.seed = seeds[k];
        outcomes[runs.size() - 1].scenario = paths[i];
        outcomes[runs.size() - 1].seed = seeds[k];
      }
    std::string broken;  // a logic_error of this file (out of date), from any thread
    std::mutex broken_mutex;
    parallel_for(runs.size(), jobs, [&](std::size_t i) {
      try {
        simulate(runs[i], outcomes[i], timeseries);
      } catch (const OutOfDate& e) {
        std::lock_guard<std::mutex> hold(broken_mutex);
        broken = e.what();
      }
    });
    if (!broken.empty()) throw OutOfDate(broken);
  }
  py::list out;
  for (Outcome& o : outcomes) out.append(to_python(o));
  return out;
}

std::vector<std::string> validate(const std::string& path, const std::vector<std::string>& overrides, bool force) {
  py::gil_scoped_release release;
  return io::validate_scenario(path, overrides, force ? LimitPolicy::lift : LimitPolicy::enforce);
}

py::list keys() {
  py::list out;
  for (const io::DeclaredKey& k : io::declared_keys()) {
    py::dict d;
    d["vehicle"] = k.vehicle;
    d["section"] = k.section;
    d["key"] = k.key;
    d["default"] = k.default_text;
    d["unit"] = k.unit;
    d["range"] = k.range;
    d["meaning"] = k.meaning;
    out.append(d);
  }
  return out;
}

std::vector<std::string> format_numbers(py::array_t<double, py::array::c_style | py::array::forcecast> values) {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(values.size()));
  const double* v = values.data();
  for (py::ssize_t i = 0; i < values.size(); ++i) {
    std::string text;
    io::append_number(text, v[i]);
    out.push_back(std::move(text));
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "obs_track's simulator (C++), for the obs_track package: use obs_track.run and friends";
  // Exit codes' meanings (docs/reference/exit-codes.md): the classes are obs_track.errors', so
  // that the readers and the figures have them without the compiled module.
  py::module_::import("obs_track.errors");
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const char* name, const std::string& message, const std::vector<std::string>& lines) {
      py::object type = py::module_::import("obs_track.errors").attr(name);
      py::object exc = type(message, lines);
      PyErr_SetObject(type.ptr(), exc.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const BadInput& e) {
      raise("BadInputError", e.what(), e.errors);
    } catch (const RunFailed& e) {
      raise("RunFailedError", e.what(), {e.what()});
    }
  });

  m.def("run", &run, py::arg("path"), py::arg("seed"), py::arg("overrides"), py::arg("force"), py::arg("timeseries"));
  m.def("run_many", &run_many, py::arg("paths"), py::arg("seeds"), py::arg("overrides"), py::arg("jobs"),
        py::arg("force"), py::arg("timeseries"));
  m.def("validate", &validate, py::arg("path"), py::arg("overrides"), py::arg("force"));
  m.def("keys", &keys);
  m.def("metric_columns", [] {
    std::vector<std::string> names;
    for (const MetricColumn& c : metric_columns()) names.emplace_back(c.name);
    return names;
  });
  m.def("format_numbers", &format_numbers, py::arg("values"),
        "Each number as the CSV files print it (\"%.12g\", byte for byte: io::append_number)");
  m.attr("version") = OBS_TRACK_VERSION;
}
