# Input-aware minimum range: the AUV's output case with the target at 2 m depth and the nominal's depth reference at the target's depth (so that the 3D range can close), and the paper's det_op barrier, output feedback; today's exponential min_range keeping 0.5 m in 3D (buffer 3 cm, + 2 EKF standard deviations).
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/auv.yaml).
schema_version: 1
name: min_range/auv_exponential_output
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
    min_range: {enabled: true, distance: 0.5, buffer: 0.03, estimate_sigmas: 2}
feedback: output
