# Paper, Table I (unicycle model), column 2 of 4: CBF no, feedback type output
# (case ON of the claims in SCENARIOS.md section 4).
# Every setting not written here takes its default: SCENARIOS.md section 1, and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/output_nocbf
vehicle:
  type: unicycle
filter:
  type: none
feedback: output
