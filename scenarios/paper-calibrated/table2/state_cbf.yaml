# Calibrated: scenarios/paper/table2/state_cbf.yaml with the settings fitted to the paper's Table II
# by `obs_track calibrate scenarios/calibration/table2.yaml` (best of 150 evaluations,
# distance 1.0616 against 1.4496 for the defaults; seeds 1-20),
# written by scripts/calibration-scenarios.py from docs/results/data/calibration/table2/best.csv;
# the study: docs/results/calibration.md. The fitted keys: noise.range_std, ekf.process_std, ekf.initial_std, initial.estimate_offset, controller.backstepping.k_eta, controller.backstepping.lookahead, filter.gamma.
# The paper's values for this case: the paper.csv beside scenarios/paper/table2/state_cbf.yaml.
# Original header:
# Paper, Table II (gliding robotic fish), column 3 of 4: CBF yes, feedback type state
# (case SC of the glider claims G1-G3 in docs/model/claims.md).
# Every setting not written here takes the glider's default: docs/model/settings.md, "Glider",
# and configs/glider.yaml lists them all with their units.
schema_version: 1
name: table2/state_cbf
vehicle:
  type: glider
filter:
  type: cbf
  gamma: 1
feedback: state
noise:
  range_std: 0.8365482614843229
ekf:
  process_std: 0.01736285965047361
  initial_std: 1.7714660040455381
initial:
  estimate_offset: [0.9848225282197595, -1.3130967042930128]
controller:
  backstepping:
    k_eta: 0.46469793210527705
    lookahead: 2.535417338261984
