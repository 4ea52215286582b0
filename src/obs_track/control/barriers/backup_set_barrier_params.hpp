#pragma once
// The backup_set barrier's parameters (filter.barriers.backup_set), plain values: its class
// (backup_set_barrier.hpp) and the tests name them without its part (backup_set_barrier_part.hpp:
// keys, flags, builder).

#include <array>

#include "obs_track/vehicles/backup_law.hpp"

namespace obs_track {

// How the backup_set barrier's condition sees the input (control/barriers/backup_set_barrier.hpp).
enum class BackupCondition {
  continuous,  // h_b' + gain h_b >= 0, h_b' the rollout's first-order sensitivity to u at this instant
  sampled,     // h_b after holding u for one sample (the ZOH period) >= (1 - gain dt) h_b now, checked by rollout
};
inline constexpr std::array kBackupConditions{BackupCondition::continuous, BackupCondition::sampled};
const char* to_string(BackupCondition);

// h_b = least range of a rollout of the vehicle's backup law minus distance, first order
// (control/barriers/backup_set_barrier.hpp).
struct BackupSetBarrierParams {
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double gain = 1.0;               // 1/s: h_b' + gain h_b >= 0
  double horizon = 4.0;            // s, the rollout's length
  double step = 0.1;               // s, the rollout's RK4 step
  BackupLaw law = BackupLaw::brake;
  BackupCondition condition = BackupCondition::continuous;
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
