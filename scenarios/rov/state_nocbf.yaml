# The ROV's Table-I-style case: CBF no, feedback type state (docs/model/rov.md).
# Every setting not written here takes its default: configs/rov.yaml lists them all with their units.
schema_version: 1
name: rov/state_nocbf
vehicle:
  type: rov
filter:
  type: none
feedback: state
