#pragma once
// A team's files (docs/model/teams.md, "Outputs"), written as the run goes like a tracker's
// timeseries (io/timeseries_writer.hpp): timeseries.csv, the team's row per sample, and
// trackers.csv, one row per tracker per sample (long form: the same columns whatever the
// vehicles). Both go to temporaries and are published by commit(). The summary is one row: the
// team's columns, then every tracker's summary columns prefixed tracker<i>_.

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/sim/team_record.hpp"

namespace obs_track::io {

class TeamFilesWriter final : public TeamSink {
 public:
  explicit TeamFilesWriter(const std::filesystem::path& directory);  // throws WriteError
  void begin(const TeamLabels& labels) override;
  void add(const TeamSample& team, const std::vector<const SampleRecord*>& trackers) override;
  void finish();
  void commit();

 private:
  void flush();
  AtomicFileWriter team_file_, trackers_file_;
  std::string team_block_, trackers_block_;
  std::vector<long> heading_index_;  // per tracker, psi's place in its state (-1: none)
};

// The team's own summary columns (after scenario, seed, estimation, fusion), in order.
struct TeamMetricColumn {
  const char* name;
  double TeamMetrics::*member;
};
std::span<const TeamMetricColumn> team_metric_columns();
// Whether a team column may be NaN by design: the means of tracker columns that may be
// (sim/metrics.hpp: no target estimate, no truth to score against), separation for one tracker.
bool team_column_may_be_nan(const std::string& name);

// A team's numbers as `obs_track table` and a sweep's runs.csv hold them: the team's columns,
// then every metric of trackers 1 to `trackers` (the largest team of the table or sweep) named
// tracker<i>_<metric>; team_result_values gives them in that order, NaN past the team's last tracker.
std::vector<std::string> team_result_columns(std::size_t trackers);
std::vector<double> team_result_values(const TeamResult& result, std::size_t trackers);

// A row's values as the files hold them (Python's arrays take the same): the team's after its
// t, a tracker's after its t and tracker number and before its filter_status; `heading`: psi's
// place in the tracker's state (heading_index; -1: none, NaN written).
using TeamRowValues = std::array<double, 11>;
using TrackerRowValues = std::array<double, 16>;
TeamRowValues team_row_values(const TeamSample& team);
long heading_index(const RunLabels& labels);
TrackerRowValues tracker_row_values(const SampleRecord& sample, long heading);

std::string team_summary_header(const TeamResult& result);
std::string team_summary_line(const std::string& scenario, std::uint64_t seed, const TeamResult& result);

// The long form's columns, in order.
const std::vector<std::string>& tracker_row_columns();
// The team timeseries' columns, in order.
const std::vector<std::string>& team_row_columns();

}  // namespace obs_track::io
