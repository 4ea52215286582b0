// The filter.barriers keys: every one validated, with one-line messages naming the key and the
// expectation; the default is the paper's filter (det_op alone, no margin).

#include <catch2/catch.hpp>

#include "obs_track/control/barriers/min_range_barrier_params.hpp"
#include "obs_track/control/barriers/covariance_barrier_params.hpp"
#include "obs_track/control/barriers/det_op_barrier_params.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_params.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

std::vector<std::string> problems(const std::string& scenario, const std::vector<std::string>& sets) {
  return io::validate_scenario(test::source_path(scenario), sets);
}

const std::string kUnicycle = "scenarios/paper/table1/output_cbf.yaml";
const std::string kGlider = "scenarios/paper/table2/output_cbf.yaml";

}  // namespace

TEST_CASE("filter.barriers defaults to the paper's det_op barrier alone", "[io][barriers]") {
  const Scenario s = io::load_scenario(test::source_path(kUnicycle));
  CHECK(s.cbf.barriers.of<DetOpBarrierParams>().enabled);
  CHECK(s.cbf.barriers.of<DetOpBarrierParams>().margin == 0.0);
  CHECK_FALSE(s.cbf.barriers.of<DetOpBarrierParams>().soft);
  CHECK_FALSE(s.cbf.barriers.of<InverseConditionBarrierParams>().enabled);
  CHECK_FALSE(s.cbf.barriers.of<CovarianceBarrierParams>().enabled);
  CHECK_FALSE(s.cbf.barriers.of<MinRangeBarrierParams>().enabled);
}

TEST_CASE("filter.barriers values are checked with their expectation", "[io][barriers]") {
  using Catch::Matchers::Contains;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"filter.barriers.det_op.margin=-1", "filter.barriers.det_op.margin: expected a number >= 0, got '-1'"},
      {"filter.barriers.inverse_condition.threshold=1",
       "filter.barriers.inverse_condition.threshold: expected a number in [0, 1) (sigma_min / sigma_max is at most 1), got '1'"},
      {"filter.barriers.covariance.trace_max=0", "filter.barriers.covariance.trace_max: expected a number > 0, got '0'"},
      {"filter.barriers.min_range.rate=-2", "filter.barriers.min_range.rate: expected a number > 0, got '-2'"},
      {"filter.barriers.min_range.soft=yes", "filter.barriers.min_range.soft: expected true or false"},
      {"filter.barriers.min_range.distanse=1", "unknown key 'filter.barriers.min_range.distanse' (did you mean 'distance'?)"},
      {"filter.barriers.det_op.enabled=false",
       "filter.barriers: expected at least one barrier enabled with filter.type cbf, got none"},
  };
  for (const auto& [set, message] : cases) {
    INFO(set);
    const std::vector<std::string> found = problems(kUnicycle, {set});
    REQUIRE(found.size() == 1);
    CHECK_THAT(found[0], Contains(message));
  }
}

TEST_CASE("the glider takes every barrier, hard or soft, with the same checks", "[io][barriers]") {
  CHECK(problems(kGlider, {"filter.barriers.min_range.enabled=true"}).empty());
  CHECK(problems(kGlider, {"filter.barriers.det_op.margin=0.001"}).empty());
  CHECK(problems(kGlider, {"filter.barriers.det_op.soft=true"}).empty());
  CHECK(problems(kGlider, {"filter.barriers.det_op.enabled=false", "filter.barriers.inverse_condition.enabled=true",
                           "filter.barriers.covariance.enabled=true", "filter.barriers.covariance.soft=true"})
            .empty());
  const std::vector<std::string> found = problems(kGlider, {"filter.barriers.min_range.distance=-1"});
  REQUIRE(found.size() == 1);
  CHECK_THAT(found[0], Catch::Matchers::Contains("filter.barriers.min_range.distance"));
}
