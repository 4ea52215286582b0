# The observability MPC's weight beta (paper Eq. 23: beta on the tracking error, 1 - beta on
# the observability metric -B), which the paper says must be tuned: the unicycle of Table III
# under output feedback, 20 seeds per value, the same noise draws at every beta (paired).
#   obs_track sweep scenarios/studies/beta_sweep_unicycle.yaml -o results/beta_sweep_unicycle
#   python3 -m obs_track.plot sweep -o results/beta_sweep_unicycle -x controller.observability_mpc.beta results/beta_sweep_unicycle
sweep_version: 1
name: beta_sweep_unicycle
base: ../paper/table3/unicycle_optimize.yaml
seeds: 1-20
seed_mode: common
timeseries: false
axes:
  - controller.observability_mpc.beta: [0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 1.0]
