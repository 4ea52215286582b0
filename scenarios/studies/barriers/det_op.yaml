# Barrier study: Table I's output-feedback case with the paper's barrier B = det(O_p)^2 (Eq. 16), no margin: Table I's output_cbf.
# Run with the others: see README, "Beyond the paper" (the study). Unset keys take their defaults (configs/unicycle.yaml).
schema_version: 1
name: barriers/det_op
vehicle:
  type: unicycle
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
feedback: output
