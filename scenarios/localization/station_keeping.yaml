# The one-tracker case with the pursuit's circle frozen (angular_rate 0): the tracker holds a
# point 30 m from the estimated target on a fixed bearing, the line of sight stops turning, and
# the range no longer tells the target's velocity across it (docs/model/target-localization.md).
schema_version: 1
vehicle:
  type: speed_unicycle
  speed_min: 0
  speed_max: 2
  turn_rate_max: 0.4
target:
  type: meander
  start: [0, 0]
  drift: [0, 0.3]
  amplitude: [20, 0]
  angular_rate: 0.01
  phase: [3.141592653589793, 0]
initial:
  # The tracker starts at (0, -50) m; the target at (20 sin(pi), 0), 2.4e-15 m east of the origin.
  relative_position: [0, -50]
  heading: 0
  speed: 0
noise:
  seed: 1
  range_std: 0.5
  heading_std: 0
ranging:
  period: 2
  first_ping: 0
estimation:
  unknown: target
  estimator: target_cv
  target_cv:
    initial_position: [-20, -15]
    initial_velocity: [-0.5, 0.5]
    initial_variance: [250, 150, 0.5, 0.5]
    process_variance_rate: [0.01, 0.01, 0.001, 0.001]
    range_variance: 10
controller:
  nominal: pursuit_circle
  pursuit_circle:
    radius: 30
    phase: 0
    angular_rate: 0
    offset: -1
    gains: [0.4, 0.2]
    path_gain: 500
    initial_parameter: -0.7853981633974483
    parameter_acceleration_bounds: [-0.001, 0.01]
filter:
  type: none
feedback: output
simulation:
  duration: 450
  dt: 0.1
scores:
  settle_time: 200
