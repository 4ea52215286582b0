# The glider's brisk-tracker variant (scenarios/paper/table2_brisk/, docs/model/settings.md) as a
# point of the Table II calibration's space: the paper's Table II scenarios with the variant's
# settings, evaluated once (no parameters), for comparison with the fit.
calibration_version: 1
name: table2_brisk_point
paper: ../paper/table2/paper.csv
scenarios:
  - ../paper/table2/state_nocbf.yaml
  - ../paper/table2/output_nocbf.yaml
  - ../paper/table2/state_cbf.yaml
  - ../paper/table2/output_cbf.yaml
seeds: 1-20
set:
  initial.estimate_offset: [1.2, -1.6]
  noise.range_std: 0.5
  controller.backstepping.lookahead: 1.0
  controller.backstepping.k_eta: 0.8
  filter.gamma: 1.0
distance:
  floor: 0.001
  weights: {track_err_min_m: 0.5}
