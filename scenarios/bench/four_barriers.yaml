# Benchmark of the several-barrier filter: Table I's output-feedback case with all
# four barriers in one QP: det_op (the paper's, Eq. 17), inverse_condition (C^{-1} >= 0.1),
# covariance (trace(P_pos) <= 0.004 m^2, soft) and the min_range safety barrier (0.3 m). Not a
# study: it exists to time the filter at its largest (`obs_track bench`); see
# docs/results/performance.md. Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: bench/four_barriers
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    inverse_condition: {enabled: true, threshold: 0.1}
    covariance: {enabled: true, trace_max: 0.004, rate: 2.0, soft: true}
    min_range: {enabled: true, distance: 0.3, buffer: 0.03, estimate_sigmas: 2}
feedback: output
