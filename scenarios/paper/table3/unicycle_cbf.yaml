# Paper, Table III (optimisation vs constraint), column 2 of 4: "CBF", unicycle model: the
# one-step MPC with the observability CBF (Eq. 17), output feedback. The same run as Table I's
# output-feedback CBF case (scenarios/paper/table1/output_cbf.yaml), as in the paper.
schema_version: 1
name: table3/unicycle_cbf
vehicle:
  type: unicycle
controller:
  nominal: one_step_mpc
filter:
  type: cbf
feedback: output
