# Input-aware minimum range: Table II's case with the target at 3 m depth (inside the 1-5 m glide band, as the glider barrier study) and the paper's det_op barrier, state feedback; today's exponential min_range keeping 0.8 m in 3D (buffer 3 cm).
# flow_scale 0.01 m/s: the regularised flow angles, smooth through stall and pure sideslip.
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/glider.yaml).
schema_version: 1
name: min_range/glider_exponential_state
vehicle:
  type: glider
  flow_scale: 0.01
target:
  depth: 3
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    min_range: {enabled: true, distance: 0.8, buffer: 0.03}
feedback: state
