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
  int pairs = 0;              // pairs in the problem
  double pair_residual_min = 0.0;  // the least pair condition at the answer (exact), m^2
  SolverReport report;
};

JointOutcome solve_jointly(const std::vector<JointTracker>& trackers, const JointSolveSettings& settings = {});

}  // namespace obs_track
