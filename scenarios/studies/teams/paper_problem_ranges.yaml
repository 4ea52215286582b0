# The paper's problem in a team (docs/model/teams.md, "Ranges between trackers"): three unicycles
# of Table I's setting, each estimating its own position from its range to the communicated
# target, and each also ranging the other two (team.tracker_ranges: a ranging message at every
# sample, its range and the sender's estimate arriving together). Under output feedback with no
# observability barrier a lone tracker that drives straight at the target drifts; its teammates'
# ranges, from other directions, fix it. docs/results/teams.md compares this file with and
# without the ranges, with and without the paper's barrier, over seeds 1-100
# (scripts/team-study.py).
schema_version: 1
name: teams/paper_problem_ranges
vehicle:
  type: unicycle
filter:
  type: none
feedback: output
team:
  tracker_ranges:
    period: 0
    range_std: 0.5
    update: split_covariance_intersection
trackers:
  - ranges_to: [2, 3]
  - ranges_to: [1, 3]
    initial:
      relative_position: [30, -40]
  - ranges_to: [1, 2]
    initial:
      relative_position: [-40, -20]
