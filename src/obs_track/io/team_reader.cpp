#include "obs_track/io/team_reader.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/control/barriers/separation_barrier_params.hpp"
#include "obs_track/control/pursuit_circle_params.hpp"
#include "obs_track/io/cross_key_checks.hpp"
#include "obs_track/io/key_reader.hpp"
#include "obs_track/io/map_reader.hpp"
#include "obs_track/io/scenario_schema.hpp"
#include "obs_track/io/yaml_numbers.hpp"

namespace obs_track::io {
namespace {

// Keys only a tracker's entry has: whose estimates it fuses, whose path parameter it follows.
constexpr const char* kHears = "hears";
constexpr const char* kFollows = "follows";
// And whose range it measures (ranges between trackers).
constexpr const char* kRangesTo = "ranges_to";

// Two trackers closer than this at the start are one point: their ranges carry one geometry,
// and a separation bound could not hold.
constexpr double kCoincidentStart = 1e-3;  // m

bool is_team_key(const std::string& key) {
  for (const char* k : kTeamOnlyKeys)
    if (key == k) return true;
  return false;
}

// `entry` over `base`: maps merged key by key, anything else replaced. A vehicle section that
// names its type is a different vehicle: it replaces the base's whole (the base's vehicle keys
// belong to the base's vehicle).
YAML::Node merged(const YAML::Node& base, const YAML::Node& entry, bool top) {
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : entry) {
    if (!kv.first.IsScalar()) continue;  // reported by the reader of the merged map
    const std::string key = kv.first.Scalar();
    if (top && (key == kHears || key == kFollows || key == kRangesTo)) continue;
    const bool replaces = top && key == "vehicle" && kv.second.IsMap() && kv.second["type"];
    if (!replaces && out[key] && out[key].IsMap() && kv.second.IsMap()) {
      out[key] = merged(out[key], kv.second, false);
    } else {
      out[key] = kv.second;
    }
  }
  return out;
}

// A list of tracker numbers (1-based in the file; 0-based out), each once and never `self`.
std::vector<int> read_tracker_list(const YAML::Node& node, const std::string& path, const std::string& key_path,
                                   int self, int count, Diagnostics& d) {
  std::vector<int> out;
  if (!node.IsSequence()) {
    d.report(key_path, node.Mark(), path + ": expected a list of tracker numbers (1 to " + std::to_string(count) +
                                    "), got " + describe(node));
    return out;
  }
  std::set<int> seen;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string where = path + "[" + std::to_string(i) + "]";
    const std::optional<double> v = item.IsScalar() && !is_quoted(item) ? parse_real(item.Scalar()) : std::nullopt;
    if (!v || *v != std::floor(*v) || *v < 1 || *v > count) {
      d.report(key_path, item.Mark(), where + ": expected a tracker number from 1 to " + std::to_string(count) +
                                       " (the team has " + std::to_string(count) + "), got " + describe(item));
      continue;
    }
    const int j = static_cast<int>(*v) - 1;
    if (j == self) {
      d.report(key_path, item.Mark(), where + ": a tracker cannot name itself (" + std::to_string(j + 1) + ")");
    } else if (!seen.insert(j).second) {
      d.report(key_path, item.Mark(), where + ": tracker " + std::to_string(j + 1) + " named twice");
    } else {
      out.push_back(j);
    }
  }
  return out;
}

std::string number(double v) { return CrossKeyChecks::number(v); }

// The checks that span the trackers and the team (each tracker is already valid alone).
void check_team(const YAML::Node& root, const YAML::Node& list, Scenario& sc, Diagnostics& d) {
  const std::size_t n = sc.trackers.size();
  const YAML::Node team = root["team"];
  const YAML::Mark team_mark = team ? team.Mark() : root.Mark();
  auto at_team = [&](const char* key) {
    const YAML::Node node = team && team.IsMap() ? team[key] : YAML::Node();
    return node ? node.Mark() : team_mark;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const auto& a = sc.trackers[i].initial.relative_position;
      const auto& b = sc.trackers[j].initial.relative_position;
      const double gap = std::hypot(a[0] - b[0], a[1] - b[1]);
      if (gap < kCoincidentStart) {
        d.report("trackers", list[i].Mark(),
                 "tracker " + std::to_string(i + 1) + ": starts " + number(gap) + " m from tracker " +
                     std::to_string(j + 1) + " (initial.relative_position): two trackers cannot start at one point");
        continue;
      }
      // A separation barrier cannot make safe what starts unsafe.
      for (const std::size_t k : {j, i}) {
        const Scenario& t = sc.trackers[k];
        const SeparationBarrierParams& sep = t.cbf.barriers.of<SeparationBarrierParams>();
        if (t.filter == FilterKind::cbf && sep.enabled && gap < sep.distance) {
          d.report("trackers", list[i].Mark(),
                   "tracker " + std::to_string(i + 1) + ": starts " + number(gap) + " m from tracker " +
                       std::to_string(j + 1) + ", within tracker " + std::to_string(k + 1) +
                       "'s filter.barriers.separation.distance " + number(sep.distance) +
                       " m: expected trackers that start apart");
          break;
        }
      }
    }
  }
  if (n < 2) {
    for (std::size_t i = 0; i < n; ++i) {
      if (sc.trackers[i].filter != FilterKind::cbf) continue;
      for (BarrierKind kind : enabled_team_barriers(sc.trackers[i].cbf.barriers)) {
        d.report("trackers", list[i].Mark(),
                 "tracker " + std::to_string(i + 1) + ": filter.barriers." + to_string(kind) +
                     ".enabled: a team barrier needs at least two trackers, the team has one: expected false");
      }
    }
  }
  const TeamParams& team_params = sc.team;
  if (team_params.estimation != TeamEstimation::independent) {
    const Scenario& first = sc.trackers.front();
    for (std::size_t i = 0; i < n; ++i) {
      const Scenario& t = sc.trackers[i];
      if (t.unknown != EstimationUnknown::target) {
        d.report("team.estimation", at_team("estimation"),
                 std::string("team.estimation: ") + to_string(team_params.estimation) + " estimates the target: tracker " +
                     std::to_string(i + 1) + " has estimation.unknown: tracker (expected target for every tracker)");
      } else if (t.estimator != first.estimator) {
        d.report("team.estimation", at_team("estimation"),
                 std::string("team.estimation: ") + to_string(team_params.estimation) +
                     " needs one estimator for the team: tracker 1 has " + to_string(first.estimator) + ", tracker " +
                     std::to_string(i + 1) + " " + to_string(t.estimator));
      }
      // One estimate chained through every tracker's update cannot re-run one tracker's past alone
      // (a distributed filter re-runs its own, fusing again what it heard then).
      if (team_params.estimation == TeamEstimation::centralized && (t.ranging.delay > 0.0 || t.ranging.delay_spread > 0.0)) {
        d.report("team.estimation", at_team("estimation"),
                 "team.estimation: centralized: tracker " + std::to_string(i + 1) +
                     " has late ranges (ranging.delay), which the one estimate chained through every tracker's "
                     "update cannot re-process (expected ranging.delay: 0 and delay_spread: 0, or team.estimation: "
                     "distributed or independent)");
      }
    }
  }
  if (team_params.estimation == TeamEstimation::distributed && team_params.link.message_budget > 0.0 &&
      sc.trackers.front().unknown == EstimationUnknown::target) {
    const int states = sc.trackers.front().estimator == EstimatorKind::target_singer ? 6 : 4;
    const bool with_gamma = team_params.coordination.sharing == CoordinationSharing::link;
    const int values = states + states * (states + 1) / 2 + (with_gamma ? 2 : 0);
    const int smallest = kTeamMessageHeaderBytes + 4 * values;
    if (team_params.link.message_budget < smallest) {
      d.report("team.link.message_budget", at_team("link"),
               "team.link.message_budget: expected at least " + std::to_string(smallest) + " bytes (an " +
                   std::to_string(kTeamMessageHeaderBytes) + "-byte header and " + std::to_string(values) +
                   " floats: the mean and covariance of " + std::to_string(states) + " states" +
                   (with_gamma ? ", the path parameter and its rate" : "") + "), got " +
                   number(team_params.link.message_budget));
    }
  }
  // A joint solve couples the trackers through their team barriers (separation's pairs, the team's
  // information): every tracker's filter is a CBF filter, and the team has one of them.
  if (team_params.barrier_solve == BarrierSolve::joint) {
    bool coupled = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Scenario& t = sc.trackers[i];
      if (t.filter != FilterKind::cbf) {
        d.report("team.barrier_solve", at_team("barrier_solve"),
                 "team.barrier_solve: joint solves every tracker's filter together: tracker " + std::to_string(i + 1) +
                     " has filter.type: " + to_string(t.filter) + " (expected cbf on every tracker, or barrier_solve: "
                     "per_tracker)");
        coupled = true;  // said
        break;
      }
      coupled = coupled || !enabled_team_barriers(t.cbf.barriers).empty();
    }
    if (!coupled)
      d.report("team.barrier_solve", at_team("barrier_solve"),
               "team.barrier_solve: joint solves the team's barriers together, and no tracker has one (expected "
               "filter.barriers.separation or filter.barriers.team_information enabled, or barrier_solve: per_tracker)");
  }
  const double dt = sc.simulation.dt;
  auto whole_steps = [&](double seconds, const char* key, const char* section) {
    const double steps = seconds / dt;
    if (std::fabs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps)) {
      d.report(key, at_team(section), std::string(key) + ": expected a whole number of simulation.dt (" + number(dt) +
                                          " s), got " + number(seconds));
    }
  };
  whole_steps(team_params.link.period, "team.link.period", "link");
  whole_steps(team_params.link.first_message, "team.link.first_message", "link");
  if (team_params.coordination.sharing == CoordinationSharing::link &&
      team_params.estimation != TeamEstimation::distributed) {
    d.report("team.coordination.sharing", at_team("coordination"),
             std::string("team.coordination.sharing: link carries the path parameters in the estimates' messages, "
                         "and team.estimation ") +
                 to_string(team_params.estimation) + " sends none: expected team.estimation: distributed, or sharing: ideal");
  }
  // Ranges between trackers: both ends estimate their own positions (a tracker that knows its
  // own learns nothing from a teammate's range, and sends no estimate of its position).
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<int>& to = team_params.ranges_to[i];
    if (to.empty()) continue;
    const YAML::Node entry_node = list[i][kRangesTo];
    const YAML::Mark mark = entry_node ? entry_node.Mark() : list[i].Mark();
    const std::string key = "trackers[" + std::to_string(i + 1) + "].ranges_to";
    const Scenario& t = sc.trackers[i];
    if (t.unknown != EstimationUnknown::tracker) {
      d.report("trackers." + std::to_string(i + 1) + ".ranges_to", mark,
               key + ": tracker " + std::to_string(i + 1) +
                   " has estimation.unknown: target and knows its own position, so a range to a teammate tells it "
                   "nothing: expected estimation.unknown: tracker, or no ranges_to");
    }
    for (int j : to) {
      if (sc.trackers[static_cast<std::size_t>(j)].unknown != EstimationUnknown::tracker) {
        d.report("trackers." + std::to_string(i + 1) + ".ranges_to", mark,
                 key + ": tracker " + std::to_string(j + 1) +
                     " has estimation.unknown: target and sends no estimate of its own position to range against: "
                     "expected estimation.unknown: tracker for every tracker ranged");
      }
    }
  }
  if (team_params.has_tracker_ranges()) {
    whole_steps(team_params.tracker_ranges.period, "team.tracker_ranges.period", "tracker_ranges");
    whole_steps(team_params.tracker_ranges.first_range, "team.tracker_ranges.first_range", "tracker_ranges");
  }
  if (team_params.coordination.gain > 0.0 || team_params.coordination.even_spacing) {
    for (std::size_t i = 0; i < n; ++i) {
      if (sc.trackers[i].nominal != NominalKind::pursuit_circle) {
        d.report("team.coordination", at_team("coordination"),
                 "team.coordination: coordinates the path parameters of pursuit_circle: tracker " +
                     std::to_string(i + 1) + " has controller.nominal " + to_string(sc.trackers[i].nominal));
      }
    }
  }
}

}  // namespace

void refuse_team_barriers(const YAML::Node& root, const Scenario& sc, Diagnostics& d) {
  if (sc.filter != FilterKind::cbf) return;
  for (BarrierKind kind : enabled_team_barriers(sc.cbf.barriers)) {
    const std::string path = std::string("filter.barriers.") + to_string(kind) + ".enabled";
    YAML::Mark mark = root.Mark();
    const YAML::Node filter = root["filter"];
    if (filter && filter.IsMap() && filter["barriers"] && filter["barriers"].IsMap()) {
      const YAML::Node b = filter["barriers"][to_string(kind)];
      if (b && b.IsMap() && b["enabled"]) mark = b["enabled"].Mark();
    }
    d.report(path, mark, path + ": barrier " + std::string(to_string(kind)) +
                             " keeps a team's trackers apart or spread, and this scenario has one tracker (a team "
                             "lists its `trackers:`): expected false");
  }
}

bool is_team_document(const YAML::Node& root) { return root.IsMap() && (root["trackers"] || root["team"]); }

void read_team_scenario(const YAML::Node& root, Scenario& sc, Diagnostics& d, LimitPolicy limits) {
  YAML::Node base = YAML::Clone(root);
  base.remove("trackers");
  base.remove("team");
  {
    MapReader reader(d, base, "", base.Mark());
    reader.set_limit_policy(limits);
    read_scenario(reader, sc);
    reader.finish();
  }
  if (root["team"]) {
    MapReader team(d, root["team"], "team", root["team"].Mark());
    team.set_limit_policy(limits);
    KeyReader keys{team};
    declare_keys(keys, sc.team);
    team.finish();
  }
  const YAML::Node list = root["trackers"];
  if (!list) {
    d.report("trackers", root["team"].Mark(), "team: a team needs its trackers (a `trackers:` list beside `team:`)");
    return;
  }
  if (!list.IsSequence() || list.size() == 0) {
    d.report("trackers", list.Mark(),
             "trackers: expected a list of at least one tracker (each a map of its own settings), got " + describe(list));
    return;
  }
  if (list.size() > static_cast<std::size_t>(kMaxTrackers)) {
    d.report("trackers", list.Mark(), "trackers: expected at most " + std::to_string(kMaxTrackers) + " trackers, got " +
                                          std::to_string(list.size()));
    return;
  }
  if (!d.empty()) return;  // the top level's problems would be found again in every tracker
  const int count = static_cast<int>(list.size());
  sc.trackers.assign(list.size(), Scenario());
  sc.team.hears.assign(list.size(), {});
  sc.team.follows.assign(list.size(), {});
  sc.team.ranges_to.assign(list.size(), {});
  for (int i = 0; i < count; ++i) {
    const YAML::Node entry = list[static_cast<std::size_t>(i)];
    const std::string name = "tracker " + std::to_string(i + 1);
    if (!entry.IsMap()) {
      d.report("trackers", entry.Mark(), name + ": expected a map of the tracker's settings, got " + describe(entry));
      continue;
    }
    for (const auto& kv : entry) {
      if (kv.first.IsScalar() && is_team_key(kv.first.Scalar())) {
        d.report("trackers", kv.first.Mark(),
                 name + ": " + kv.first.Scalar() + " is the team's (one target, one clock, one seed): set it at the top level");
      }
    }
    if (entry["noise"] && entry["noise"].IsMap() && entry["noise"]["seed"]) {
      d.report("trackers", entry["noise"]["seed"].Mark(),
               name + ": noise.seed is the team's: each tracker's streams derive from the top level's seed");
    }
    if (count > 1) {
      sc.team.hears[static_cast<std::size_t>(i)] = {(i + 1) % count};
      sc.team.follows[static_cast<std::size_t>(i)] = {(i + count - 1) % count};
    }
    if (entry[kHears]) {
      sc.team.hears[static_cast<std::size_t>(i)] =
          read_tracker_list(entry[kHears], "trackers[" + std::to_string(i + 1) + "].hears",
                            "trackers." + std::to_string(i + 1) + ".hears", i, count, d);
    }
    if (entry[kFollows]) {
      sc.team.follows[static_cast<std::size_t>(i)] =
          read_tracker_list(entry[kFollows], "trackers[" + std::to_string(i + 1) + "].follows",
                            "trackers." + std::to_string(i + 1) + ".follows", i, count, d);
    }
    if (entry[kRangesTo]) {
      sc.team.ranges_to[static_cast<std::size_t>(i)] =
          read_tracker_list(entry[kRangesTo], "trackers[" + std::to_string(i + 1) + "].ranges_to",
                            "trackers." + std::to_string(i + 1) + ".ranges_to", i, count, d);
    }
    const YAML::Node doc = merged(base, entry, true);
    Scenario& tracker = sc.trackers[static_cast<std::size_t>(i)];
    tracker.source_path = sc.source_path;
    tracker.name = sc.name + "/" + name;
    d.set_context(name + ": ", "trackers." + std::to_string(i + 1));
    MapReader reader(d, doc, "", entry.Mark());
    reader.set_limit_policy(limits);
    read_scenario(reader, tracker);
    reader.finish();
    d.set_context("");
    tracker.name = sc.name + "/tracker" + std::to_string(i + 1);
    tracker.noise.seed = sc.noise.seed;
    if (sc.team.coordination.even_spacing && tracker.nominal == NominalKind::pursuit_circle) {
      tracker.nominals.of<PursuitCircleParams>().phase = 2.0 * std::numbers::pi * i / count;
    }
  }
  if (d.empty()) check_team(root, list, sc, d);
}

}  // namespace obs_track::io
