#!/usr/bin/env python3
"""Runs every shipped case with one tmdfe binary, or compares two such runs.

  scripts/compare_results.py run BIN OUTDIR        # tmdfe run each cases/**/*.yaml -> OUTDIR/<case>/
  scripts/compare_results.py compare DIR_A DIR_B   # results.json of each case: text equal,
                                                   # numbers within --rtol (default 1e-10);
                                                   # the printed summary (stdout) equal

Used for the layout change (issue 12): a restructuring must leave every shipped case's
results.json unchanged. Timing fields (wall-clock seconds, speed-ups) differ run to run and are
skipped (in the printed summary too, with the results folder's path); everything else must
match. Exit 0 when all match, 1 otherwise.
"""
import argparse
import json
import math
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Keys whose values are wall-clock measurements, not results.
TIMING_KEYS = {"seconds", "reduction_seconds", "full_seconds", "reduced_seconds", "speedup",
               "setup_seconds", "solve_seconds", "evaluation_seconds", "wall_seconds"}


def is_timing(key):
    return key in TIMING_KEYS or "seconds" in key


def normalised_stdout(path, outdir):
    """The printed summary without what differs run to run: wall times, speed-ups, the folder."""
    text = path.read_text().replace(str(outdir) + "/", "DIR/")
    text = re.sub(r"\d[\d.]*(e[+-]?\d+)? s\b", "# s", text)
    return re.sub(r"\(x[\d.]+\)", "(x#)", text).splitlines()


def shipped_cases():
    """Every case file under cases/ (files without `analyses:` are snippets other cases include)."""
    return sorted(p for p in (ROOT / "cases").rglob("*.yaml")
                  if re.search(r"^analyses:", p.read_text(), re.M))


def run(binary, outdir):
    outdir = pathlib.Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    status = 0
    for case in shipped_cases():
        name = str(case.relative_to(ROOT / "cases")).replace("/", "__")[:-5]
        dest = outdir / name
        # the case path relative to the checkout (results.json records it as given)
        r = subprocess.run([str(pathlib.Path(binary).resolve()), "run",
                            str(case.relative_to(ROOT)), "-o", str(dest.resolve()), "-q"],
                           capture_output=True, text=True, cwd=ROOT)
        (outdir / (name + ".stdout")).write_text(r.stdout)
        print(f"{name}: exit {r.returncode}")
        if r.returncode != 0:
            print(r.stderr, file=sys.stderr)
            status = 1
    return status


def compare_values(a, b, path, rtol, diffs):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if is_timing(k):
                continue
            if k not in a or k not in b:
                diffs.append(f"{path}.{k}: only in {'B' if k not in a else 'A'}")
                continue
            compare_values(a[k], b[k], f"{path}.{k}", rtol, diffs)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{path}: length {len(a)} vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            compare_values(x, y, f"{path}[{i}]", rtol, diffs)
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        if a != b:
            diffs.append(f"{path}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if math.isnan(a) and math.isnan(b):
            return
        scale = max(abs(a), abs(b))
        if abs(a - b) > rtol * scale and abs(a - b) > 1e-300:
            diffs.append(f"{path}: {a!r} vs {b!r} (rel {abs(a - b) / scale:.3g})")
    elif a != b:
        diffs.append(f"{path}: {a!r} vs {b!r}")


def compare(dir_a, dir_b, rtol):
    dir_a, dir_b = pathlib.Path(dir_a), pathlib.Path(dir_b)
    status = 0
    names = sorted({p.parent.name for p in dir_a.glob("*/results.json")} |
                   {p.parent.name for p in dir_b.glob("*/results.json")})
    for name in names:
        fa, fb = dir_a / name / "results.json", dir_b / name / "results.json"
        if not fa.exists() or not fb.exists():
            print(f"{name}: results.json missing in {'A' if not fa.exists() else 'B'}")
            status = 1
            continue
        diffs = []
        compare_values(json.loads(fa.read_text()), json.loads(fb.read_text()), name, rtol, diffs)
        files_a = sorted(p.name for p in (dir_a / name).iterdir())
        files_b = sorted(p.name for p in (dir_b / name).iterdir())
        if files_a != files_b:
            diffs.append(f"{name}: files {files_a} vs {files_b}")
        out_a, out_b = dir_a / (name + ".stdout"), dir_b / (name + ".stdout")
        if out_a.exists() and out_b.exists():
            la, lb = normalised_stdout(out_a, dir_a / name), normalised_stdout(out_b, dir_b / name)
            for i, (x, y) in enumerate(zip(la, lb)):
                if x != y:
                    diffs.append(f"stdout line {i + 1}: {x!r} vs {y!r}")
            if len(la) != len(lb):
                diffs.append(f"stdout: {len(la)} vs {len(lb)} lines")
        print(f"{name}: {'same' if not diffs else f'{len(diffs)} differences'}")
        for d in diffs[:20]:
            print("  " + d)
        status |= bool(diffs)
    if not names:
        print("no results to compare")
        status = 1
    return status


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("binary")
    r.add_argument("outdir")
    c = sub.add_parser("compare")
    c.add_argument("dir_a")
    c.add_argument("dir_b")
    c.add_argument("--rtol", type=float, default=1e-10)
    a = p.parse_args()
    sys.exit(run(a.binary, a.outdir) if a.cmd == "run" else compare(a.dir_a, a.dir_b, a.rtol))


if __name__ == "__main__":
    main()
