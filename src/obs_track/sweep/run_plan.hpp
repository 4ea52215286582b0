#pragma once
// The runs of a sweep: every grid point of the axes (crossed in order, zipped keys together)
// times every replicate seed, each with a stable index, a directory name made of its values,
// and a noise seed derived from the base scenario's seed and its values alone. Nothing here
// depends on how many threads or shards will run it, so neither can change a result.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/scenario/scenario_limits.hpp"
#include "obs_track/io/sweep_file.hpp"

namespace obs_track::sweep {

struct PlannedRun {
  std::size_t index = 0;            // position in runs.csv
  std::string name;                 // its directory under the sweep's output directory
  std::size_t group = 0;            // its grid point (the runs that differ only in the seed)
  std::optional<std::uint64_t> replicate;  // its value of the seeds axis, if the sweep has one
  std::uint64_t seed = 0;           // the noise seed it runs with
  std::uint64_t scenario_hash = 0;  // of its resolved scenario, so a resume notices any change
};

// The runs of a plan, indexed as a vector is (a run by value): a planned sweep's are made on
// demand from its grid and its seeds, so that a plan holds a hash per run and nothing else per
// run (memory that does not grow with the seeds beyond 8 bytes each); a plan read back from
// plan.csv holds its runs as read.
class PlannedRuns {
 public:
  // What a planned sweep's runs are made from.
  struct Grid {
    std::vector<std::string> keys, short_keys;
    std::vector<std::vector<std::string>> group_values;
    std::vector<std::uint64_t> group_seeds;                // each grid point's base noise seed
    std::optional<std::vector<std::uint64_t>> replicates;  // the seeds axis, if the sweep has one
    SeedMode seed_mode = SeedMode::common;
    std::vector<std::uint64_t> hashes;                     // per run, once planned
    std::size_t per_group() const { return replicates ? replicates->size() : 1; }
  };

  PlannedRuns() = default;
  explicit PlannedRuns(std::shared_ptr<const Grid> grid) : grid_(std::move(grid)) {}

  std::size_t size() const { return grid_ ? grid_->group_values.size() * grid_->per_group() : stored_.size(); }
  bool empty() const { return size() == 0; }
  PlannedRun operator[](std::size_t index) const;
  PlannedRun front() const { return (*this)[0]; }
  void push_back(PlannedRun run) { stored_.push_back(std::move(run)); }  // a plan read back

  class iterator {
   public:
    using value_type = PlannedRun;
    using difference_type = std::ptrdiff_t;
    iterator(const PlannedRuns* runs, std::size_t index) : runs_(runs), index_(index) {}
    PlannedRun operator*() const { return (*runs_)[index_]; }
    iterator& operator++() {
      ++index_;
      return *this;
    }
    bool operator!=(const iterator& other) const { return index_ != other.index_; }
    bool operator==(const iterator& other) const { return index_ == other.index_; }

   private:
    const PlannedRuns* runs_;
    std::size_t index_;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size()}; }

 private:
  std::shared_ptr<const Grid> grid_;
  std::vector<PlannedRun> stored_;
};

struct SweepPlan {
  std::vector<std::string> keys;                       // varied scenario keys, axis order
  std::vector<std::vector<std::string>> group_values;  // per grid point, one text per key
  std::vector<Scenario> groups;                        // per grid point, resolved (base seed)
  PlannedRuns runs;                                    // grid points in order, seeds fastest
  bool has_replicates = false;
  bool timeseries = true;
  // A sweep of teams (scenarios with trackers:, docs/model/teams.md): each grid point's number of
  // trackers, and the largest, whose tracker<i>_ columns runs.csv and aggregate.csv carry (0: a
  // sweep of one tracker, group_trackers empty). plan.csv holds them, so collect lays out the
  // tables from the output directory alone.
  std::vector<std::size_t> group_trackers;
  std::size_t team_trackers = 0;
  bool team() const { return team_trackers > 0; }
};

// Applies, to the base scenario, the sweep's fixed settings, then `overrides` (the command
// line's --set), then each grid point's values, all through the scenario loader's --set path,
// so every value is checked as if written in a scenario file. Problems with a value written in
// the sweep file are reported at its line there. Throws io::ScenarioError with all problems.
// `limits` applies the scenario limits of scenario_limits.hpp to every grid point (--force lifts them).
// More runs than this are refused before any grid point is resolved (resolving is about 0.1 ms
// a point): the limit on work (scenario_limits.hpp) is what a sweep of fewer runs meets.
inline constexpr double kMaxRuns = 1e7;
// More grid points than this are refused before any is resolved unless limits are lifted.
inline constexpr double kMaxGridPoints = 1e5;
SweepPlan plan_sweep(const SweepSpec& spec, const std::vector<std::string>& overrides,
                     LimitPolicy limits = LimitPolicy::enforce);

// The scenario a run simulates: its grid point's, with its seed.
Scenario run_scenario(const SweepPlan& plan, const PlannedRun& run);

// common: the replicate's seed (the base seed without a seeds axis), so every grid point sees
// the same noise for a given replicate, as the paper's four cases do. per_run: that seed mixed
// (SplitMix64) with a hash of the run's values, so each grid point has its own noise.
std::uint64_t derive_run_seed(SeedMode mode, std::uint64_t base_seed, std::optional<std::uint64_t> replicate,
                              const std::vector<std::string>& keys, const std::vector<std::string>& values);

// "--shard I/N": shard I (1-based) of N takes the runs whose index is I-1 modulo N, so each
// shard gets a share of every region of the grid.
struct Shard {
  std::size_t index = 1, count = 1;
  bool contains(const PlannedRun& run) const { return run.index % count == index - 1; }
};
std::optional<Shard> parse_shard(const std::string& text);

// plan.csv: one line per run (index, name, group, seed, scenario hash, for a team its number of
// trackers, the varied values).
// Written once into the output directory; a rerun must find the same text. write_plan_csv
// hands it to `piece` in pieces of about a megabyte (a plan of millions of runs is never held
// whole); plan_csv gives it whole.
void write_plan_csv(const SweepPlan& plan, const std::function<void(std::string_view)>& piece);
std::string plan_csv(const SweepPlan& plan);

// FNV-1a, 64 bits: a stable hash of text (std::hash may differ between builds).
std::uint64_t fnv1a(std::string_view text);

// Reads plan.csv back (collect has only the output directory): keys, grid values and runs,
// without the resolved scenarios. Throws std::runtime_error on a malformed file.
SweepPlan parse_plan_csv(const std::string& text);

// The same, a line at a time, for a plan too large to hold: header() with the first line fills
// `plan`'s keys; run() with each later line (numbered from 1) gives its run, and the first run
// of a grid point adds the point's values to plan.group_values. Runs must come in index order,
// each grid point's together. Throws std::runtime_error "plan.csv:LINE: ..." on a malformed line.
class PlanCsvReader {
 public:
  void header(std::string_view line, SweepPlan& plan);
  PlannedRun run(std::string_view line, std::size_t line_number, SweepPlan& plan);
  bool team() const { return fixed_ > kFixedFields; }  // after header(): a plan of teams (its team_size column)

 private:
  static constexpr std::size_t kFixedFields = 5;  // run,name,group,seed,scenario_hash
  std::size_t fields_ = 0, fixed_ = 0, next_index_ = 0;
};

}  // namespace obs_track::sweep
