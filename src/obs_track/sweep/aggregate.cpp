#include "obs_track/sweep/aggregate.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

MetricSummary summarize(const std::vector<double>& values) {
  MetricSummary s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0;
  for (double x : values) sum += x;
  s.mean = sum / static_cast<double>(s.count);
  double squares = 0.0;
  for (double x : values) squares += (x - s.mean) * (x - s.mean);
  if (s.count > 1) {
    s.std = std::sqrt(squares / static_cast<double>(s.count - 1));
    const double half = student_t_975(s.count - 1) * s.std / std::sqrt(static_cast<double>(s.count));
    s.ci95_lo = s.mean - half;
    s.ci95_hi = s.mean + half;
  }
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

std::string aggregate_csv(const SweepPlan& plan, const std::vector<RunRow>& rows) {
  const std::vector<MetricColumn>& columns = metric_columns();
  std::string out = "group";
  for (const std::string& k : plan.keys) append_field(out, io::csv_field(k));
  out += ",runs,ok,failed";
  for (const MetricColumn& c : columns)
    for (const char* stat : {"mean", "std", "ci95_lo", "ci95_hi", "min", "max"}) {
      append_field(out, c.name);
      out += '_';
      out += stat;
    }
  out += "\n";

  // Runs of one group are contiguous in the plan, but collect them by index to rely on nothing.
  std::vector<std::vector<std::size_t>> members(plan.group_values.size());
  for (const PlannedRun& r : plan.runs) members[r.group].push_back(r.index);
  for (std::size_t g = 0; g < members.size(); ++g) {
    std::size_t ok = 0;
    std::vector<std::vector<double>> values(columns.size());
    for (std::size_t i : members[g]) {
      if (rows[i].status != "ok") continue;
      ++ok;
      for (std::size_t c = 0; c < columns.size(); ++c) values[c].push_back(rows[i].metrics[c]);
    }
    out += std::to_string(g);
    for (const std::string& v : plan.group_values[g]) append_field(out, io::csv_field(v));
    for (std::size_t count : {members[g].size(), ok, members[g].size() - ok}) append_field(out, std::to_string(count));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const MetricSummary s = summarize(values[c]);
      const bool spread = s.count > 1;
      for (auto [value, shown] : {std::pair{s.mean, s.count > 0}, {s.std, spread}, {s.ci95_lo, spread},
                                  {s.ci95_hi, spread}, {s.min, s.count > 0}, {s.max, s.count > 0}}) {
        out += ',';
        if (shown) io::append_number(out, value);
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace obs_track::sweep
