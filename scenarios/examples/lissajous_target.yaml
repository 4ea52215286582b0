# A target on a 3:2 Lissajous path (x three cycles, y two per 750 s), a harder path than the
# paper's figure-8: its heading turns faster and more often. The unicycle under output feedback
# with the observability barrier (docs/model/targets.md).
#   obs_track run scenarios/examples/lissajous_target.yaml -o out/lissajous
schema_version: 1
name: examples/lissajous_target
vehicle:
  type: unicycle
target:
  type: lissajous
  frequency_x: 3
  frequency_y: 2
  period: 750
filter:
  type: cbf
feedback: output
