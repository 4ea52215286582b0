# The three-tracker case of the target-localization setup (docs/results/teams.md, study (d)) with
# its link losing 0, 10, 25 and 50 % of the messages independently, and 25 and 50 % in bursts of
# mean length 3, seeds 1-100 (600 runs, a minute on two cores):
#   obs_track sweep scenarios/studies/teams/link_dropout.yaml -o out/link_dropout
# Every run is the study script's run of the same case and seed (scripts/team-study.py), so
# aggregate.csv holds the study's means.
sweep_version: 1
name: link_dropout
base: ../../localization/three_trackers.yaml
seeds: 1-100
timeseries: false
axes:
  - zip:
      team.link.dropout: [0, 0.1, 0.25, 0.5, 0.25, 0.5]
      team.link.dropout_model: [independent, independent, independent, independent, bursty, bursty]
      team.link.burst_length: [3, 3, 3, 3, 3, 3]
