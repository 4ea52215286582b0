# A target from recorded fixes: a survey boat's lawnmower pattern (tracks/survey_boat.csv, a fix
# every 2 s for 300 s), tracked by the unicycle under output feedback with the barrier. The track
# is interpolated by a natural cubic spline (docs/model/targets.md).
#   obs_track run scenarios/examples/recorded_track.yaml -o out/recorded
schema_version: 1
name: examples/recorded_track
vehicle:
  type: unicycle
target:
  type: recorded
  file: tracks/survey_boat.csv   # relative to this file
initial:
  relative_position: [2, -2]
filter:
  type: cbf
feedback: output
