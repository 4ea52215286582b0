# Barrier study: Table I's output-feedback case with the paper's barrier with a margin, B - 1e-4 >= 0 (|D| >= 0.01 m^2/s).
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/det_op_margin
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true, margin: 1.0e-4}
feedback: output
