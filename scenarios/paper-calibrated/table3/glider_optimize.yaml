# Calibrated: scenarios/paper/table3/glider_optimize.yaml with the settings fitted to the paper's Table II
# by `obs_track calibrate scenarios/calibration/table2.yaml` (best of 150 evaluations,
# distance 1.0616 against 1.4496 for the defaults; seeds 1-20),
# written by scripts/calibration-scenarios.py from docs/results/data/calibration/table2/best.csv;
# the study: docs/results/calibration.md. The fitted keys: noise.range_std, ekf.process_std, ekf.initial_std, initial.estimate_offset, controller.backstepping.k_eta, controller.backstepping.lookahead, filter.gamma.
# The paper's values for this case: the paper.csv beside scenarios/paper/table3/glider_optimize.yaml.
# Original header:
# Paper, Table III (optimisation vs constraint), column 3 of 4: "Optimize", gliding robotic
# fish: the observability MPC of paper Eq. 23 on the tail angle, with the backstepping's depth
# and pitch channels (vehicles/glider/glider_observability_mpc.hpp; docs/model/controllers.md, "Glider": N = 5,
# beta = 0.3), no CBF, output feedback. Every setting not written here takes the glider's
# default: docs/model/settings.md, "Glider"; configs/glider.yaml lists them all.
schema_version: 1
name: table3/glider_optimize
vehicle:
  type: glider
controller:
  nominal: observability_mpc
  backstepping:
    k_eta: 0.46469793210527705
    lookahead: 2.535417338261984
filter:
  type: none
  gamma: 1
feedback: output
noise:
  range_std: 0.8365482614843229
ekf:
  process_std: 0.01736285965047361
  initial_std: 1.7714660040455381
initial:
  estimate_offset: [0.9848225282197595, -1.3130967042930128]
