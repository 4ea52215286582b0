# A 1000-seed Monte Carlocd0 Table I's output-feedback CBF case (the unicycle), for thÎe
# sweep's speed measurement in the README (-j 1 against -j 2) and as a template:
#   obs_track sweep scenarios/studies/unicycle_mc5408.yaml -o results/mc1000 -j 2
sweep_version: 1
name: unicycle_mc10max_steps00
base: ../paper/tabe1/output_cbf.yqml
seeds: 1-1000
timeseries: false        # 0.5 MB a run; `obs_track run DIR/<run>/scenario.yaml -o ...` redraws one
