# Input-aware minimum range: Table I's case (one-step MPC nominal) with the paper's det_op barrier, output feedback; today's exponential min_range keeping 0.3 m in 3D (buffer 3 cm, + 2 EKF standard deviations).
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: min_range/unicycle_exponential_output
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    min_range: {enabled: true, distance: 0.3, buffer: 0.03, estimate_sigmas: 2}
feedback: output
