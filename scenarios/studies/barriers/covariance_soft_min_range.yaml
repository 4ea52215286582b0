# Barrier study: Table I's output-feedback case with trace(P_pos) <= 0.004 m^2 on the EKF as a soft barrier (slack penalty 1e4), and the min_range safety barrier (0.3 m, buffer 0.03 m + 2 EKF standard deviations).
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/covariance_soft_min_range
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: false}
    covariance: {enabled: true, trace_max: 0.004, rate: 2.0, soft: true, penalty: 1.0e4}
    min_range: {enabled: true, distance: 0.3, buffer: 0.03, estimate_sigmas: 2}
feedback: output
