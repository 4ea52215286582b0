# Input-aware minimum range: Table I's case (one-step MPC nominal) with the paper's det_op barrier, state feedback; no safety barrier (the cost reference).
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: min_range/unicycle_none_state
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
feedback: state
