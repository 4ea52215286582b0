# The AUV's Table-I-style case: CBF yes, feedback type state (docs/model/auv.md).
# Every setting not written here takes its default: configs/auv.yaml lists them all with their units.
# The paper's det_op barrier on the horizontal O_p. Until the barriers written once on the vehicle's
# relative motion land, obs_track refuses filter.type cbf for the AUV (a located error, exit 2).
schema_version: 1
name: auv/state_cbf
vehicle:
  type: auv
filter:
  type: cbf
  barriers:
    det_op:
      enabled: true
feedback: state
