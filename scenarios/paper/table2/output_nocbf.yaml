# Paper, Table II (gliding robotic fish), column 2 of 4: CBF no, feedback type output
# (case ON of the glider claims G1-G3 in SCENARIOS.md section 4).
# Every setting not written here takes the glider's default: SCENARIOS.md section 2 and
# GLIDER.md, and configs/glider.yaml lists them all with their units.
schema_version: 1
name: table2/output_nocbf
vehicle:
  type: glider
filter:
  type: none
feedback: output
