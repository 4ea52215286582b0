# Calibrated: scenarios/paper/table1/state_nocbf.yaml with the settings fitted to the paper's Table I
# by `obs_track calibrate scenarios/calibration/table1.yaml` (best of 400 evaluations,
# distance 0.4166 against 0.8658 for the defaults; seeds 1-20),
# written by scripts/calibration-scenarios.py from docs/results/data/calibration/table1/best.csv;
# the study: docs/results/calibration.md. The fitted keys: noise.range_std, noise.heading_std, noise.speed_std, ekf.process_std, ekf.initial_std, initial.estimate_offset, vehicle.accel_max, target.period, filter.gamma.
# The paper's values for this case: the paper.csv beside scenarios/paper/table1/state_nocbf.yaml.
# Original header:
# Paper, Table I (unicycle model), column 1 of 4: CBF no, feedback type state
# (case SN of the claims in docs/model/claims.md).
# Every setting not written here takes its default: docs/model/settings.md, "Unicycle", and
# configs/unicycle.yaml lists them all with their units.
schema_version: 1
name: table1/state_nocbf
vehicle:
  type: unicycle
  accel_max: 0.05625090846052995
filter:
  type: none
  gamma: 0.052000917786689985
feedback: state
noise:
  range_std: 0.3810935215920774
  heading_std: 0.02
  speed_std: 0.1
ekf:
  process_std: [0.012384088307104815, 0.012384088307104815, 0.04128029435701605, 0.020640147178508025]
  initial_std: [0.43138330301226374, 0.43138330301226374, 0.04313833030122638, 0.01725533212049055]
initial:
  estimate_offset: [0.43919035181792215, -0.5855871357572296]
target:
  period: 254.18772282710344
