# The observability MPC's weight beta (paper Eq. 23: beta on the tracking error, 1 - beta on
# the observability metric -B, on the tail angle), which the paper says must be tuned: the glider of Table III
# under output feedback, 20 seeds per value, the same noise draws at every beta (paired).
#   obs_track sweep scenarios/studies/beta_sweep_glider.yaml -o results/beta_sweep_glider
#   python3 -m obs_track.plot sweep -o results/beta_sweep_glider -x controller.observability_mpc.beta results/beta_sweep_glider
sweep_version: 1
name: beta_sweep_glider
base: ../paper/table3/glider_optimize.yaml
seeds: 1-20
seed_mode: common
timeseries: false
axes:
  - controller.observability_mpc.beta: [0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 1.0]
