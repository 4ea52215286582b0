# Paper, Table III (optimisation vs constraint), column 4 of 4: "CBF", gliding robotic fish:
# the backstepping with the observability CBF (Eq. 22), output feedback. The same run as
# Table II's output-feedback CBF case (scenarios/paper/table2/output_cbf.yaml).
schema_version: 1
name: table3/glider_cbf
vehicle:
  type: glider
controller:
  nominal: backstepping
filter:
  type: cbf
feedback: output
