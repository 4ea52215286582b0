# Calibration of the unicycle's unstated settings to the paper's Table I (obs_track calibrate,
# docs/guide/calibration.md; the study: docs/results/calibration.md, scripts/calibrate.sh).
# The parameters are the settings docs/model/settings.md fixed by reading, each starting at
# today's default, so evaluation 1 is the distance of the defaults.
calibration_version: 1
name: table1
paper: ../paper/table1/paper.csv
scenarios:
  - ../paper/table1/state_nocbf.yaml
  - ../paper/table1/output_nocbf.yaml
  - ../paper/table1/state_cbf.yaml
  - ../paper/table1/output_cbf.yaml
seeds: 1-20
distance:
  # The minimum tracking error reads 0.0000 m in some cases: both sides are raised to 1 mm
  # before the logarithm.
  floor: 0.001
  # Every cell of the table weighs 1, except the minimum tracking error, a single sample's
  # value and the least reproducible cell, which weighs 0.5.
  weights: {track_err_min_m: 0.5}
search:
  # Subplex: the distance jumps where a seed's run changes character (a runaway that starts or
  # not), which misleads a quadratic model (BOBYQA); Subplex is made for such objectives.
  algorithm: sbplx
  max_evaluations: 400
  initial_step: 0.25
  x_tolerance: 0.0001
parameters:
  # The measurement noise (the paper: "zero mean, Gaussian", no levels). The EKF's R follows
  # the noise (ekf.measurement_std is left out), so the filter stays matched.
  - {key: noise.range_std, min: 0.05, max: 1.0, scale: log, start: 0.2}
  - {key: noise.heading_std, min: 0.002, max: 0.2, scale: log, start: 0.02}
  - {key: noise.speed_std, min: 0.001, max: 0.1, scale: log, start: 0.01}
  # The EKF's tuning, as scale factors on today's Q and P0 (their proportions kept).
  - {key: ekf.process_std, name: ekf_q_scale, factor_of: [0.003, 0.003, 0.01, 0.005], min: 0.1, max: 10, scale: log, start: 1}
  - {key: ekf.initial_std, name: ekf_p0_scale, factor_of: [0.5, 0.5, 0.05, 0.02], min: 0.2, max: 5, scale: log, start: 1}
  # The initial estimate's error, as a scale factor on today's (0.6, -0.8) m.
  - {key: initial.estimate_offset, name: offset_scale, factor_of: [0.6, -0.8], min: 0.25, max: 2, scale: log, start: 1}
  # The one-step MPC's only physical setting: the bound on u1 = dv/dt of its input box (the
  # paper's u1 is unbounded; its turn rate and speed bounds are stated and stay). Its other keys
  # (grid, tolerance, search) only decide how exactly the optimum is found.
  - {key: vehicle.accel_max, min: 0.01, max: 3, scale: log, start: 0.3}
  # The target's speed: the period of its figure-8 (the paper gives the shape, not its size or
  # pace; the amplitudes 7 m and 3 m stay). At 125 s the target's top speed, 0.46 m/s, is
  # beyond the tracker's 0.3 m/s.
  - {key: target.period, min: 125, max: 500, scale: log, start: 250}
  # The class-K gain: the paper asks only for a class-K function; docs/model/settings.md found
  # the barrier stops helping above about 0.2 1/s, so the search may go somewhat beyond it.
  - {key: filter.gamma, min: 0.02, max: 0.5, scale: log, start: 0.1}
