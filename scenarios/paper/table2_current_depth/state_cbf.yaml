# Paper, Table II (gliding robotic fish) with the paper's depth reference (Section IV-D: "the
# z position reference is given as the current depth", z_d = z, so the depth cycle comes from
# the pitch switch alone). Every other setting is table2/'s. Case: feedback state, filter cbf.
schema_version: 1
name: table2_current_depth/state_cbf
vehicle:
  type: glider
controller:
  nominal: backstepping
  backstepping:
    depth_reference: current
filter:
  type: cbf
feedback: state
