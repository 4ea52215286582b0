# Input-aware minimum range: the AUV's output case with the target at 2 m depth and the nominal's depth reference at the target's depth (so that the 3D range can close), and the paper's det_op barrier, state feedback; the backup-set barrier keeping 0.5 m in 3D (buffer 3 cm): a 3 s rollout of the brake law (surge to rest at the limit, depth held). The sampled condition: the input held for one sample (0.2 s) then the backup law, checked by rollout, the backup input where it fails.
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/auv.yaml).
schema_version: 1
name: min_range/auv_backup_sampled_state
vehicle:
  type: auv
target:
  depth: 2
controller:
  one_step_mpc: {depth_offset: 0.0}
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    backup_set: {enabled: true, distance: 0.5, buffer: 0.03, horizon: 3, step: 0.1, law: brake, condition: sampled}
feedback: state
