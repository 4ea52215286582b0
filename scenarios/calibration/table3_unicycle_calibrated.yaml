# Table III's unicycle rows out of sample: the distance of scenarios/paper-calibrated/table3/ to the
# paper's Table III, evaluated once (no parameters). The settings fitted to Table I (scenarios/calibration/table1.yaml).
calibration_version: 1
name: table3_unicycle_calibrated
paper: ../paper/table3/paper.csv
scenarios:
  - ../paper-calibrated/table3/unicycle_optimize.yaml
  - ../paper-calibrated/table3/unicycle_cbf.yaml
seeds: 1-20
distance:
  floor: 0.001
  weights: {track_err_min_m: 0.5}
