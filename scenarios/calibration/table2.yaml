# Calibration of the glider's unstated settings to the paper's Table II (obs_track calibrate,
# docs/guide/calibration.md; the study: docs/results/calibration.md, scripts/calibrate.sh).
# Each parameter starts at today's default, so evaluation 1 is the distance of the defaults.
calibration_version: 1
name: table2
paper: ../paper/table2/paper.csv
scenarios:
  - ../paper/table2/state_nocbf.yaml
  - ../paper/table2/output_nocbf.yaml
  - ../paper/table2/state_cbf.yaml
  - ../paper/table2/output_cbf.yaml
seeds: 1-20
distance:
  floor: 0.001
  weights: {track_err_min_m: 0.5}
search:
  algorithm: sbplx
  max_evaluations: 150
  initial_step: 0.25
  x_tolerance: 0.0001
parameters:
  # The range noise (the EKF's R follows it); the glider's other sensors are left as they are.
  - {key: noise.range_std, min: 0.05, max: 1.0, scale: log, start: 0.2}
  # The EKF's Q and P0 (the glider's are one std per horizontal axis).
  - {key: ekf.process_std, min: 0.0003, max: 0.03, scale: log, start: 0.003}
  - {key: ekf.initial_std, min: 0.1, max: 2.5, scale: log, start: 0.5}
  # The initial estimate's error, as a scale factor on today's (0.6, -0.8) m.
  - {key: initial.estimate_offset, name: offset_scale, factor_of: [0.6, -0.8], min: 0.25, max: 2, scale: log, start: 1}
  # The baseline controller's horizontal gains (our reconstruction: docs/model/glider.md):
  # the course gain and the lookahead; the brisk variant (scenarios/paper/table2_brisk) sits at
  # 0.8 and 1 m.
  - {key: controller.backstepping.k_eta, min: 0.03, max: 1.0, scale: log, start: 0.1}
  - {key: controller.backstepping.lookahead, min: 0.5, max: 6, scale: log, start: 3}
  # The class-K gain, within docs/model/settings.md's range judged reasonable for the glider.
  - {key: filter.gamma, min: 0.1, max: 1.0, scale: log, start: 0.5}
