#pragma once
// What `obs_track table` keeps of each run until its statistics, single trackers' and teams'
// alike: per scenario one fixed-size record per seed in a nameless spill file (its seed's bits,
// whether it ran, its columns), read back twice for the statistics (ColumnStatsTwoPass, bit for
// bit what column_stats gives), the first pass also writing --runs. Memory is a block's records,
// whatever --seeds says.

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/spill_file.hpp"
#include "obs_track/report/column_stats.hpp"

namespace obs_track::cli {

struct RunRecordLayout {
  std::size_t columns = 0;
  std::size_t doubles() const { return columns + 2; }
  std::size_t bytes() const { return doubles() * sizeof(double); }

  // `values`: the run's `columns` numbers, or nullptr when it failed.
  void append(std::string& out, std::uint64_t seed, const double* values) const {
    std::vector<double> row(doubles(), 0.0);
    std::memcpy(&row[0], &seed, sizeof seed);
    row[1] = values ? 1.0 : 0.0;
    if (values) std::memcpy(&row[2], values, columns * sizeof(double));
    out.append(reinterpret_cast<const char*>(row.data()), bytes());
  }
  // Calls visit(seed, ok, values) for every record of a piece read back (whole records only).
  template <class Visit>
  void each(std::string_view piece, Visit&& visit) const {
    std::vector<double> row(doubles());
    for (std::size_t at = 0; at + bytes() <= piece.size(); at += bytes()) {
      std::memcpy(row.data(), piece.data() + at, bytes());
      std::uint64_t seed = 0;
      std::memcpy(&seed, &row[0], sizeof seed);
      visit(seed, row[1] != 0.0, row.data() + 2);
    }
  }
};

// --runs: "scenario,seed,<columns>" and one line per run, the columns empty when it failed,
// written out by the MiB and published with the table's other outputs.
class RunsCsv {
 public:
  RunsCsv(const std::string& path, const std::vector<std::string>& columns) {
    if (path.empty()) return;
    file_.emplace(path);
    rows_ = "scenario,seed";
    for (const std::string& c : columns) rows_ += "," + c;
    rows_ += "\n";
  }
  bool wanted() const { return file_.has_value(); }
  void add(const std::string& scenario_field, std::uint64_t seed, bool ok, const double* values, std::size_t columns) {
    if (!file_) return;
    rows_ += scenario_field + "," + std::to_string(seed);
    for (std::size_t c = 0; c < columns; ++c) {
      rows_ += ',';
      if (ok) io::append_number(rows_, values[c]);
    }
    rows_ += '\n';
    if (rows_.size() >= (std::size_t(1) << 20)) {
      file_->write(rows_);
      rows_.clear();
    }
  }
  void finish() {
    if (!file_) return;
    file_->write(rows_);
    file_->finish();
  }
  void commit() {
    if (file_) file_->commit();
  }

 private:
  std::optional<io::AtomicFileWriter> file_;
  std::string rows_;
};

// A scenario's statistics from its records: the first pass (every record also to --runs, in
// seed order), then the second.
inline ColumnStatsTwoPass record_statistics(io::SpillFile& records, const RunRecordLayout& layout, RunsCsv& runs,
                                            const std::string& scenario_field) {
  ColumnStatsTwoPass stats(layout.columns);
  const std::size_t chunk = layout.bytes() * 4096;
  records.read_all(
      [&](std::string_view piece) {
        layout.each(piece, [&](std::uint64_t seed, bool ok, const double* values) {
          if (ok) stats.first(values);
          runs.add(scenario_field, seed, ok, values, layout.columns);
        });
      },
      chunk);
  stats.end_first();
  records.read_all(
      [&](std::string_view piece) {
        layout.each(piece, [&](std::uint64_t, bool ok, const double* values) {
          if (ok) stats.second(values);
        });
      },
      chunk);
  return stats;
}

}  // namespace obs_track::cli
