# Study (not in the paper): where does range-only tracking without the barrier break as the
# range noise grows, and which barrier gains rescue it? The unicycle of Table I under output
# feedback (the controllers see the EKF's estimate), every other setting at its default; the
# EKF is told the true noise level (ekf.measurement_std follows noise.range_std).
#   obs_track sweep scenarios/studies/unicycle_noise_gain.yaml -o results/study_noise_gain
#   python3 -m obs_track.plot sweep -o results/study_noise_gain -l -x noise.range_std -f 'track_err_max_m>5' \
#     -m track_err_mean_m,est_err_mean_m,obs_score_s results/study_noise_gain   (reproduce.sh does both)
sweep_version: 1
name: unicycle_noise_gain
base: ../paper/table1/output_nocbf.yaml
seeds: 1-50
seed_mode: common        # the same noise draws for every filter setting of a seed: paired comparisons
timeseries: false        # 2100 runs; rerun one with `obs_track run DIR/<run>/scenario.yaml -o ...` to see it
axes:
  - noise.range_std: [0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6]
  - zip:                 # no barrier, then the barrier at five gains (gamma is unused without it)
      filter.type: [none, cbf, cbf, cbf, cbf, cbf]
      filter.gamma: [0.1, 0.02, 0.1, 0.5, 1, 5]
