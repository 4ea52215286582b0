# Paper, Table I (unicycle model), column 1 of 4: CBF no, feedback type state
# (case SN of the claims in docs/model/claims.md).
# Every setting not written here takes its default: docs/model/settings.md, "Unicycle", and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/state_nocbf
vehicle:
  type: unicycle
filter:
  type: none
feedback: state
