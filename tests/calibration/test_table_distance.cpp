#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/calibration/table_distance.hpp"

using namespace obs_track::calibration;

TEST_CASE("the table distance on a constructed table has its known value", "[calibration]") {
  const TableValues paper{{"a", {{"x", 1.0}, {"y", 2.0}, {"z", 0.002}}}, {"b", {{"x", 10.0}}}};
  // a.x: e times the paper's (ln 1); a.y: equal (0); a.z: 0 raised to the floor 0.001 against
  // 0.002 (ln 0.5); b.x: half (ln 0.5). Weights: x counts 3 times, y and z once.
  const TableValues ours{{"a", {{"x", std::exp(1.0)}, {"y", 2.0}, {"z", 0.0}}}, {"b", {{"x", 5.0}}}};
  DistanceSettings settings;
  settings.floor = 0.001;
  settings.weights = {{"x", 3.0}};
  const TableDistance d = table_distance(ours, paper, {"a", "b"}, {"x", "y", "z"}, settings);
  REQUIRE(d.cells.size() == 4);
  CHECK(d.cells[0].scenario == "a");
  CHECK(d.cells[0].column == "x");
  CHECK(d.cells[0].log_ratio == Approx(1.0));
  CHECK(d.cells[1].log_ratio == 0.0);
  CHECK(d.cells[2].log_ratio == Approx(std::log(0.5)));
  CHECK(d.cells[3].scenario == "b");
  CHECK(d.cells[3].log_ratio == Approx(std::log(0.5)));
  const double l = std::log(0.5);
  const double expected = std::sqrt((3.0 * 1.0 + 1.0 * 0.0 + 1.0 * l * l + 3.0 * l * l) / (3.0 + 1.0 + 1.0 + 3.0));
  CHECK(d.distance == Approx(expected).epsilon(1e-14));
}

TEST_CASE("the table distance is zero on the paper's own values and symmetric in the log", "[calibration]") {
  const TableValues paper{{"a", {{"x", 0.35}, {"y", 38.48}}}};
  DistanceSettings settings;
  CHECK(table_distance(paper, paper, {"a"}, {"x", "y"}, settings).distance == 0.0);
  const TableValues twice{{"a", {{"x", 0.70}, {"y", 76.96}}}};
  const TableValues half{{"a", {{"x", 0.175}, {"y", 19.24}}}};
  const double up = table_distance(twice, paper, {"a"}, {"x", "y"}, settings).distance;
  CHECK(up == Approx(std::log(2.0)));
  CHECK(table_distance(half, paper, {"a"}, {"x", "y"}, settings).distance == Approx(up));
}

TEST_CASE("a missing or non-finite cell counts as a fixed large ratio; negatives meet the floor", "[calibration]") {
  const TableValues paper{{"a", {{"x", 1.0}, {"y", 1.0}}}};
  const TableValues ours{{"a", {{"x", std::nan("")}}}};  // y absent, x NaN
  DistanceSettings settings;
  const TableDistance d = table_distance(ours, paper, {"a"}, {"x", "y"}, settings);
  REQUIRE(d.cells.size() == 2);
  CHECK(d.cells[0].log_ratio == kMissingCellLogRatio);
  CHECK(d.cells[1].log_ratio == kMissingCellLogRatio);
  CHECK(d.distance == Approx(kMissingCellLogRatio));
  const TableValues negative{{"a", {{"x", -5.0}, {"y", 1.0}}}};
  settings.floor = 0.5;
  CHECK(table_distance(negative, paper, {"a"}, {"x", "y"}, settings).cells[0].log_ratio == Approx(std::log(0.5)));
  settings.weights = {{"x", 0.0}, {"y", 0.0}};
  CHECK_THROWS(table_distance(paper, paper, {"a"}, {"x", "y"}, settings));
}
