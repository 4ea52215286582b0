# Study: when does the glider under output feedback run away, as in the paper's
# failed column of Table II, and does the barrier prevent it? The initial estimation error
# grows from 0.5 to 3 m along (0.6, -0.8), across the initial line of sight (the glider
# starts at (3, 1) m from the target), at two range noise levels, with and without the
# barrier, for both depth references (the paper's z_d = z and the triangle wave). 50 seeds,
# the same noise draws at every grid point (paired). A runaway is judged from the summary by
# scripts/glider-runaway-table.sh (docs/results/glider-paper-text.md says how).
#   obs_track sweep scenarios/studies/glider_runaway.yaml -o results/glider_runaway -j 1
#   scripts/glider-runaway-table.sh results/glider_runaway/runs.csv   (reproduce.sh does both)
sweep_version: 1
name: glider_runaway
base: glider_runaway_base.yaml
seeds: 1-50
seed_mode: common
timeseries: false
axes:
  - controller.backstepping.depth_reference: [triangle, current]
  - noise.range_std: [0.2, 0.5]
  - initial.estimate_offset: [[0.3, -0.4], [0.6, -0.8], [1.2, -1.6], [1.5, -2.0], [1.8, -2.4]]
  - filter.type: [none, cbf]
