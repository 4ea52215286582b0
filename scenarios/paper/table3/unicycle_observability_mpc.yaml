# Paper, Table III (comparison with an observability-optimising MPC), column 1 of 4:
# "Optimize", unicycle model: the MPC of paper Eq. 23 (SCENARIOS.md section 1, last row),
# no CBF, feedback type output. The CBF column it is compared with is
# scenarios/paper/table1/output_cbf.yaml.
# Every setting not written here takes its default: SCENARIOS.md section 1, and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table3/unicycle_observability_mpc
vehicle:
  type: unicycle
controller:
  nominal: observability_mpc
filter:
  type: none
feedback: output
