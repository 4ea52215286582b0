#pragma once
// A run's timeseries.csv written as the run goes: each row is formatted when its sample is
// made and the text goes to the file's temporary in blocks, so a run holds one block, not its
// whole timeseries (twice: rows and text, as before). commit() publishes the complete file by
// rename (io/atomic_file.hpp); a run that fails, or a writer destroyed without commit, leaves
// the final name untouched and no temporary. The bytes are those of io::timeseries_csv.

#include <filesystem>
#include <string>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/sim/sample_sink.hpp"

namespace obs_track::io {

class TimeseriesWriter final : public SampleSink {
 public:
  // Creates the temporary now: an unwritable directory is found before the run. Throws WriteError.
  explicit TimeseriesWriter(const std::filesystem::path& path);

  void begin(const RunLabels& labels) override;
  void add(const SampleRecord& sample) override;  // throws WriteError (a full disk, say)
  // Writes what is left and flushes it to the device, leaving only the rename to commit(): a
  // full disk shows here, before anything of a set is replaced. Throws WriteError.
  void finish();
  void commit();                                   // throws WriteError

 private:
  void flush();

  AtomicFileWriter file_;
  std::string block_;
};

}  // namespace obs_track::io
