# The target-localization setup's three-tracker case (docs/model/teams.md): three trackers that
# know their own positions range one target every 2 s; each estimates the target with its own
# constant-velocity EKF and, every 2 s, averages its information with the one neighbour it hears
# (tracker 1 hears 2, 2 hears 3, 3 hears 1); each pursues the target on a 30 m circle about its
# estimate, a third of a turn apart, their path parameters coordinated on the ring (1 follows 3,
# 2 follows 1, 3 follows 2). The top level is every tracker's setting; each entry changes its own.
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
    path_gain: 0.1
    initial_parameter: 5.497787143782138      # 2 pi - pi/4
    parameter_acceleration_bounds: [-0.001, 0.01]
filter:
  type: none
feedback: output
simulation:
  duration: 450
  dt: 0.1
scores:
  settle_time: 200
team:
  estimation: distributed
  fusion: average
  link:
    period: 2
    first_message: 0
  coordination:
    gain: 0.02
trackers:
  - hears: [2]
    follows: [3]
  - hears: [3]
    follows: [1]
    initial:
      relative_position: [30, 20]
      heading: 1.5707963267948966             # pi / 2
    estimation:
      target_cv:
        initial_position: [30, -35]
        initial_variance: [250, 200, 0.5, 0.5]
    controller:
      pursuit_circle:
        phase: 2.0943951023931953             # 2 pi / 3
        initial_parameter: 4.71238898038469     # 2 pi - pi/2
  - hears: [1]
    follows: [2]
    initial:
      relative_position: [0, 30]
      heading: -1.5707963267948966
    estimation:
      target_cv:
        initial_position: [30, 0]
        initial_variance: [150, 150, 0.5, 0.5]
    controller:
      pursuit_circle:
        phase: 4.1887902047863905             # 4 pi / 3
        initial_parameter: 4.319689898685965    # pi + pi/2 - pi/8
