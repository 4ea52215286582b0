#!/usr/bin/env python3
"""The include directions of src/obs_track, checked: no file of a lower layer includes a higher
one, no vehicle's folder includes another's, and only io/ includes yaml-cpp (the one
place that knows YAML). The layers, lowest first (a file may include
its own layer and any lower one):

  vocabulary   math/, the key vocabulary (scenario/key_range), the plain file reader
               (io/input_file) and every parameter or kind
               header (*_params.hpp, *_kind.hpp, estimation/ekf_std_bound.hpp) and
               scenario/part_slots.hpp: plain values
               that any layer may name
  targets      targets/: the target's paths
  scenario     scenario/scenario.{hpp,cpp}, scenario/initial_conditions.hpp: the resolved
               scenario, a composition of the parameter headers
  vehicles     vehicles/*.{hpp,cpp}: the vehicle interface and what several vehicles share
  estimation   estimation/: the estimator interface, the Kalman steps, shared covariance models
  control      control/ (barriers included): controllers, barriers, the CBF filter
  sim          sim/ but the composition root: the closed loop, the integrator, the metrics
  report       report/: claims, paper values, tables
  parts        vehicles/<name>/: one vehicle's model, EKF, controllers, backup law, claims
  registry     what reaches into every part: vehicles/vehicle_registry.hpp,
               vehicles/vehicle_facts.*, scenario/scenario_keys.hpp, scenario/run_work.*,
               scenario/scenario_defaults.cpp,
               sim/build_parts.cpp (the composition root)
  (generated)  obs_track/generated/*.hpp, the build's include lists of the registered parts
               (cmake/RegisteredParts.cmake): each in the layer of what it includes
  io           io/: YAML, files, CSV
  sweep        sweep/
  calibration  calibration/: the search of unstated settings (on io/ and the batch runner)
  cli          src/cli/, src/floor/ (the programs: obs_track and the benchmark's bare-integration
               program)

KNOWN (empty today) and KNOWN_YAML list what still goes the wrong way, each with its reason; the
test fails on anything else, and on a listed exception that no longer exists (so the lists only
shrink).
Run: tests/architecture/test_layering.py (ctest: source_layering)."""

import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
ORDER = ["vocabulary", "targets", "scenario", "vehicles", "estimation", "control", "sim", "report", "parts",
         "registry", "io", "sweep", "calibration", "cli"]
REGISTRY = {"obs_track/vehicles/vehicle_registry.hpp", "obs_track/vehicles/vehicle_facts.hpp",
            "obs_track/vehicles/vehicle_facts.cpp", "obs_track/scenario/scenario_keys.hpp",
            "obs_track/scenario/run_work.hpp", "obs_track/scenario/run_work.cpp", "obs_track/scenario/scenario_defaults.cpp",
            "obs_track/sim/build_parts.cpp"}
VOCABULARY = {"obs_track/scenario/key_range.hpp", "obs_track/scenario/key_range.cpp",
              "obs_track/estimation/ekf_std_bound.hpp", "obs_track/scenario/scenario_limits.hpp",
              "obs_track/scenario/part_slots.hpp",
              # the backup laws' names, a plain enum that the backup set's parameters name
              "obs_track/vehicles/backup_law.hpp",
              # the calibration's parameters and their unit-cube map, a value type with its own
              # arithmetic and no project header: the calibration file's reader builds it
              "obs_track/calibration/parameter_space.hpp", "obs_track/calibration/parameter_space.cpp",
              # a plain reader of regular files (size-limited, located errors), no project header:
              # the scenario loader, a recorded track and the paper's values file use it
              "obs_track/io/input_file.hpp", "obs_track/io/input_file.cpp"}
# The headers the build generates from the registries' lists (cmake/RegisteredParts.cmake), each
# in the layer of the parts it includes.
GENERATED = {"obs_track/generated/barrier_parts.hpp": "control", "obs_track/generated/vehicle_parts.hpp": "parts",
             "obs_track/generated/target_paths.hpp": "targets", "obs_track/generated/nominal_params.hpp": "vocabulary",
             "obs_track/generated/estimator_params.hpp": "vocabulary"}
# Edges that still go the wrong way, each with the reason it is left: none today.
KNOWN = set()

# Files outside io/ that still include yaml-cpp, with the reason: none today (the sweep and
# calibration files' readers are io/sweep_file.cpp and io/calibration_file.cpp).
KNOWN_YAML = set()


def layer(rel):
    """The layer of a path relative to src/ (obs_track/... or cli/...)."""
    name = rel.rsplit("/", 1)[-1]
    parts = rel.split("/")
    if rel in REGISTRY:
        return "registry"
    if rel in GENERATED:
        return GENERATED[rel]
    if rel in VOCABULARY or parts[1] == "math" or name.endswith(("_params.hpp", "_kind.hpp")):
        return "vocabulary"
    if parts[0] in ("cli", "floor"):
        return "cli"
    if parts[1] == "vehicles":
        return "parts" if len(parts) > 3 else "vehicles"
    if parts[1] == "scenario":
        return "scenario"
    return parts[1]


def main():
    problems, seen_known, checked = [], set(), 0
    for path in sorted(SRC.rglob("*.[ch]pp")):
        rel = path.relative_to(SRC).as_posix()
        mine = layer(rel)
        if mine not in ORDER:
            problems.append(f"src/{rel}: in no layer ({mine}); add its folder to tests/architecture/test_layering.py")
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if re.match(r'\s*#\s*include\s+<yaml-cpp/', line) and mine != "io":
                checked += 1
                if rel in KNOWN_YAML:
                    seen_known.add((rel, "yaml-cpp"))
                else:
                    problems.append(f"src/{rel}:{number}: includes yaml-cpp outside io/: {line.strip()}")
                continue
            m = re.match(r'\s*#\s*include\s+"((?:obs_track|cli)/[^"]+)"', line)
            if not m:
                continue
            checked += 1
            target = m.group(1)
            theirs = layer(target)
            if theirs not in ORDER:
                problems.append(f"src/{rel}:{number}: includes {target}, in no layer ({theirs})")
                continue
            if mine == "parts" and theirs == "parts" and rel.split("/")[2] != target.split("/")[2]:
                problems.append(f"src/{rel}:{number}: vehicle folder {rel.split('/')[2]}/ includes another's: {target}")
            elif ORDER.index(theirs) > ORDER.index(mine):
                if (rel, target) in KNOWN:
                    seen_known.add((rel, target))
                else:
                    problems.append(f"src/{rel}:{number}: {mine} includes {theirs} (higher): {target}")
    for rel in sorted(KNOWN_YAML - {r for r, t in seen_known if t == "yaml-cpp"}):
        problems.append(f"tests/architecture/test_layering.py: KNOWN_YAML src/{rel} no longer includes yaml-cpp: remove it")
    for rel, target in sorted(KNOWN - seen_known):
        problems.append(f"tests/architecture/test_layering.py: KNOWN edge src/{rel} -> {target} is gone: remove it")
    for p in problems:
        print(p)
    print(f"{checked} includes checked, {len(seen_known)} known exceptions, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
