#pragma once
// A team sink that keeps everything a team's run hands it (sim/team_record.hpp): its labels, the
// team's row and every tracker's row at every sample, for the team tests to compare.

#include <vector>

#include "obs_track/sim/team_record.hpp"

namespace obs_track::test {

struct KeepingTeamSink final : obs_track::TeamSink {
  obs_track::TeamLabels labels;
  std::vector<obs_track::TeamSample> team;
  std::vector<std::vector<obs_track::SampleRecord>> trackers;
  void begin(const obs_track::TeamLabels& l) override { labels = l; }
  void add(const obs_track::TeamSample& t, const std::vector<const obs_track::SampleRecord*>& rows) override {
    team.push_back(t);
    trackers.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) trackers[i].push_back(*rows[i]);
  }
};

}  // namespace obs_track::test
