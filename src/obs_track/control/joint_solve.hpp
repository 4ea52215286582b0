#pragma once
// A team's barriers solved jointly (team.barrier_solve: joint, docs/model/barriers.md, "Team
// barriers"): one QP over every tracker's input instead of one per tracker,
//
//   min  sum_i sum_k ((u_ik - u_nom_ik) / s_ik)^2 + sum_soft penalty_j e_j^2
//   s.t. each tracker's own conditions (its filter's rows, its separation row excepted),
//        for every pair i < j that keeps a separation d over a horizon T:
//          2 (p_i - p_j) . (delta_i(u_i) - delta_j(u_j)) + ||p_i - p_j||^2 - d^2 >= 0,
//        every input in its box.
//
// The pair's condition is the separation barrier's look-ahead (control/barriers/separation_barrier.hpp)
// with both displacements free: per tracker, each answers for half of ||p_i - p_j||^2 - d^2 with the
// other held; jointly, the pair shares it as the inputs allow, so that a tracker that cannot move
// (a unicycle squeezed between two teammates) has its share taken by the other. The displacements
// delta(u), T ahead with u held, are linearised about each tracker's own filtered input (central
// differences) and checked exactly at the answer; a pair not met there is linearised again about
// it and the problem solved once more. Each pair is asked at `look_ahead_points` times over the
// horizon (joint_solve_params.hpp), so that two trackers cannot close in between.
//
// The team observability barrier (team_information) becomes one row over every input: the
// team's information share det(sum_k l_k l_k^T) / (N^2 / 4) - level >= 0 with every tracker's
// line of sight l_k T ahead with its own input held (per tracker, the others move on at their
// velocities), at the largest level and horizon of the trackers that have it; an observability
// row, given up before the pairs. Linearised about the trackers' inputs and checked as the pairs.
//
// Order of giving up, as each tracker's filter does: if no input meets every hard row, the
// observability rows (the hard rows that do not outrank observability) become soft with
// `fallback_penalty` on their condition divided by the gain's norm, the separation pairs and the
// safety rows staying hard; if that fails too, every row is soft so. Solved by NLopt SLSQP from
// the trackers' own filtered inputs; an NLopt error keeps them.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/controller.hpp"
#include "obs_track/control/joint_solve_params.hpp"

namespace obs_track {

// One row of a tracker's own conditions, as its filter solved it.
struct JointRow {
  BarrierCondition condition;  // affine in the tracker's input
  bool soft = false;
  double penalty = 0.0;  // a soft row's slack penalty
  bool outranks_observability = false;
};

// One tracker's part of the joint problem.
struct JointTracker {
  Eigen::VectorXd nominal;  // its nominal input
  Eigen::VectorXd start;    // its own filter's input (in the box)
  Eigen::VectorXd lower, upper, scale;  // its box and the objective's scale of each input
  std::vector<JointRow> rows;           // its own conditions, its separation's excepted
  // Its separation (distance 0: it keeps none): the bound and the look-ahead horizon.
  double distance = 0.0, horizon = 0.0;
  bool separation_soft = false;  // a pair is soft only when both of its trackers' are
  double separation_penalty = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // where it is, as it sees itself (absolute)
  // Its displacement over T with u held (absolute, m).
  std::function<Eigen::Vector2d(const Eigen::VectorXd& u, double T)> displacement;
  // Its team information barrier (spread false: none): the level and horizon it keeps.
  bool spread = false;
  double spread_level = 0.0, spread_horizon = 0.0;
  bool spread_soft = false;
  double spread_penalty = 0.0;
  // Its position relative to the target it sees, T ahead with u held (m).
  std::function<Eigen::Vector2d(const Eigen::VectorXd& u, double T)> relative_ahead;
};

struct JointSolveSettings {
  JointSolveParams params;
  int max_evaluations = 400;    // SLSQP's cap per solve
  double tolerance = 1e-10;     // SLSQP's relative step tolerance, and its constraint tolerance per unit of the row
};

enum class JointStage { all_hard, observability_relaxed, all_relaxed };

struct JointOutcome {
  std::vector<Eigen::VectorXd> u;  // per tracker
  JointStage stage = JointStage::all_hard;
  bool solver_error = false;  // an NLopt error: the trackers' own inputs kept
  int pairs = 0;              // pair rows in the problem (a pair has one per look-ahead point)
  bool spread_row = false;    // the team information row is in the problem
  double spread_residual = 0.0;  // its exact condition at the answer (NaN without it)
  double pair_residual_min = 0.0;  // the least pair condition at the answer (exact), m^2
  SolverReport report;
};

JointOutcome solve_jointly(const std::vector<JointTracker>& trackers, const JointSolveSettings& settings = {});

}  // namespace obs_track
