# Barrier study, glider: Table II's output-feedback case, but with the target at
# 3 m depth, inside the glider's 1-5 m glide band, so that the glider passes its depth and a
# 3D min_range can bind (at Table II's surface target the range never falls below 1 m).
# sigma_min/sigma_max of the horizontal O_p >= 0.1 (the unicycle study's threshold): too high for the glider.
# Run with the others: see README, "Beyond the paper" (the glider study). Unset keys take
# their defaults (configs/glider.yaml).
schema_version: 1
name: barriers/glider_inverse_condition_high
vehicle:
  type: glider
target:
  depth: 3
filter:
  type: cbf
  barriers:
    det_op: {enabled: false}
    inverse_condition: {enabled: true, threshold: 0.1}
feedback: output
