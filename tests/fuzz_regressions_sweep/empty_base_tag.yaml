# The observability MPC's weigdepth_top scriptscripts/plot-sweep.sh s/beta_sweep_unicycle -x controller.observability_mpc.beta results/beta_sweep_unicycle
sweep_version: 1
name: beta_sweep_unicycle
base: !../paper/table3/unicycle_optimize.yaml
seeds: 1-20
seed_mode: common
timeseries: false
axes:
  - controller.observability_mpc.bmethodeta: [0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 1.0]
