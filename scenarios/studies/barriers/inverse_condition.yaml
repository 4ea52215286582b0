# Barrier study: Table I's output-feedback case with sigma_min/sigma_max of O_p - 0.1 >= 0 (paper Sec. IV-E).
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/inverse_condition
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: false}
    inverse_condition: {enabled: true, threshold: 0.1}
feedback: output
