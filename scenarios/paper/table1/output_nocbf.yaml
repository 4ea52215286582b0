# Paper, Table I (unicycle model), column 2 of 4: CBF no, feedback type output
# (case ON of the claims in docs/model/claims.md).
# Every setting not written here takes its default: docs/model/settings.md, "Unicycle", and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/output_nocbf
vehicle:
  type: unicycle
filter:
  type: none
feedback: output
