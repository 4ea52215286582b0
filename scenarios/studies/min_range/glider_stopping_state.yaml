# Input-aware minimum range: Table II's case with the target at 3 m depth (inside the 1-5 m glide band, as the glider barrier study) and the paper's det_op barrier, state feedback; the stopping-distance barrier (half the measured braking deceleration, gain 0.5 /s: the glider's line-of-sight deceleration is below its along-path one) keeping 0.8 m in 3D (buffer 3 cm).
# flow_scale 0.01 m/s: the regularised flow angles, smooth through stall and pure sideslip.
# Run: see docs/results/min-range-input-aware.md. Unset keys take their defaults (configs/glider.yaml).
schema_version: 1
name: min_range/glider_stopping_state
vehicle:
  type: glider
  flow_scale: 0.01
target:
  depth: 3
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    stopping_distance: {enabled: true, distance: 0.8, buffer: 0.03, braking_scale: 0.5, gain: 0.5}
feedback: state
