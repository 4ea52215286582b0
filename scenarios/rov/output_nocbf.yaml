# The ROV's Table-I-style case: CBF no, feedback type output (docs/model/rov.md).
# Every setting not written here takes its default: configs/rov.yaml lists them all with their units.
schema_version: 1
name: rov/output_nocbf
vehicle:
  type: rov
filter:
  type: none
feedback: output
