#include "obs_track/report/markdown_table.hpp"

#include <cstdio>

namespace obs_track {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string value(const TableColumn& c, const std::string& key, int digits) {
  auto it = c.stats.find(key);
  if (it == c.stats.end() || it->second.count == 0) return "-";
  std::string s = fixed(it->second.mean, digits);
  if (it->second.count > 1) s += " ± " + fixed(it->second.std, digits);
  return s;
}

std::string paper(const TableColumn& c, const std::string& key, int digits) {
  auto it = c.paper.find(key);
  return it == c.paper.end() ? "" : fixed(it->second, digits);
}

std::string cell(const TableColumn& c, const std::string& key, int digits) {
  std::string s = value(c, key, digits);
  const std::string p = paper(c, key, digits);
  if (!p.empty()) s += " (paper " + p + ")";
  return s;
}

std::string max_mean_cell(const TableColumn& c, const std::string& max_key, const std::string& mean_key) {
  std::string s = value(c, max_key, 2) + " / " + value(c, mean_key, 2);
  const std::string pmax = paper(c, max_key, 2), pmean = paper(c, mean_key, 2);
  if (!pmax.empty() && !pmean.empty()) s += " (paper " + pmax + "/" + pmean + ")";
  return s;
}

}  // namespace

std::string markdown_table(const std::vector<TableColumn>& columns) {
  std::string out = "| |";
  std::string rule = "|---|";
  for (const auto& c : columns) {
    out += " " + c.title + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  auto row = [&](const std::string& label, auto&& f) {
    out += "| " + label + " |";
    for (const auto& c : columns) out += " " + f(c) + " |";
    out += "\n";
  };
  row("controller", [](const TableColumn& c) { return c.controller; });
  row("CBF", [](const TableColumn& c) { return std::string(c.filter == "cbf" ? "yes" : "no"); });
  row("Feedback type", [](const TableColumn& c) { return c.feedback; });
  row("seeds (failed)", [](const TableColumn& c) {
    return std::to_string(c.seeds) + (c.failed ? " (" + std::to_string(c.failed) + " failed)" : "");
  });
  row("max / mean ‖κ_e‖ (m)", [](const TableColumn& c) { return max_mean_cell(c, "est_err_max_m", "est_err_mean_m"); });
  row("min ‖τ_e‖ (m)", [](const TableColumn& c) { return cell(c, "track_err_min_m", 4); });
  row("max ‖τ_e‖ (m)", [](const TableColumn& c) { return cell(c, "track_err_max_m", 4); });
  row("mean ‖τ_e‖ (m)", [](const TableColumn& c) { return cell(c, "track_err_mean_m", 4); });
  row("Observability score (s)", [](const TableColumn& c) { return cell(c, "obs_score_s", 2); });
  row("score on estimate (s)", [](const TableColumn& c) { return cell(c, "obs_score_est_s", 2); });
  row("score, full O (s)", [](const TableColumn& c) { return cell(c, "obs_score_full_s", 2); });
  row("filter infeasible steps", [](const TableColumn& c) { return cell(c, "filter_infeasible_steps", 1); });
  return out;
}

}  // namespace obs_track
