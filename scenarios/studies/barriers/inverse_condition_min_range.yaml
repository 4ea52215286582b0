# Barrier study: Table I's output-feedback case with sigma_min/sigma_max of O_p - 0.1 >= 0 (paper Sec. IV-E), and the min_range safety barrier (0.3 m, buffer 0.03 m + 2 EKF standard deviations).
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/inverse_condition_min_range
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: false}
    inverse_condition: {enabled: true, threshold: 0.1}
    min_range: {enabled: true, distance: 0.3, buffer: 0.03, estimate_sigmas: 2}
feedback: output
