# Calibrated: scenarios/paper/table3/glider_cbf.yaml with the settings fitted to the paper's Table II
# by `obs_track calibrate scenarios/calibration/table2.yaml` (best of 150 evaluations,
# distance 1.0616 against 1.4496 for the defaults; seeds 1-20),
# written by scripts/calibration-scenarios.py from docs/results/data/calibration/table2/best.csv;
# the study: docs/results/calibration.md. The fitted keys: noise.range_std, ekf.process_std, ekf.initial_std, initial.estimate_offset, controller.backstepping.k_eta, controller.backstepping.lookahead, filter.gamma.
# The paper's values for this case: the paper.csv beside scenarios/paper/table3/glider_cbf.yaml.
# Original header:
# Paper, Table III (optimisation vs constraint), column 4 of 4: "CBF", gliding robotic fish:
# the backstepping with the observability CBF (Eq. 22), output feedback. The same run as
# Table II's output-feedback CBF case (scenarios/paper/table2/output_cbf.yaml).
schema_version: 1
name: table3/glider_cbf
vehicle:
  type: glider
controller:
  nominal: backstepping
  backstepping:
    k_eta: 0.46469793210527705
    lookahead: 2.535417338261984
filter:
  type: cbf
  gamma: 1
feedback: output
noise:
  range_std: 0.8365482614843229
ekf:
  process_std: 0.01736285965047361
  initial_std: 1.7714660040455381
initial:
  estimate_offset: [0.9848225282197595, -1.3130967042930128]
