# Paper, Table I (unicycle model), column 4 of 4: CBF yes, feedback type output
# (case OC of the claims in docs/model/claims.md).
# Every setting not written here takes its default: docs/model/settings.md, "Unicycle", and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/output_cbf
vehicle:
  type: unicycle
filter:
  type: cbf
feedback: output
