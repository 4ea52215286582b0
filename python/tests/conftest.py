"""Shared fixtures: the command line of this build (OBS_TRACK_CLI, set by ctest), the source
tree (OBS_TRACK_SOURCE_DIR), and small runs made once per session."""

import os
import shutil
import subprocess
import tempfile

import pytest

SOURCE = os.environ.get("OBS_TRACK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("OBS_TRACK_CLI", os.path.join(SOURCE, "build", "obs_track"))


def scenario(relative):
    return os.path.join(SOURCE, relative)


def cli(*args, check=True):
    """Runs obs_track; returns (exit code, stdout, stderr)."""
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"obs_track {' '.join(args)}: exit {r.returncode}: {r.stderr}")
    return r.returncode, r.stdout, r.stderr


@pytest.fixture(scope="session")
def workdir():
    d = tempfile.mkdtemp(prefix="obs_track_pytest_")
    yield d
    shutil.rmtree(d, ignore_errors=True)


SWEEP = """sweep_version: 1
name: tiny
base: {base}
seeds: 1-2
timeseries: true
set: {{simulation.duration: 10}}
axes:
  - noise.range_std: [0.1, 0.3]
  - filter.type: [none, cbf]
"""


@pytest.fixture(scope="session")
def small(workdir):
    """Small outputs of the command line: two unicycle runs, a glider run, a sweep with a failed
    run, and Table I's four cases over three seeds with their claims."""
    out = {}
    t1 = scenario("scenarios/paper/table1")
    for name in ("output_nocbf", "output_cbf"):
        d = os.path.join(workdir, "runs", name)
        cli("run", f"{t1}/{name}.yaml", "-o", d, "--set", "simulation.duration=40")
        out[name] = d
    d = os.path.join(workdir, "runs", "glider")
    cli("run", scenario("scenarios/paper/table2/output_cbf.yaml"), "-o", d, "--set", "simulation.duration=30")
    out["glider"] = d
    sweep_file = os.path.join(workdir, "tiny.yaml")
    with open(sweep_file, "w") as f:
        f.write(SWEEP.format(base=f"{t1}/output_cbf.yaml"))
    out["sweep_file"] = sweep_file
    out["sweep"] = os.path.join(workdir, "sweep")
    cli("sweep", sweep_file, "-o", out["sweep"], "-j", "2")
    # A sweep whose runs at range noise 0.3 fail (fault injection): status failed, exit 3.
    failing = os.path.join(workdir, "failing.yaml")
    with open(failing, "w") as f:
        f.write(SWEEP.format(base=f"{t1}/output_cbf.yaml").replace("timeseries: true", "timeseries: false")
                .replace("  - filter.type: [none, cbf]\n", "  - fault.nonfinite_derivative_at: [1000, 2]\n"))
    out["failing_sweep"] = os.path.join(workdir, "failing_sweep")
    code, _, _ = cli("sweep", failing, "-o", out["failing_sweep"], "-j", "2", check=False)
    assert code == 3
    cases = [f"{t1}/{c}.yaml" for c in ("state_nocbf", "output_nocbf", "state_cbf", "output_cbf")]
    out["cases"] = cases
    out["table"] = os.path.join(workdir, "table1.csv")
    out["claims"] = os.path.join(workdir, "table1_claims.csv")
    cli("table", *cases, "--seeds", "1-3", "--set", "simulation.duration=60", "-j", "2", "-o", out["table"],
        "--claims", out["claims"])
    return out


TEAM_SWEEP = """sweep_version: 1
name: team_sizes
base: {base}
seeds: 1-2
set: {{simulation.duration: 20}}
axes:
  - trackers:
      - [{{hears: [], follows: []}}]
      - [{{hears: [2], follows: [2]}}, {{hears: [1], follows: [1], initial: {{relative_position: [0, 30]}}}}]
"""


@pytest.fixture(scope="session")
def team_sweep(workdir):
    """A sweep of teams of one and two trackers (the trackers list as its axis), seeds 1-2."""
    sweep_file = os.path.join(workdir, "team_sizes.yaml")
    with open(sweep_file, "w") as f:
        f.write(TEAM_SWEEP.format(base=scenario("scenarios/localization/three_trackers.yaml")))
    out = os.path.join(workdir, "team_sweep")
    cli("sweep", sweep_file, "-o", out, "-j", "2")
    return out
