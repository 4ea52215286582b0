#pragma once
// Where a run's rows go as the loop makes them. The loop keeps no rows of its own: a run's
// memory does not grow with its length unless its sink keeps them (CollectingSink, for tests
// and short runs). The timeseries file is a sink (io/timeseries_writer.hpp), as is the
// benchmark's record of the applied inputs.

#include <vector>

#include "obs_track/sim/run_record.hpp"

namespace obs_track {

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Once, before the first sample.
  virtual void begin(const RunLabels& /*labels*/) {}
  // Every sample, in order; the sample is complete (its Gramian score included). The reference
  // is valid only during the call: the loop reuses the object for the next sample.
  virtual void add(const SampleRecord& sample) = 0;
};

// Keeps nothing: for runs whose statistics are all that is wanted (tables, Monte Carlo).
class DiscardingSink final : public SampleSink {
 public:
  void add(const SampleRecord&) override {}
};

// Keeps every row.
class CollectingSink final : public SampleSink {
 public:
  void add(const SampleRecord& sample) override { samples.push_back(sample); }
  std::vector<SampleRecord> samples;
};

}  // namespace obs_track
