# Barrier study, glider: Table II's output-feedback case, but with the target at
# 3 m depth, inside the glider's 1-5 m glide band, so that the glider passes its depth and a
# 3D min_range can bind (at Table II's surface target the range never falls below 1 m).
# The paper's barrier and min_range (0.8 m in 3D, buffer 0.03 m + 2 EKF standard deviations).
# Run with the others: see README, "Beyond the paper" (the glider study). Unset keys take
# their defaults (configs/glider.yaml).
schema_version: 1
name: barriers/glider_det_op_min_range
vehicle:
  type: glider
target:
  depth: 3
filter:
  type: cbf
  barriers:
    det_op: {enabled: true}
    min_range: {enabled: true, distance: 0.8, buffer: 0.03, estimate_sigmas: 2}
feedback: output
