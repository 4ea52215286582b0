# Input-aware minimum range: Table II's case with the target at 3 m depth (inside the 1-5 m glide band, as the glider barrier study) and the paper's det_op barrier, state feedback; the backup-set barrier keeping 0.8 m in 3D (buffer 3 cm): an 8 s rollout of the turn_away law (buoyancy away from the target's depth, tail at its limit turning away), gain 0.5 /s.
# flow_scale 0.01 m/s: the regularised flow angles, smooth through stall and pure sideslip.
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/glider.yaml).
schema_version: 1
name: min_range/glider_backup_state
vehicle:
  type: glider
  flow_scale: 0.01
target:
  depth: 3
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    backup_set: {enabled: true, distance: 0.8, buffer: 0.03, horizon: 8, step: 0.1, law: turn_away, gain: 0.5}
feedback: state
