# A small sweep for the README's quick start: Table I's unicycle under output feedback, the
# barrier off and on, at two range-noise levels, seeds 1-4, 100 s each (16 runs, about a second).
#   obs_track sweep scenarios/examples/quick_sweep.yaml -o out/sweep
sweep_version: 1
name: quick_sweep
base: ../paper/table1/output_cbf.yaml
seeds: 1-4
set: {simulation.duration: 100}
axes:
  - noise.range_std: [0.1, 0.4]
  - filter.type: [none, cbf]
