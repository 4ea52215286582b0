# Barrier study: Table I's output-feedback case with trace(P_pos) <= 0.004 m^2 on the EKF (exponential CBF, rate 2 /s).
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/covariance
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: false}
    covariance: {enabled: true, trace_max: 0.004, rate: 2.0}
feedback: output
