# Input-aware minimum range: Table I's case (one-step MPC nominal) with the paper's det_op barrier, state feedback; the stopping-distance barrier keeping 0.3 m in 3D (buffer 3 cm).
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: min_range/unicycle_stopping_state
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    stopping_distance: {enabled: true, distance: 0.3, buffer: 0.03}
feedback: state
