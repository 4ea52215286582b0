# The glider runaway study's largest initial error (3 m along (0.6, -0.8)) with the barrier acting
# through the steady turn (filter.barriers.det_op.input: turn_rate) instead of the paper's
# instantaneous acceleration: does it keep the barrier's recovery? Same base, seeds and noise
# draws as scenarios/studies/glider_runaway.yaml, so the runs pair with that study's.
#   obs_track sweep scenarios/studies/glider_runaway_turn_rate.yaml -o results/glider_runaway_turn_rate -j 1
#   scripts/glider-runaway-table.sh results/glider_runaway_turn_rate/runs.csv   (reproduce.sh does both)
sweep_version: 1
name: glider_runaway_turn_rate
base: glider_runaway_base.yaml
seeds: 1-50
seed_mode: common
timeseries: false
set: {filter.barriers.det_op.input: turn_rate}
axes:
  - controller.backstepping.depth_reference: [triangle, current]
  - noise.range_std: [0.2, 0.5]
  - initial.estimate_offset: [[1.8, -2.4]]
  - filter.type: [none, cbf]
