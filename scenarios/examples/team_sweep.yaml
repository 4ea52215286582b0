# A sweep of teams (docs/guide/sweeps.md, "Teams"): the target-localization setup with one, two
# and three trackers (the `trackers` list itself is the axis, one list per grid point), each over a
# link that loses no message and one that loses 30 %, seeds 1-4 (24 runs, a few seconds).
#   obs_track sweep scenarios/examples/team_sweep.yaml -o out/team_sweep
# runs.csv has the team's columns (trackers, target_err_mean_m, messages_lost, ...) and every
# tracker's (tracker<i>_...; nan past a smaller team's last); the varied list is the column
# `trackers` of plan.csv's values (`axis:trackers` in Python's load_sweep).
sweep_version: 1
name: team_sweep
base: ../localization/three_trackers.yaml
seeds: 1-4
timeseries: false
axes:
  - trackers:
      # One tracker: the base's first, alone (it hears and follows nobody).
      - - {hears: [], follows: []}
      # Two, half a turn apart, each hearing and following the other.
      - - {hears: [2], follows: [2]}
        - hears: [1]
          follows: [1]
          initial: {relative_position: [0, 30], heading: -1.5707963267948966}
          estimation: {target_cv: {initial_position: [30, 0], initial_variance: [150, 150, 0.5, 0.5]}}
          controller: {pursuit_circle: {phase: 3.141592653589793, initial_parameter: 4.319689898685965}}
      # Three: the base's own ring.
      - - {hears: [2], follows: [3]}
        - hears: [3]
          follows: [1]
          initial: {relative_position: [30, 20], heading: 1.5707963267948966}
          estimation: {target_cv: {initial_position: [30, -35], initial_variance: [250, 200, 0.5, 0.5]}}
          controller: {pursuit_circle: {phase: 2.0943951023931953, initial_parameter: 4.71238898038469}}
        - hears: [1]
          follows: [2]
          initial: {relative_position: [0, 30], heading: -1.5707963267948966}
          estimation: {target_cv: {initial_position: [30, 0], initial_variance: [150, 150, 0.5, 0.5]}}
          controller: {pursuit_circle: {phase: 4.1887902047863905, initial_parameter: 4.319689898685965}}
  - team.link.dropout: [0, 0.3]
