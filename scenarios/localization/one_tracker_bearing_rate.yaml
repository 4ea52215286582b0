# The one-tracker case (one_tracker.yaml) with the bearing-rate barrier (docs/model/barriers.md,
# "Bearing rate"): the line of sight kept turning at 0.02 rad/s or more, 3 s ahead. The pursuit
# circles at 0.05 rad/s already, so the barrier should rarely act.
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
    angular_rate: 0.05
    offset: -1
    gains: [0.4, 0.2]
    path_gain: 500
    initial_parameter: -0.7853981633974483
    parameter_acceleration_bounds: [-0.001, 0.01]
filter:
  type: cbf
  barriers:
    det_op:
      enabled: false
    bearing_rate:
      enabled: true
      rate: 0.02
      horizon: 3
feedback: output
simulation:
  duration: 450
  dt: 0.1
scores:
  settle_time: 200
