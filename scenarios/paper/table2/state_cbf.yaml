# Paper, Table II (gliding robotic fish), column 3 of 4: CBF yes, feedback type state
# (case SC of the glider claims G1-G3 in docs/model/claims.md).
# Every setting not written here takes the glider's default: docs/model/settings.md, "Glider",
# and configs/glider.yaml lists them all with their units.
schema_version: 1
name: table2/state_cbf
vehicle:
  type: glider
filter:
  type: cbf
feedback: state
