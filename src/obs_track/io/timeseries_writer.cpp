#include "obs_track/io/timeseries_writer.hpp"

#include "obs_track/io/results_csv.hpp"

namespace obs_track::io {

namespace {

// Large enough that the write calls cost nothing beside the formatting (about 600 rows of a
// glider run), small enough to be no memory to speak of.
constexpr std::size_t kBlockBytes = 256 * 1024;

}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path) : file_(path) {
  block_.reserve(kBlockBytes + 4096);
}

void TimeseriesWriter::begin(const RunLabels& labels) { block_ += timeseries_header(labels); }

void TimeseriesWriter::add(const SampleRecord& sample) {
  append_timeseries_row(block_, sample);
  if (block_.size() >= kBlockBytes) flush();
}

void TimeseriesWriter::flush() {
  file_.write(block_);
  block_.clear();
}

void TimeseriesWriter::finish() {
  flush();
  file_.finish();
}

void TimeseriesWriter::commit() {
  flush();
  file_.commit();
}

}  // namespace obs_track::io
