#include "obs_track/sweep/aggregate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "obs_track/report/column_stats.hpp"

#include "obs_track/io/results_csv.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sweep/csv_line.hpp"

namespace obs_track::sweep {

double student_t_975(std::size_t dof) {
  static constexpr std::array<double, 30> kTable{
      12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851, 2.364624252, 2.306004135,
      2.262157163,  2.228138852, 2.200985160, 2.178812830, 2.160368656, 2.144786688, 2.131449546, 2.119905299,
      2.109815578,  2.100922040, 2.093024054, 2.085963447, 2.079613845, 2.073873068, 2.068657610, 2.063898562,
      2.059538553,  2.055529439, 2.051830516, 2.048407142, 2.045229642, 2.042272456};
  if (dof >= 1 && dof <= kTable.size()) return kTable[dof - 1];
  // Cornish-Fisher expansion of t around the normal quantile (Abramowitz & Stegun 26.7.5).
  const double z = 1.959963984540054, v = static_cast<double>(dof);
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

namespace {

// A grid point's statistics from its ok runs' metrics (two passes), as summarize() gives them.
MetricSummary summary_of(const ColumnStats& st) {
  MetricSummary s;
  s.count = static_cast<std::size_t>(st.count);
  if (s.count == 0) return s;
  s.mean = st.mean;
  if (s.count > 1) {
    s.std = st.std;
    const double half = student_t_975(s.count - 1) * s.std / std::sqrt(static_cast<double>(s.count));
    s.ci95_lo = s.mean - half;
    s.ci95_hi = s.mean + half;
  }
  s.min = st.min;
  s.max = st.max;
  return s;
}

}  // namespace

MetricSummary summarize(const std::vector<double>& values) { return summary_of(column_stats(values)); }

AggregateCsvWriter::AggregateCsvWriter(const std::filesystem::path& spill_dir) : spill_dir_(spill_dir) {}

std::string AggregateCsvWriter::header(const SweepPlan& plan) const {
  std::string out = "group";
  for (const std::string& k : plan.keys) append_field(out, io::csv_field(k));
  out += ",runs,ok,failed";
  for (const std::string& name : result_column_names(plan))
    for (const char* stat : {"mean", "std", "ci95_lo", "ci95_hi", "min", "max"}) {
      append_field(out, name);
      out += '_';
      out += stat;
    }
  return out + "\n";
}

void AggregateCsvWriter::add(const RunRow& row) {
  ++runs_;
  if (row.status != "ok") return;
  ++ok_;
  if (!values_) values_.emplace(spill_dir_);
  values_->write(std::string_view(reinterpret_cast<const char*>(row.metrics.data()), row.metrics.size() * sizeof(double)));
}

std::string AggregateCsvWriter::end_group(const SweepPlan& plan, std::size_t group) {
  const std::size_t columns = result_column_names(plan).size();
  ColumnStatsTwoPass stats(columns);
  const std::size_t record = columns * sizeof(double);
  std::vector<double> row(columns);
  auto each = [&](auto&& visit) {
    if (!values_) return;
    values_->read_all(
        [&](std::string_view piece) {
          for (std::size_t at = 0; at + record <= piece.size(); at += record) {
            std::memcpy(row.data(), piece.data() + at, record);
            visit(row.data());
          }
        },
        record * 4096);
  };
  each([&](const double* r) { stats.first(r); });
  stats.end_first();
  each([&](const double* r) { stats.second(r); });
  std::string out = std::to_string(group);
  for (const std::string& v : plan.group_values[group]) append_field(out, io::csv_field(v));
  for (std::size_t count : {runs_, ok_, runs_ - ok_}) append_field(out, std::to_string(count));
  for (std::size_t c = 0; c < columns; ++c) {
    const MetricSummary s = summary_of(stats.stats(c));
    const bool spread = s.count > 1;
    for (auto [value, shown] : {std::pair{s.mean, s.count > 0}, {s.std, spread}, {s.ci95_lo, spread},
                                {s.ci95_hi, spread}, {s.min, s.count > 0}, {s.max, s.count > 0}}) {
      out += ',';
      if (shown) io::append_number(out, value);
    }
  }
  if (values_) values_->clear();  // one file for every grid point in turn
  runs_ = ok_ = 0;
  return out + "\n";
}

}  // namespace obs_track::sweep
