# Table III's unicycle rows out of sample: the distance of scenarios/paper/table3/ to the
# paper's Table III, evaluated once (no parameters). Today's defaults.
calibration_version: 1
name: table3_unicycle_defaults
paper: ../paper/table3/paper.csv
scenarios:
  - ../paper/table3/unicycle_optimize.yaml
  - ../paper/table3/unicycle_cbf.yaml
seeds: 1-20
distance:
  floor: 0.001
  weights: {track_err_min_m: 0.5}
