#pragma once
// The team observability barrier (docs/model/barriers.md, "Team barriers"). A range informs
// about the target's position only along its line of sight u_k (the unit vector from the target
// to tracker k): the team's information about the position is, up to the range variance,
// M = sum_k u_k u_k^T, and det M = sum over pairs of sin^2 of the angle between their lines of
// sight. It is 0 when the trackers line up with the target (one geometry, however many
// ranges) and at most N^2 / 4, when they are spread evenly about it. The barrier keeps
//
//   h = det(M) / (N^2 / 4) - level >= 0,
//
// asked a horizon T ahead (look_ahead.hpp): this tracker with its input held, each other tracker
// on at its velocity, the target as this tracker sees it (its estimate under output feedback).
// Linearised about the input and checked exactly there. Without other trackers it has nothing
// to spread (the schema refuses it): h = 0, always met.

#include <vector>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/team_information_barrier_params.hpp"

namespace obs_track {

class TeamInformationBarrier final : public Barrier {
 public:
  TeamInformationBarrier(double level, double horizon, BarrierSoftness softness)
      : Barrier(softness), level_(level), horizon_(horizon) {}
  const char* name() const override { return "team_information"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  double value(const BarrierContext& context) const override;
  bool linearised() const override { return true; }
  ExactCheck exact(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  BarrierCondition condition_about(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  std::optional<TeamSpread> team_spread() const override { return TeamSpread{level_, horizon_}; }

 private:
  double ahead(const BarrierContext& context, const Eigen::VectorXd& u) const;
  double level_, horizon_;
  // The lines of sight, their storage kept from call to call (the condition's central
  // differences evaluate it several times per sample).
  mutable std::vector<Eigen::Vector2d> lines_;
};

// det(sum u_k u_k^T) / (N^2 / 4) over the lines of sight from the target to `relative[k]`
// (0 where a tracker sits on the target: its line of sight is undefined and informs nothing).
double team_information_share(const std::vector<Eigen::Vector2d>& relative);

}  // namespace obs_track
