#!/usr/bin/env python3
"""Writes a team scenario of N trackers on the target-localization setup (docs/model/teams.md)
to stdout, from scenarios/localization/three_trackers.yaml's top level (the target, the
vehicle, the ranges, the target's EKF, the pursuit law with k_z = 0.1).

Usage: team-scenario.py N LAYOUT [--distributed|--independent]
  LAYOUT ring:    starts on a 50 m circle about the target at angles -pi/2 + 2 pi i / N, heading
                  along it; phases spread evenly (team.coordination.even_spacing) and coordinated
                  on the ring (gain 0.02), as the setup's three trackers are;
  LAYOUT bunched: starts 12 m apart in a row 50 m south of the target, all at phase 0 and not
                  coordinated: every pursuit law aims at the same point of the circle.
Tracker 1 starts where the setup's tracker 1 does in both layouts' first slot ((0, -50) m for ring).
Every tracker starts its estimate at the setup's tracker 1's: q_hat = (-20, -15) m.
"""
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    if len(sys.argv) < 3 or sys.argv[2] not in ("ring", "bunched"):
        sys.exit(__doc__)
    n, layout = int(sys.argv[1]), sys.argv[2]
    if not 1 <= n <= 64:
        sys.exit("team-scenario: N from 1 to 64")
    estimation = "independent" if "--independent" in sys.argv else "distributed"
    base = open(os.path.join(ROOT, "scenarios", "localization", "three_trackers.yaml"), encoding="utf-8").read()
    head = base[:base.index("\nteam:")]
    if layout == "bunched":
        # Every tracker at the setup's one-tracker gamma(0) and phase 0.
        head = head.replace("initial_parameter: 5.497787143782138", "initial_parameter: -0.7853981633974483")
    lines = [f"# {n} trackers, layout {layout} (scripts/team-scenario.py)", "team:", f"  estimation: {estimation}",
             "  fusion: average", "  link:", "    period: 2", "  coordination:"]
    lines += ["    gain: 0.02", "    even_spacing: true"] if layout == "ring" else ["    gain: 0"]
    lines.append("trackers:")
    for i in range(n):
        if layout == "ring":
            a = -math.pi / 2 + 2 * math.pi * i / n
            x, y, heading = 50 * math.cos(a), 50 * math.sin(a), a + math.pi / 2
        else:
            x, y, heading = 12.0 * (i - (n - 1) / 2), -50.0, 0.0
        lines += ["  - initial:", f"      relative_position: [{x!r}, {y!r}]", f"      heading: {heading!r}"]
    sys.stdout.write(head + "\n" + "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
