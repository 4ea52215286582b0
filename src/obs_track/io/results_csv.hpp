#pragma once
// CSV renderings of a run (docs/model/settings.md, "Output files"). Numbers are printed with a fixed format and no
// locale, and nothing depends on the clock except the summary's clock-dependent columns (metrics.hpp), so the timeseries
// of a scenario and seed is byte-identical from run to run.

#include <cstdint>
#include <string>

#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/run_record.hpp"

namespace obs_track::io {

// The timeseries: its header line from the run's labels, then a line per sample (both with
// their newline). timeseries_csv is the whole file of a stored record; a run streams the same
// lines through io/timeseries_writer.hpp.
std::string timeseries_header(const RunLabels& labels);
void append_timeseries_row(std::string& out, const SampleRecord& sample);
std::string timeseries_csv(const RunRecord& record);

struct SummaryRow {
  std::string scenario;  // the scenario file's path as given
  RunLabels labels;
  std::uint64_t seed = 0;
  RunMetrics metrics;
};

std::string summary_csv_header();
std::string summary_csv_line(const SummaryRow& row);

// Quote a CSV field when it needs it (commas, quotes, newlines).
std::string csv_field(const std::string& text);

// "%.12g" (byte for byte): enough digits for plots and tables, compact for 1251-row files.
void append_number(std::string& out, double value);

}  // namespace obs_track::io
