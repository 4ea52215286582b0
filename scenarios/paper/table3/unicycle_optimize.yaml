# Paper, Table III (optimisation vs constraint), column 1 of 4: "Optimize", unicycle model:
# the observability MPC of paper Eq. 23 (docs/model/controllers.md, "Observability MPC"), no CBF, output
# feedback. Every setting not written here takes its default: docs/model/settings.md, "Unicycle", and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table3/unicycle_optimize
vehicle:
  type: unicycle
controller:
  nominal: observability_mpc
filter:
  type: none
feedback: output
