# Paper, Table I (unicycle model), column 1 of 4: CBF no, feedback type state
# (case SN of the claims in SCENARIOS.md section 4).
# Every setting not written here takes its default: SCENARIOS.md section 1, and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/state_nocbf
vehicle:
  type: unicycle
filter:
  type: none
feedback: state
