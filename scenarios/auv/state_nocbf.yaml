# The AUV's Table-I-style case: CBF no, feedback type state (docs/model/auv.md).
# Every setting not written here takes its default: configs/auv.yaml lists them all with their units.
schema_version: 1
name: auv/state_nocbf
vehicle:
  type: auv
filter:
  type: none
feedback: state
