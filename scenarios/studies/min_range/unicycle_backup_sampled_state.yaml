# Input-aware minimum range: Table I's case (one-step MPC nominal) with the paper's det_op barrier, state feedback; the backup-set barrier keeping 0.3 m in 3D (buffer 3 cm): a 3 s rollout of the brake law (decelerate at the limit to rest). The sampled condition: the input held for one sample (0.2 s) then the backup law, checked by rollout, the backup input where it fails.
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: min_range/unicycle_backup_sampled_state
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    backup_set: {enabled: true, distance: 0.3, buffer: 0.03, horizon: 3, step: 0.1, law: brake, condition: sampled}
feedback: state
