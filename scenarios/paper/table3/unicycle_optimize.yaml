# Paper, Table III (optimisation vs constraint), column 1 of 4: "Optimize", unicycle model:
# the observability MPC of paper Eq. 23 (SCENARIOS.md section 1, last row), no CBF, output
# feedback. Every setting not written here takes its default: SCENARIOS.md section 1, and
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
