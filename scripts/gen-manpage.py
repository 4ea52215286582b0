#!/usr/bin/env python3
"""Writes the manual page obs_track(1) from the program's own help: `obs_track --help` gives the
NAME, the SYNOPSIS's first line, the options and the list of subcommands; each subcommand's
`obs_track SUB --help` gives its section (usage, positionals, options). Nothing is written by
hand but the FILES and SEE ALSO sections, so the page says what the program it ships with says
(the build runs this on the program it has just linked; the Debian package installs the result
as /usr/share/man/man1/obs_track.1.gz).

Usage: gen-manpage.py OBS_TRACK_BINARY -o OUT [--version V] [--date YYYY-MM-DD] [--docdir DIR]
                      [--datadir DIR]
OUT ending in .gz is compressed as `gzip -9n` would (no name, no time stamp: the same input
gives the same bytes). The date defaults to SOURCE_DATE_EPOCH's, else today's (UTC).
"""
import argparse
import datetime
import gzip
import os
import re
import subprocess
import sys


def fail(message):
    print("gen-manpage: " + message, file=sys.stderr)
    sys.exit(1)


def help_text(binary, *args):
    r = subprocess.run([binary, *args, "--help"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{binary} {' '.join(args)} --help exited {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def parse_help(text, binary=None):
    """CLI11's help: a description line, "Usage: ...", then sections ("Options:", ...) of
    entries "  SPEC   DESCRIPTION", a description that does not fit beside its SPEC continuing
    on lines indented further. Returns (description, usage, [(section, [(spec, desc)])])."""
    lines = text.rstrip("\n").split("\n")
    description, usage, sections = [], None, []
    for line in lines:
        if not line.strip():
            continue
        if usage is None:
            if line.startswith("Usage: "):
                usage = line[len("Usage: "):].strip()
                # The program as it was called (a path, which may hold spaces): its name.
                if binary and usage.startswith(binary):
                    first, rest = binary, usage[len(binary):].strip()
                else:
                    first, _, rest = usage.partition(" ")
                usage = " ".join(filter(None, [os.path.basename(first), rest]))
            else:
                description.append(line.strip())
            continue
        m = re.fullmatch(r"(\S[^:]*):", line)
        if m:
            sections.append((m.group(1), []))
            continue
        if not sections:
            fail(f"help text: a line before any section: {line!r}")
        entries = sections[-1][1]
        m = re.fullmatch(r"  (\S.*?)(?: {2,}(\S.*))?", line)
        if m:
            entries.append([m.group(1), m.group(2) or ""])
        elif line.startswith("    ") and entries:
            entries[-1][1] = (entries[-1][1] + " " + line.strip()).strip()
        else:
            fail(f"help text: a line neither an entry nor its continuation: {line!r}")
    if usage is None:
        fail("help text without a 'Usage:' line")
    return " ".join(description), usage, [(name, [tuple(e) for e in entries]) for name, entries in sections]


def esc(text):
    """roff text: backslashes and minus signs escaped, a leading dot or quote made harmless."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text[:1] in (".", "'"):
        text = "\\&" + text
    return text


def spec_roff(spec, literal=False):
    """"-o,--output TEXT REQUIRED" -> bold names, italic values, the rest as it is; a positional's
    name italic, a subcommand's (literal) bold."""
    words = spec.split(" ")
    head, rest = words[0], words[1:]
    if head.startswith("-"):
        head = ", ".join(f"\\fB{esc(name)}\\fR" for name in head.split(","))
    else:
        head = f"\\f{'B' if literal else 'I'}{esc(head)}\\fR"
    tail = []
    for w in rest:
        if w in ("REQUIRED", "..."):
            tail.append(esc(w))
        else:
            tail.append(f"\\fI{esc(w)}\\fR")
    return " ".join([head, *tail])


def usage_roff(usage):
    """"obs_track run [OPTIONS] scenario" -> program and subcommand bold, the rest italic."""
    words = usage.split(" ")
    out = []
    for i, w in enumerate(words):
        if i == 0 or (i == 1 and re.fullmatch(r"[a-z][a-z-]*", w)):
            out.append(f"\\fB{esc(w)}\\fR")
        elif w.startswith("[") and w.endswith("]"):
            out.append(f"[\\fI{esc(w[1:-1])}\\fR]")
        else:
            out.append(f"\\fI{esc(w)}\\fR")
    return " ".join(out)


def entries_roff(entries, literal=False):
    out = []
    for spec, desc in entries:
        out += [".TP", spec_roff(spec, literal), esc(desc) if desc else ""]
    return [line for line in out if line != ""]


def manpage(binary, version, date, docdir, datadir):
    description, usage, sections = parse_help(help_text(binary), binary)
    name = os.path.basename(usage.split(" ")[0])
    summary = description.split(": ", 1)[1] if description.startswith(name + ": ") else description
    subcommands = dict(sections).get("Subcommands")
    if not subcommands:
        fail(f"{binary} --help lists no subcommands")
    subs = []
    for sub, sub_summary in subcommands:
        sub_description, sub_usage, sub_sections = parse_help(help_text(binary, sub), binary)
        if not sub_usage.startswith(f"{name} {sub}"):
            fail(f"{name} {sub} --help: usage {sub_usage!r}")
        subs.append((sub, sub_description or sub_summary, sub_usage, sub_sections))

    page = [
        f'.\\" Generated by scripts/gen-manpage.py from {esc(name)} \\-\\-help and each subcommand\'s \\-\\-help.',
        f'.TH {name.upper()} 1 "{date}" "{esc(name)} {esc(version)}" "User Commands"',
        ".SH NAME",
        f"{esc(name)} \\- {esc(summary)}",
        ".SH SYNOPSIS",
    ]
    for i, u in enumerate([usage] + [s[2] for s in subs]):
        if i:
            page.append(".br")
        page.append(usage_roff(u))
    page += [".SH DESCRIPTION", f"\\fB{esc(name)}\\fR: {esc(summary)}.",
             "It works through the subcommands below, each with its own options;",
             "\\fB\\-\\-help\\fR after a subcommand prints them."]
    for section, entries in sections:
        if section == "Subcommands":
            continue
        page += [f".SH {esc(section.upper())}"] + entries_roff(entries)
    page.append(".SH SUBCOMMANDS")
    page += entries_roff(subcommands, literal=True)
    for sub, sub_description, sub_usage, sub_sections in subs:
        page += [f'.SS "{esc(name)} {esc(sub)}"', esc(sub_description), ".PP", usage_roff(sub_usage)]
        for section, entries in sub_sections:
            page += [".PP", f"\\fI{esc(section)}:\\fR", ".RS 4"] + entries_roff(entries) + [".RE"]
    page += [
        ".SH FILES",
        ".TP",
        f"\\fI{esc(datadir)}/configs/\\fR",
        "Every vehicle's scenario keys with their defaults, commented (one file per vehicle).",
        ".TP",
        f"\\fI{esc(datadir)}/scenarios/\\fR",
        "The bundled scenarios: paper/ (the paper's tables and figures), studies/, examples/, auv/, rov/ and bench/.",
        ".TP",
        f"\\fI{esc(docdir)}/\\fR",
        "The guides and the reference (the scenario keys, the output columns, the exit codes).",
        ".SH EXIT STATUS",
        f"0 on success; the other codes and their meanings are in \\fI{esc(docdir)}/docs/reference/exit\\-codes.md\\fR.",
        ".SH SEE ALSO",
        f"\\fI{esc(docdir)}/docs/guide/README.md\\fR; the Python package \\fBobs_track\\fR "
        "(\\fBpython3 \\-m obs_track.plot \\-\\-help\\fR).",
    ]
    return "\n".join(page) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("binary")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--version", default=None, help="default: the program's --version")
    ap.add_argument("--date", default=None)
    ap.add_argument("--docdir", default="/usr/share/doc/obs-track")
    ap.add_argument("--datadir", default="/usr/share/obs_track")
    a = ap.parse_args()
    version = a.version
    if version is None:
        r = subprocess.run([a.binary, "--version"], capture_output=True, text=True)
        version = r.stdout.strip().split()[-1] if r.returncode == 0 and r.stdout.strip() else "unknown"
    date = a.date
    if date is None:
        epoch = os.environ.get("SOURCE_DATE_EPOCH")
        when = (datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch
                else datetime.datetime.now(datetime.timezone.utc))
        date = when.strftime("%Y-%m-%d")
    text = manpage(a.binary, version, date, a.docdir.rstrip("/"), a.datadir.rstrip("/")).encode("utf-8")
    tmp = a.output + ".tmp"
    with open(tmp, "wb") as f:
        if a.output.endswith(".gz"):
            # gzip -9n: level 9, no file name and a zero time stamp in the header.
            with gzip.GzipFile(filename="", mode="wb", compresslevel=9, fileobj=f, mtime=0) as z:
                z.write(text)
        else:
            f.write(text)
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
