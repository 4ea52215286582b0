// The joint solve of a team's barriers (control/joint_solve.hpp) on points commanded in
// velocity (displacement T u), whose answers are known in closed form: a pair's separation
// shared as the inputs allow (the whole of it taken by the tracker that can move), each
// tracker's own rows kept, and the order of giving up when no input meets every hard row.

#include <catch2/catch.hpp>

#include "obs_track/control/joint_solve.hpp"

using namespace obs_track;
using Approx = Catch::Detail::Approx;

namespace {

// A point at `position` commanded in velocity within +-`reach`, its nominal `nominal`, keeping
// `distance` over `horizon`.
JointTracker point(Eigen::Vector2d position, Eigen::Vector2d nominal, double reach, double distance = 5.0,
                   double horizon = 2.0) {
  JointTracker t;
  t.position = position;
  t.nominal = nominal;
  t.lower = Eigen::Vector2d::Constant(-reach);
  t.upper = Eigen::Vector2d::Constant(reach);
  t.start = nominal.cwiseMax(t.lower).cwiseMin(t.upper);
  t.scale = Eigen::Vector2d::Ones();
  t.distance = distance;
  t.horizon = horizon;
  t.displacement = [](const Eigen::VectorXd& u, double T) -> Eigen::Vector2d { return T * u.head<2>(); };
  return t;
}

// An own row drift + gain . u >= 0.
JointRow row(double drift, Eigen::Vector2d gain, bool outranks = false) {
  JointRow r;
  r.condition.drift = drift;
  r.condition.gain = gain;
  r.outranks_observability = outranks;
  return r;
}

}  // namespace

TEST_CASE("joint solve: a tracker that cannot move has its share of the pair taken by the other", "[control][joint]") {
  // A at the origin cannot move; B, 6 m away, is sent toward it at 1 m/s. The pair's condition
  // 2 (p_B - p_A) . T (u_B - u_A) + 36 - 25 >= 0 asks u_Bx >= -11/24: twice what B's half alone
  // (per tracker) would let it do, and B's input closest to its nominal meeting it.
  const std::vector<JointTracker> team{point({0, 0}, {0, 0}, 0.0), point({6, 0}, {-1, 0}, 2.0)};
  const JointOutcome out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.stage == JointStage::all_hard);
  CHECK(out.pairs == 4);  // one pair, asked at four times over the horizon
  CHECK(out.u[0].norm() == 0.0);
  CHECK(out.u[1][0] == Approx(-11.0 / 24.0).epsilon(1e-7));
  CHECK(out.u[1][1] == Approx(0.0).margin(1e-7));
  CHECK(out.pair_residual_min == Approx(0.0).margin(1e-6));
}

TEST_CASE("joint solve: two free trackers share the pair, and a tracker's own rows hold", "[control][joint]") {
  // Head on at 1 m/s each: -24 u_Ax + 24 u_Bx + 11 >= 0; with equal weights each gives up 37/48.
  std::vector<JointTracker> team{point({0, 0}, {1, 0}, 2.0), point({6, 0}, {-1, 0}, 2.0)};
  JointOutcome out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.u[0][0] == Approx(11.0 / 48.0).epsilon(1e-6));
  CHECK(out.u[1][0] == Approx(-11.0 / 48.0).epsilon(1e-6));
  // A's own row u_Ax <= 0.1 (drift 0.1, gain -1): B takes the rest, -24 (0.1) + 24 u_Bx + 11 = 0.
  team[0].rows.push_back(row(0.1, {-1, 0}));
  out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.stage == JointStage::all_hard);
  CHECK(out.u[0][0] <= 0.1 + 1e-8);
  CHECK(out.u[0][0] == Approx(0.1).epsilon(1e-6));
  CHECK(out.u[1][0] == Approx((2.4 - 11.0) / 24.0).epsilon(1e-6));
  CHECK(out.pair_residual_min >= -1e-6);
}

TEST_CASE("joint solve: observability rows are given up before a pair, then every row", "[control][joint]") {
  // A's observability row asks u_Ax >= 1 out of a box of +-0.5: given up, the pair still kept.
  std::vector<JointTracker> team{point({0, 0}, {0, 0}, 0.5), point({6, 0}, {-1, 0}, 2.0)};
  team[0].rows.push_back(row(-1.0, {1, 0}));
  JointOutcome out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.stage == JointStage::observability_relaxed);
  CHECK(out.u[0][0] == Approx(0.5).epsilon(1e-6));  // as far as its box lets it toward the row
  CHECK(out.pair_residual_min >= -1e-6);
  // Already closer than the bound (4 m of 5), and B can move only 0.1 m/s away: no input keeps the
  // pair; every row is given up and B backs off as fast as it can.
  team = {point({0, 0}, {0, 0}, 0.0), point({4, 0}, {0, 0}, 0.1)};
  out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.stage == JointStage::all_relaxed);
  CHECK(out.u[1][0] == Approx(0.1).epsilon(1e-6));
  CHECK(out.pair_residual_min < 0.0);
}

TEST_CASE("joint solve: without pairs, each tracker's own problem", "[control][joint]") {
  // No separation: the trackers do not meet; each answer is its own projection onto its rows.
  std::vector<JointTracker> team{point({0, 0}, {1, 1}, 2.0, 0.0), point({6, 0}, {-1, 0}, 2.0, 0.0)};
  team[0].rows.push_back(row(0.0, {-1, -1}));  // u_x + u_y <= 0: (1, 1) projects to (0, 0)
  const JointOutcome out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.pairs == 0);
  CHECK(out.u[0].norm() == Approx(0.0).margin(1e-7));
  CHECK((out.u[1] - Eigen::Vector2d(-1, 0)).norm() == Approx(0.0).margin(1e-7));
}

TEST_CASE("joint solve: the team's information as one row over every input", "[control][joint]") {
  // Two points nearly on one line of sight through the target at the origin (5.7 degrees apart),
  // kept apart by no pair; the team's information level 0.05 asks for sin^2 of their angle >= 0.05
  // (12.9 degrees) T ahead. Standing still (their nominal) does not meet it. Jointly both move
  // across the line; the second alone, the first unable to move, cannot open it enough
  // (11.3 degrees at most) and the row is given up.
  auto spread_point = [](Eigen::Vector2d position, double reach) {
    JointTracker t = point(position, {0, 0}, reach, 0.0);
    t.spread = true;
    t.spread_level = 0.05;
    t.spread_horizon = 2.0;
    t.relative_ahead = [position](const Eigen::VectorXd& u, double T) -> Eigen::Vector2d {
      return position + T * u.head<2>();
    };
    return t;
  };
  const std::vector<JointTracker> team{spread_point({0, -20}, 2.0), spread_point({4, -40}, 2.0)};
  const JointOutcome out = solve_jointly(team);
  REQUIRE_FALSE(out.solver_error);
  CHECK(out.spread_row);
  CHECK(out.stage == JointStage::all_hard);
  CHECK(out.spread_residual >= -1e-3);  // met, up to the linearisation's error after its second pass
  // Beyond it, by what the linearisation about standing still misses of the share's curvature
  // (convex there: the linear row asks for more than the exact condition): conservative.
  CHECK(out.spread_residual < 0.05);
  CHECK(out.u[0][0] < -0.05);           // the first moves across too
  CHECK(out.u[1][0] > 0.05);
  const std::vector<JointTracker> alone{spread_point({0, -20}, 0.0), spread_point({4, -40}, 2.0)};
  const JointOutcome relaxed = solve_jointly(alone);
  REQUIRE_FALSE(relaxed.solver_error);
  CHECK(relaxed.stage == JointStage::observability_relaxed);
  CHECK(relaxed.spread_residual < 0.0);
  CHECK(relaxed.u[1][0] == Approx(2.0).epsilon(1e-6));  // as far across as it can
}
