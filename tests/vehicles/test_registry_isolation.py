#!/usr/bin/env python3
"""A vehicle with its own folder lives there and in its one registration line: no source file
outside src/obs_track/vehicles/<name>/ and the registry (vehicles/vehicle_kind.hpp, its line;
the build generates its include from that line) names it in code
(comments, which may explain a design by its example, aside). This is what makes a new vehicle
one folder and one line (docs/guide/extending.md, "A new vehicle"); it fails, naming the file
and line, when shared code starts to special-case a vehicle."""

import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
REGISTRY = SRC / "obs_track/vehicles/vehicle_kind.hpp"


def code_only(text):
    """The text with // and /* */ comments and string literals blanked, lines kept: a key's
    meaning may name a vehicle as its example, as a comment may."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""' + "\n" * text.count("\n", i, j + 1))
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def main():
    registered = [r for r in re.findall(r"X\((\w+),\s*(\w+)\)", REGISTRY.read_text()) if r != ("name", "Part")]
    if not registered:
        print(f"{REGISTRY}: no X(name, Part) line in OBS_TRACK_VEHICLES")
        return 1
    problems = []
    checked = 0
    for name, _part in registered:
        folder = SRC / "obs_track/vehicles" / name
        if not folder.is_dir():
            problems.append(f"{REGISTRY.relative_to(ROOT)}: vehicle '{name}' has no folder src/obs_track/vehicles/{name}/")
            continue
        checked += 1
        word = re.compile(r"\b" + name + r"\b|\b" + name.capitalize() + r"[A-Z_a-z]*")
        for path in sorted(SRC.rglob("*.[ch]pp")):
            if path == REGISTRY or folder in path.parents:
                continue
            for number, line in enumerate(code_only(path.read_text()).splitlines(), 1):
                if word.search(line):
                    problems.append(f"{path.relative_to(ROOT)}:{number}: names vehicle '{name}' outside its folder: {line.strip()}")
    if checked == 0:
        print("no registered vehicle has its own folder: nothing to check")
        return 0
    for p in problems:
        print(p)
    print(f"{checked} vehicle folder(s) checked, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
