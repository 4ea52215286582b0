#!/usr/bin/env python3
"""How many translation units a change to one part's header recompiles, as the build records it.

Usage: scripts/rebuild-coupling.py NINJA_BUILD_DIR [HEADER ...] [--list]

Reads the dependencies the compiler recorded for every object of a built tree and prints, for
each header, the objects whose recorded dependencies include it: exactly what the build
recompiles after the header is touched. A Ninja tree is read with `ninja -t deps`; a Makefile
tree (CMake's default generator, as scripts/build.sh makes it) from the compiler's own
dependency files beside the objects (`*.o.d`, written by -MD). Without headers: every registered part's headers (each vehicle's
part, parameters and model, each barrier's part and class). --list names the objects.
"""

import glob
import os
import subprocess
import sys


def makefile_dependencies(build):
    deps = {}
    for depfile in glob.glob(os.path.join(build, "**", "*.o.d"), recursive=True):
        obj = depfile[: -len(".d")]
        if not os.path.exists(obj):
            continue
        text = open(depfile, encoding="utf-8", errors="replace").read().replace("\\\n", " ")
        _, _, listed = text.partition(": ")
        files = [os.path.realpath(os.path.join(build, d)) for d in listed.split()]
        if not files or not os.path.exists(files[0]):
            continue  # an object left from a source since removed or moved
        deps[os.path.relpath(obj, build)] = set(files)
    return deps


def recorded_dependencies(build):
    if not os.path.exists(os.path.join(build, "build.ninja")):
        return makefile_dependencies(build)
    out = subprocess.run(["ninja", "-C", build, "-t", "deps"], capture_output=True, text=True, check=True).stdout
    deps, current = {}, None
    for line in out.splitlines():
        if line and not line.startswith(" "):
            current = line.split(":")[0]
            deps[current] = set()
        elif line.strip() and current:
            deps[current].add(os.path.realpath(os.path.join(build, line.strip())))
    return {o: d for o, d in deps.items() if o.endswith(".o")}


def default_headers(root):
    src = os.path.join(root, "src/obs_track")
    found = []
    for folder in sorted(glob.glob(os.path.join(src, "vehicles/*/"))):
        name = os.path.basename(os.path.dirname(folder))
        found += [os.path.join(folder, f"{name}{suffix}.hpp") for suffix in ("_part", "_params", "")]
    for part in sorted(glob.glob(os.path.join(src, "control/barriers/*_barrier_part.hpp"))):
        found += [part, part.replace("_part.hpp", "_params.hpp"), part.replace("_part.hpp", ".hpp")]
    return [h for h in found if os.path.exists(h)]


def own_files(rel):
    """Whether an object is the part's own (its source folder or files, and its tests) for a
    header at `rel` (relative to src/obs_track): a vehicle's folder and tests/vehicles/<name>/, a
    barrier's <name>_barrier* files and its tests and fixture in tests/control/barriers/."""
    parts = rel.split("/")
    if parts[0] == "vehicles" and len(parts) > 2:
        name = parts[1]
        return lambda o: o.startswith(f"src/obs_track/vehicles/{name}/") or o.startswith(f"vehicles/{name}/")
    if parts[:2] == ["control", "barriers"] and "_barrier" in parts[2]:
        name = parts[2].split("_barrier")[0]
        return lambda o: (o.startswith(f"src/obs_track/control/barriers/{name}_barrier")
                          or o.startswith(f"control/barriers/{name}_") or o.startswith(f"control/barriers/test_{name}_"))
    return None


def main(argv):
    args = [a for a in argv if a != "--list"]
    if not args:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    build, headers = args[0], args[1:]
    root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    deps = recorded_dependencies(build)
    if not deps:
        print(f"{build}: no recorded dependencies (a Ninja build, built once, is needed)", file=sys.stderr)
        return 2
    for header in headers or default_headers(root):
        path = os.path.realpath(header)
        objects = sorted(o for o, d in deps.items() if path in d)
        rel = os.path.relpath(path, root)
        own = own_files(os.path.relpath(path, os.path.join(root, "src/obs_track")))
        outside = f"  ({sum(1 for o in objects if not own(o.split('.dir/')[-1]))} outside its own files and tests)" if own else ""
        print(f"{len(objects):4d} of {len(deps)}  {rel}{outside}")
        if "--list" in argv:
            for o in objects:
                print(f"        {o.split('.dir/')[-1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
