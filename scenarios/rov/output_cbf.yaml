# The ROV's Table-I-style case: CBF yes, feedback type output (docs/model/rov.md).
# Every setting not written here takes its default: configs/rov.yaml lists them all with their units.
# The paper's det_op barrier on the horizontal O_p (the barriers are written once over the
# vehicle's relative motion; the ROV has none of its own).
schema_version: 1
name: rov/output_cbf
vehicle:
  type: rov
filter:
  type: cbf
  barriers:
    det_op:
      enabled: true
feedback: output
