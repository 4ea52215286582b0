# Paper, Table II (gliding robotic fish), column 1 of 4: CBF no, feedback type state
# (case SN of the glider claims G1-G3 in docs/model/claims.md).
# Every setting not written here takes the glider's default: docs/model/settings.md, "Glider",
# and configs/glider.yaml lists them all with their units.
schema_version: 1
name: table2/state_nocbf
vehicle:
  type: glider
filter:
  type: none
feedback: state
