# Barrier study, glider: Table II's output-feedback case with the paper's barrier and
# a margin, B - 1e-3 >= 0 (|D| >= 0.032 m^2/s); at Table II's surface target (the other glider rows: glider_none.yaml and beside it).
# Run with Table II's output cases: see README, "Beyond the paper" (the study).
schema_version: 1
name: barriers/glider_det_op_margin
vehicle:
  type: glider
filter:
  type: cbf
  barriers:
    det_op: {enabled: true, margin: 1.0e-3}
feedback: output
