# Input-aware minimum range: the AUV's output case with the target at 2 m depth and the nominal's depth reference at the target's depth (so that the 3D range can close), and the paper's det_op barrier, output feedback; no safety barrier (the cost reference).
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/auv.yaml).
schema_version: 1
name: min_range/auv_none_output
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
feedback: output
