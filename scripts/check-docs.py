#!/usr/bin/env python3
"""The repository stands alone (ctest: docs_self_contained).

1. Every relative link and image in the repository's Markdown files resolves to a file or
   directory of the repository; no link leaves it (http:, https:, or a path outside the tree).
2. No tracked text file cites material that a clone does not contain: the project's private
   specification files or the directory beside the repository that holds them.
3. Every path of the repository that a tracked text file names in its text (a scenario's header
   naming its results page, a comment naming a test, a page naming a script), such as
   `docs/results/table1.md` or `tests/control/test_one_step_mpc.cpp`, exists, from the root or
   from the file's folder. Placeholders (`scenarios/x.yaml`, `configs/VEHICLE.yaml`, a path with
   `{`, `*`, `<` or `$`) are not paths.

Usage: check-docs.py
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Spelled in pieces so that this file does not match itself.
FORBIDDEN = ["../" + "shared", "/work/" + "shared", "SCENARIOS" + ".md", "GLIDER" + ".md"]
SKIP_DIRS = {".git", "results"}
TEXT_EXT = {".md", ".cpp", ".hpp", ".h", ".txt", ".yaml", ".yml", ".sh", ".py", ".in", ".csv", ".dict", ""}


def files():
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files"], capture_output=True, text=True, check=True).stdout
        listed = [l for l in out.splitlines() if l]
        # Untracked new files count too (a check before the commit).
        extra = subprocess.run(["git", "-C", ROOT, "ls-files", "--others", "--exclude-standard"],
                               capture_output=True, text=True, check=True).stdout
        listed += [l for l in extra.splitlines() if l]
        return sorted(set(listed))
    except (OSError, subprocess.CalledProcessError):
        found = []
        for d, dirs, names in os.walk(ROOT):
            dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
            found += [os.path.relpath(os.path.join(d, n), ROOT) for n in names]
        return sorted(found)


# A path of the repository as a text names it: a top-level folder, then a file with an extension.
NAMED_PATH = re.compile(r"(?<![\w/.-])((?:docs|scenarios|scripts|configs|src|tests|python|fuzz|packaging)/"
                        r"[\w./-]*\w\.(?:md|png|svg|yaml|csv|py|sh|hpp|cpp|txt|in))\b")


def placeholder(path):
    stem = os.path.splitext(os.path.basename(path))[0]
    return any(c in path for c in "{*<$%") or stem == "x" or (stem.isupper() and len(stem) > 1)


def named_paths(rel, text):
    """check 3: the paths `rel` names that exist neither from the root nor from its folder."""
    missing = []
    for n, line in enumerate(text.splitlines(), 1):
        for m in NAMED_PATH.finditer(line):
            target = m.group(1)
            if placeholder(target):
                continue
            if not (os.path.exists(os.path.join(ROOT, target)) or
                    os.path.exists(os.path.join(ROOT, os.path.dirname(rel), target))):
                missing.append(f"{rel}:{n}: names '{target}': no such file in the repository")
    return missing


def main():
    problems = []
    for rel in files():
        path = os.path.join(ROOT, rel)
        if not os.path.isfile(path) or rel.startswith("results/") or rel == "scripts/check-docs.py":
            continue
        if os.path.splitext(rel)[1] not in TEXT_EXT:
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            for word in FORBIDDEN:
                if word in line:
                    problems.append(f"{rel}:{n}: cites '{word}', which a clone of the repository does not contain")
        if not rel.startswith("docs/results/data/") and not rel.startswith("CHANGELOG"):
            problems += named_paths(rel, text)
        if not rel.endswith(".md"):
            continue
        in_code = False
        for n, line in enumerate(text.splitlines(), 1):
            if line.startswith("```"):
                in_code = not in_code
                continue
            if in_code:
                continue
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                if re.match(r"^[a-z]+:", target):
                    problems.append(f"{rel}:{n}: link '{target}' leaves the repository")
                    continue
                target = target.split("#", 1)[0]
                if not target:
                    continue
                resolved = os.path.normpath(os.path.join(os.path.dirname(path), target))
                if not resolved.startswith(ROOT + os.sep) and resolved != ROOT:
                    problems.append(f"{rel}:{n}: link '{target}' points outside the repository")
                elif not os.path.exists(resolved):
                    problems.append(f"{rel}:{n}: link '{target}': no such file")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check-docs: {len(problems)} problem(s)", file=sys.stderr)
        sys.exit(1)
    print("check-docs: every link resolves inside the repository, every path named exists; nothing cites outside it")


if __name__ == "__main__":
    main()
