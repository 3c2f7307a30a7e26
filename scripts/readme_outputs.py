#!/usr/bin/python3
"""Keeps the command outputs quoted in README.md and docs/*.md in step with the build.

A quoted output is a fenced block right after a marker line

    <!-- output: gnomon trim atmos_11 -->
    ```
    $ build/gnomon trim atmos_11
    ...
    ```

The command runs from the repository root with `gnomon` replaced by BUILD/gnomon. Lines that
report wall time or a temporary path vary from run to run; they are masked before comparing
(MASKS below) and written as the run printed them.

A timing is quoted the same way after `<!-- timing: COMMAND -->`: a benchmark's output, whose
figures change from run to run. `--kind timing --write` measures them again and writes them;
`--kind timing --check` runs the command and compares with every number masked, so that a
timing quote cannot outlive the command, its options or the shape of what it prints. Tests never
assert the figures themselves, so the check sets GNOMON_TIMING_SHAPE_ONLY=1, with which
bench/bench_table.py measures briefly instead of well.

Usage: scripts/readme_outputs.py [--build DIR] [--kind output|timing] [--only TEXT] (--check | --write) FILE...
--check exits 1 and prints a diff when a quoted output differs from what the build prints.
"""
import argparse
import difflib
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- (output|timing): (.+?) -->$")
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
# What changes between runs of the same build: timings.
MASKS = [
    (re.compile(r"wall time [0-9.]+ s"), "wall time <t> s"),
    (re.compile(r"wall_time_s\": [0-9.e+-]+"), 'wall_time_s": <t>'),
]


def masked(text, kind="output"):
    if kind == "timing":
        return NUMBER.sub("<n>", text)
    for pattern, repl in MASKS:
        text = pattern.sub(repl, text)
    return text


def run(command, build, shape_only=False):
    """Runs a quoted command through the shell from the repository root. A `gnomon` at the start
    of the command or of a pipeline stage is the build's; {build} is the build directory."""
    shown = "$ " + re.sub(r"(^|[|&;]\s*)gnomon ", r"\1build/gnomon ", command).replace(
        "{build}", "build")
    real = re.sub(r"(^|[|&;]\s*)gnomon ", lambda m: m.group(1) + str(Path(build) / "gnomon") + " ",
                  command).replace("{build}", str(build))
    env = dict(os.environ, GNOMON_BUILD_DIR=str(build))
    if shape_only:
        env["GNOMON_TIMING_SHAPE_ONLY"] = "1"
    proc = subprocess.run(real, shell=True, cwd=ROOT, capture_output=True, text=True, env=env)
    return shown + "\n" + (proc.stdout + proc.stderr).rstrip("\n")


def process(path, build, write, kind, only=None):
    lines = Path(path).read_text().split("\n")
    out, changed, problems = [], False, []
    i = 0
    while i < len(lines):
        out.append(lines[i])
        m = MARKER.match(lines[i])
        if not m or m.group(1) != kind or (only and only not in m.group(2)):
            i += 1
            continue
        if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
            problems.append(f"{path}:{i + 1}: output marker without a fenced block after it")
            i += 1
            continue
        end = i + 2
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        quoted = "\n".join(lines[i + 2:end])
        fresh = run(m.group(2), build, shape_only=(kind == "timing" and not write))
        if (kind == "timing" and write) or masked(quoted, kind) != masked(fresh, kind):
            changed = True
            if not write:
                diff = difflib.unified_diff(quoted.split("\n"), fresh.split("\n"),
                                            f"{path} (quoted)", "build", lineterm="")
                problems.append(f"{path}:{i + 1}: `{m.group(2)}` prints something else:\n"
                                + "\n".join(diff))
        out.append(lines[i + 1])
        out.extend((fresh if write else quoted).split("\n"))
        out.append(lines[end] if end < len(lines) else "```")
        i = end + 1
    if write and changed:
        Path(path).write_text("\n".join(out))
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(ROOT / "build"))
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--write", action="store_true")
    ap.add_argument("--kind", choices=["output", "timing"], default="output")
    ap.add_argument("--only", metavar="TEXT",
                    help="only the blocks whose command contains TEXT (e.g. adjoint_bench)")
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()
    problems = []
    for f in a.files:
        problems += process(f, a.build, a.write, a.kind, a.only)
    for p in problems:
        print(p)
    if a.check and problems:
        return 1
    what = "outputs" if a.kind == "output" else "timings"
    print(f"{'wrote' if a.write else 'checked'} the quoted {what} of {len(a.files)} file(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
