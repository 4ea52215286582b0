#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/math/text_excerpt.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/math/gaussian.hpp"
#include "obs_track/scenario/run_work.hpp"
#include "obs_track/sweep/csv_line.hpp"

namespace obs_track::sweep {
namespace {

// Room for a run's directory name; NAME_MAX is 255 and the atomic writer's temporaries live in
// the run's directory, not beside it, so the whole of it is the name.
constexpr std::size_t kMaxRunNameBytes = 200;

std::string hex(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

// Keeps a directory name portable and shell-friendly: letters, digits and ._+- stay.
std::string name_part(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                       c == '_' || c == '+' || c == '-';
    out += plain ? c : '~';
  }
  return out.substr(0, 40);
}

// The last part of each key ("range_std"), or the whole key where two share a last part.
std::vector<std::string> short_names(const std::vector<std::string>& keys) {
  std::map<std::string, int> count;
  auto last = [](const std::string& k) { return k.substr(k.rfind('.') + 1); };
  for (const std::string& k : keys) ++count[last(k)];
  std::vector<std::string> names;
  for (const std::string& k : keys) names.push_back(count[last(k)] > 1 || last(k) == "seed" ? k : last(k));
  return names;
}

// "0007_range_std=0.2_gamma=0.1_seed=7": the index keeps names unique and sorted.
std::string run_name(std::size_t index, std::size_t total, const std::vector<std::string>& short_keys,
                     const std::vector<std::string>& values, std::optional<std::uint64_t> replicate) {
  std::string digits = std::to_string(total == 0 ? 0 : total - 1);
  std::string id = std::to_string(index);
  id.insert(0, std::max<std::size_t>(4, digits.size()) - id.size(), '0');
  std::string name = id;
  for (std::size_t k = 0; k < values.size(); ++k) {
    name += '_';
    name += short_keys[k];
    name += '=';
    name += name_part(values[k]);
  }
  if (replicate) {
    name += "_seed=";
    name += std::to_string(*replicate);
  }
  // A file name is at most 255 bytes (NAME_MAX on Linux file systems). A longer one keeps its
  // start (the index, which alone keeps names unique, and the first values) and ends in a hash
  // of the whole name, so it still says which run it is.
  if (name.size() > kMaxRunNameBytes) name = name.substr(0, kMaxRunNameBytes - 18) + "_h" + hex(fnv1a(name));
  return name;
}

// The loader reports a bad --set value as "--set KEY=TEXT: ..."; a value that came from the
// sweep file is reported at its place there instead.
std::string relocate(const std::string& message, const std::map<std::string, std::string>& origins) {
  for (const auto& [argument, location] : origins) {
    const std::string prefix = "--set " + argument + ": ";
    if (message.rfind(prefix, 0) == 0) return location + ": " + message.substr(prefix.size());
  }
  return message;
}

std::string key_of(const std::string& argument) { return argument.substr(0, argument.find('=')); }

}  // namespace

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t derive_run_seed(SeedMode mode, std::uint64_t base_seed, std::optional<std::uint64_t> replicate,
                              const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  const std::uint64_t seed = replicate.value_or(base_seed);
  if (mode == SeedMode::common) return seed;
  std::string text;
  for (std::size_t k = 0; k < keys.size(); ++k) text += keys[k] + "=" + values[k] + "\n";
  return derive_stream_seed(seed, fnv1a(text));
}

std::optional<Shard> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  Shard shard;
  const char* a = text.data();
  const char* end = text.data() + text.size();
  auto [p, e1] = std::from_chars(a, a + slash, shard.index);
  auto [q, e2] = std::from_chars(a + slash + 1, end, shard.count);
  if (e1 != std::errc() || e2 != std::errc() || p != a + slash || q != end || slash == 0 || slash + 1 == text.size())
    return std::nullopt;
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) return std::nullopt;
  return shard;
}

SweepPlan plan_sweep(const SweepSpec& spec, const std::vector<std::string>& overrides, LimitPolicy limits) {
  SweepPlan plan;
  plan.timeseries = spec.timeseries;
  plan.has_replicates = spec.seeds.has_value();
  std::map<std::string, std::string> origins;  // override argument -> where in the sweep file
  std::vector<std::string> fixed;
  for (const Setting& s : spec.settings) {
    fixed.push_back(s.key + "=" + s.value.text);
    origins.emplace(fixed.back(), s.value.location);
  }
  std::vector<std::string> errors;
  std::set<std::string> varied;
  for (const Axis& axis : spec.axes)
    for (const KeyValues& kv : axis.keys) {
      plan.keys.push_back(kv.key);
      varied.insert(kv.key);
      for (const ValueText& v : kv.values) origins.emplace(kv.key + "=" + v.text, v.location);
    }
  for (const std::string& o : overrides) {
    fixed.push_back(o);
    if (varied.count(key_of(o)))
      errors.push_back("--set " + o + ": the key '" + key_of(o) + "' is varied by the sweep " + spec.path);
  }

  // Grid points in mixed radix over the axes, the last axis fastest.
  // Counted in doubles first: 64 axes of two values are 2^64 points, which wraps a size_t to 0.
  double points_exact = 1.0;
  for (const Axis& axis : spec.axes) points_exact *= static_cast<double>(axis.size());
  const std::size_t replicates = spec.seeds ? spec.seeds->size() : 1;
  if (points_exact * static_cast<double>(replicates) > kMaxRuns) {
    char message[4096];
    std::snprintf(message, sizeof message, "%s: the axes make %.0f grid points x %zu seeds = %.0f runs, above the "
                  "limit of %.0f runs per sweep (each grid point is resolved and checked before anything runs)",
                  spec.path.c_str(), points_exact, replicates, points_exact * static_cast<double>(replicates), kMaxRuns);
    throw io::ScenarioError({message});
  }
  // Resolving a grid point loads a scenario (about 0.1 ms): more points than this are refused
  // before any is resolved, so that refusing a huge sweep takes no time.
  if (limits == LimitPolicy::enforce && points_exact > kMaxGridPoints) {
    char message[4096];
    std::snprintf(message, sizeof message, "%s: the axes make %.0f grid points, above the limit of %.0f grid points "
                  "per sweep (each is resolved and checked before anything runs); pass --force to lift the limits",
                  spec.path.c_str(), points_exact, kMaxGridPoints);
    throw io::ScenarioError({message});
  }
  const std::size_t points = static_cast<std::size_t>(points_exact);

  std::set<std::string> seen;
  // Every grid point is checked, so that a value that fails only with another is caught too;
  // after the first problems, a thousand more points is enough to find the rest.
  std::size_t first_error = points;
  for (std::size_t g = 0; g < points && (errors.empty() || g < first_error + 1000); ++g) {
    std::vector<std::string> arguments = fixed, values;
    std::size_t rest = g, stride = points;
    for (const Axis& axis : spec.axes) {
      stride /= axis.size();
      const std::size_t i = rest / stride;
      rest %= stride;
      for (const KeyValues& kv : axis.keys) {
        values.push_back(kv.values[i].text);
        arguments.push_back(kv.key + "=" + kv.values[i].text);
      }
    }
    try {
      Scenario s = io::load_scenario(spec.base_path, arguments, limits);
      // Every grid point sets every varied key, and a trackers list cannot be empty or null: the
      // grid points are all teams or all single trackers, as their base is.
      if (s.is_team()) {
        plan.group_trackers.push_back(s.trackers.size());
        plan.team_trackers = std::max(plan.team_trackers, s.trackers.size());
      }
      plan.groups.push_back(std::move(s));
      plan.group_values.push_back(std::move(values));
    } catch (const io::ScenarioError& e) {
      first_error = std::min(first_error, g);
      // One bad value spoils every grid point it is in: report each problem once.
      for (const std::string& m : e.errors())
        if (seen.insert(relocate(m, origins)).second) errors.push_back(relocate(m, origins));
      if (errors.size() > 20) break;
    }
  }
  if (!errors.empty()) throw io::ScenarioError(errors);
  // The whole sweep's work against the per-command limit, before its runs are listed.
  if (limits == LimitPolicy::enforce)
    if (const std::optional<std::string> problem = work_limit_problem(plan.groups, static_cast<double>(replicates)))
      throw io::ScenarioError({spec.path + ": " + *problem});

  // The runs are made on demand from the grid (PlannedRuns); what a run cannot be made from
  // cheaply, its scenario's hash, is computed here once, a run at a time.
  auto grid = std::make_shared<PlannedRuns::Grid>();
  grid->keys = plan.keys;
  grid->short_keys = short_names(plan.keys);
  grid->group_values = plan.group_values;
  for (const Scenario& g : plan.groups) grid->group_seeds.push_back(g.noise.seed);
  grid->replicates = spec.seeds;
  grid->seed_mode = spec.seed_mode;
  const PlannedRuns unhashed(grid);
  grid->hashes.reserve(unhashed.size());
  for (std::size_t i = 0; i < unhashed.size(); ++i) {
    const PlannedRun run = unhashed[i];
    Scenario s = plan.groups[run.group];
    s.noise.seed = run.seed;
    s.source_path.clear();  // the hash must not depend on where the sweep was started
    // The hash covers what changes a run's outputs: its resolved scenario (which names a
    // recorded track's file by its SHA-256), and the sweep's `timeseries: false` (a run stored
    // without its timeseries is not the same result as one with it; the default adds nothing).
    grid->hashes.push_back(fnv1a(io::scenario_to_yaml(s) + (spec.timeseries ? "" : "\n# timeseries: false\n")));
  }
  plan.runs = PlannedRuns(std::move(grid));
  return plan;
}

PlannedRun PlannedRuns::operator[](std::size_t index) const {
  if (!grid_) return stored_[index];
  const Grid& g = *grid_;
  const std::size_t per = g.per_group();
  PlannedRun run;
  run.index = index;
  run.group = index / per;
  if (g.replicates) run.replicate = (*g.replicates)[index % per];
  run.seed = derive_run_seed(g.seed_mode, g.group_seeds[run.group], run.replicate, g.keys, g.group_values[run.group]);
  run.name = run_name(index, size(), g.short_keys, g.group_values[run.group], run.replicate);
  run.scenario_hash = index < g.hashes.size() ? g.hashes[index] : 0;
  return run;
}

Scenario run_scenario(const SweepPlan& plan, const PlannedRun& run) {
  Scenario s = plan.groups[run.group];
  s.noise.seed = run.seed;
  return s;
}

void write_plan_csv(const SweepPlan& plan, const std::function<void(std::string_view)>& piece) {
  std::string out = "run,name,group,seed,scenario_hash";
  if (plan.team()) out += ",team_size";
  for (const std::string& k : plan.keys) append_field(out, io::csv_field(k));
  if (plan.has_replicates) out += ",replicate";
  out += "\n";
  for (const PlannedRun& r : plan.runs) {
    out += std::to_string(r.index);
    for (const std::string& f : {io::csv_field(r.name), std::to_string(r.group), std::to_string(r.seed),
                                 hex(r.scenario_hash)})
      append_field(out, f);
    if (plan.team()) append_field(out, std::to_string(plan.group_trackers[r.group]));
    for (const std::string& v : plan.group_values[r.group]) append_field(out, io::csv_field(v));
    if (r.replicate) append_field(out, std::to_string(*r.replicate));
    out += "\n";
    if (out.size() >= (std::size_t{1} << 20)) {
      piece(out);
      out.clear();
    }
  }
  piece(out);
}

std::string plan_csv(const SweepPlan& plan) {
  std::string whole;
  write_plan_csv(plan, [&](std::string_view part) { whole.append(part); });
  return whole;
}

namespace {

// A whole number of plan.csv, all of its field: "stoull" and a number with trailing text are
// not messages, and not numbers.
std::uint64_t plan_number(const std::string& text, const char* field, int base = 10) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw std::runtime_error(std::string(field) + ": expected a whole number" + (base == 16 ? " in hexadecimal" : "") +
                             ", got " + quoted_excerpt(text));
  return value;
}

}  // namespace

void PlanCsvReader::header(std::string_view line, SweepPlan& plan) {
  const std::vector<std::string> header = split_csv_line(line);
  constexpr std::size_t kFixed = kFixedFields;
  if (header.size() < kFixed || header[0] != "run" || header[4] != "scenario_hash")
    throw std::runtime_error("plan.csv:1: expected the header 'run,name,group,seed,scenario_hash,...', got " +
                             quoted_excerpt(line));
  plan.has_replicates = header.back() == "replicate";
  // A team's plan has its number of trackers after the hash (no scenario key is named so: a varied `trackers` comes after it).
  fixed_ = header.size() > kFixed && header[kFixed] == "team_size" ? kFixed + 1 : kFixed;
  if (fixed_ + (plan.has_replicates ? 1 : 0) > header.size())
    throw std::runtime_error("plan.csv:1: expected the header 'run,name,group,seed,scenario_hash,...', got " +
                             quoted_excerpt(line));
  plan.keys.assign(header.begin() + static_cast<long>(fixed_), header.end() - (plan.has_replicates ? 1 : 0));
  fields_ = header.size();
}

PlannedRun PlanCsvReader::run(std::string_view line, std::size_t line_number, SweepPlan& plan) {
  const std::size_t fixed = fixed_;
  const std::vector<std::string> f = split_csv_line(line);
  if (f.size() != fields_) throw std::runtime_error("plan.csv:" + std::to_string(line_number) + ": wrong field count");
  try {
    PlannedRun run;
    run.index = plan_number(f[0], "run");
    run.name = f[1];
    // The name is a directory under DIR: one path component, as the planner makes it.
    if (run.name.empty() || run.name == "." || run.name == ".." || run.name.size() > 255 ||
        run.name.find('/') != std::string::npos || run.name.find('\0') != std::string::npos)
      throw std::runtime_error("name: expected a run directory's name (one path component), got " +
                               quoted_excerpt(run.name));
    run.group = plan_number(f[2], "group");
    run.seed = plan_number(f[3], "seed");
    run.scenario_hash = plan_number(f[4], "scenario_hash", 16);
    if (plan.has_replicates) run.replicate = plan_number(f.back(), "replicate");
    // In index order, each grid point's runs together (as the planner writes them), so that a
    // reader going line by line has each grid point whole when the next begins.
    const std::size_t groups = plan.group_values.size();
    if (run.index != next_index_ || run.group + 1 < groups || run.group > groups) throw std::runtime_error("runs out of order");
    if (team()) {
      const std::uint64_t trackers = plan_number(f[kFixedFields], "team_size");
      if (trackers < 1 || trackers > 1000000)
        throw std::runtime_error("team_size: expected a team's number of trackers (1 or more), got " +
                                 quoted_excerpt(f[kFixedFields]));
      if (run.group < groups && plan.group_trackers[run.group] != trackers)
        throw std::runtime_error("team_size: a grid point's runs differ in their number of trackers");
      if (run.group == groups) plan.group_trackers.push_back(static_cast<std::size_t>(trackers));
      plan.team_trackers = std::max(plan.team_trackers, static_cast<std::size_t>(trackers));
    }
    if (run.group == groups)
      plan.group_values.emplace_back(f.begin() + static_cast<long>(fixed),
                                     f.begin() + static_cast<long>(fixed + plan.keys.size()));
    ++next_index_;
    return run;
  } catch (const std::exception& e) {
    throw std::runtime_error("plan.csv:" + std::to_string(line_number) + ": " + e.what());
  }
}

SweepPlan parse_plan_csv(const std::string& text) {
  const std::vector<std::string_view> lines = text_lines(text);
  if (lines.empty()) throw std::runtime_error("plan.csv is empty");
  SweepPlan plan;
  PlanCsvReader reader;
  reader.header(lines[0], plan);
  for (std::size_t i = 1; i < lines.size(); ++i) plan.runs.push_back(reader.run(lines[i], i + 1, plan));
  return plan;
}

}  // namespace obs_track::sweep
