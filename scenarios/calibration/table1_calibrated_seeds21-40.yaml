# Table I on other seeds than the fit's: the distance of scenarios/paper-calibrated/table1/ to the paper's
# Table I over seeds 21-40, evaluated once (no parameters). The settings fitted on seeds 1-20 (scenarios/calibration/table1.yaml).
calibration_version: 1
name: table1_calibrated_seeds21-40
paper: ../paper/table1/paper.csv
scenarios:
  - ../paper-calibrated/table1/state_nocbf.yaml
  - ../paper-calibrated/table1/output_nocbf.yaml
  - ../paper-calibrated/table1/state_cbf.yaml
  - ../paper-calibrated/table1/output_cbf.yaml
seeds: 21-40
distance:
  floor: 0.001
  weights: {track_err_min_m: 0.5}
