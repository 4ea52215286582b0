#pragma once
// The paper's table layout (Tables I-III) in Markdown: one column per scenario, rows for the
// error statistics and the observability score; each cell "mean ± std" over the seeds, with
// the paper's number beside ours where it is known.

#include <map>
#include <string>
#include <vector>

#include "obs_track/report/column_stats.hpp"

namespace obs_track {

struct TableColumn {
  std::string title;     // e.g. the scenario name
  std::string filter;    // "none" | "cbf"
  std::string feedback;  // "state" | "output"
  std::string controller;
  std::map<std::string, ColumnStats> stats;  // by metric column name
  int seeds = 0;
  int failed = 0;
  std::map<std::string, double> paper;  // the paper's values by metric column name (may be empty)
};

std::string markdown_table(const std::vector<TableColumn>& columns);

}  // namespace obs_track
