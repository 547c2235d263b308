#!/usr/bin/python3
"""Peer benchmark: the NAFEMS FV16 cantilevered plate (n x n MITC4, 20 modes) solved by
tmdfe, by CalculiX (the same mesh as S4 shells, `tmdfe export --format calculix`) and by scipy
(`eigsh` on tmdfe's own K and M, `tmdfe export --format matrix-market`), in one run.

    bench/peer_bench.py N [--tmdfe build/app/tmdfe] [--work build/peer_bench] [--modes 20]

Prints per program: equations (DOF), wall time, CPU time and peak RSS (/usr/bin/time -v), the first six
frequencies against the FV16 targets, and the time and memory ratios to tmdfe. CalculiX and
scipy are skipped (and say so) when `ccx` or python3-scipy is missing: install them with
scripts/install-bench-deps.sh. `make peer-bench N=128` does both. Runs above ~3 GiB (n >= 256
for CalculiX) must run under `flock /tmp/tmdfe-bigmem.lock` on a shared machine.
FV16: 10 m x 10 m, t = 0.05 m, E = 200 GPa, nu = 0.3, rho = 8000 kg/m^3, one edge clamped.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no bench/__pycache__ in the source tree
from ccx_dat import dat_frequencies  # noqa: E402

FV16_HZ = [0.421, 1.029, 2.582, 3.306, 3.753, 6.555]  # NAFEMS FV16 targets (benchmarks.md)

CASE = """# NAFEMS FV16 cantilevered thin square plate, {n} x {n} MITC4 (bench/peer_bench.py).
title: NAFEMS FV16 plate {n} x {n} MITC4
materials:
  steel: {{E: 200e9, nu: 0.3, rho: 8000}}
shell_sections:
  plate: {{thickness: 0.05, material: steel}}
platforms:
  plate:
    length: 10
    width: 10
    shell: plate
    divisions: [{n}, {n}]
    root: edge
analyses:
  - {{type: modal, modes: {modes}}}
"""

SCIPY = r"""
import sys, time
import numpy as np, scipy, scipy.io, scipy.sparse.linalg as sla
d, modes = sys.argv[1], int(sys.argv[2])
t0 = time.perf_counter()
K = scipy.io.mmread(d + "/K.mtx").tocsc()
M = scipy.io.mmread(d + "/M.mtx").tocsc()
t1 = time.perf_counter()
# Shift-invert about 0 (K is positive definite: the plate is clamped); SuperLU factorises K.
w = sla.eigsh(K, k=modes, M=M, sigma=0.0, which="LM", return_eigenvectors=False)
t2 = time.perf_counter()
f = np.sqrt(np.sort(w)) / (2 * np.pi)
print("read_seconds", t1 - t0)
print("eigsh_seconds", t2 - t1)
print("dofs", K.shape[0])
print("scipy", scipy.__version__)
print("frequencies", " ".join("%.10g" % x for x in f))
"""


def write_case(work, n, modes):
    """Writes the FV16 n x n case into work (made if missing); returns (case path, stem).
    Shared with bench/petsc_bench.py."""
    os.makedirs(work, exist_ok=True)
    stem = "fv16_n%d" % n
    case = os.path.join(work, stem + ".yaml")
    with open(case, "w") as f:
        f.write(CASE.format(n=n, modes=modes))
    return case, stem


def timed(cmd, cwd=None, env=None):
    """Runs cmd under /usr/bin/time -v; returns (stdout, wall s, peak RSS bytes, CPU s)."""
    full = ["/usr/bin/time", "-v"] + cmd
    p = subprocess.run(full, cwd=cwd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("peer_bench: %s failed (exit %d):\n%s%s" % (cmd[0], p.returncode, p.stdout[-2000:], p.stderr[-3000:]))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", p.stderr).group(1)
    secs = 0.0
    for part in wall.split(":"):
        secs = secs * 60 + float(part)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1)) * 1024
    cpu = sum(float(re.search(r"%s time \(seconds\): (\S+)" % k, p.stderr).group(1))
              for k in ("User", "System"))
    return p.stdout, secs, rss, cpu


def run_tmdfe(exe, case, work):
    out, wall, rss, cpu = timed([exe, "run", case, "-o", os.path.join(work, "tmdfe"), "-q"])
    with open(os.path.join(work, "tmdfe", "results.json")) as f:
        r = json.load(f)
    freqs = [m["frequency_hz"] for m in r["modal"]["modes"]]
    return {"name": "tmdfe", "dofs": r["model"]["free_dofs"], "wall": wall, "cpu": cpu,
            "rss": rss, "f": freqs}


def run_ccx(exe, case, work, stem):
    d = os.path.join(work, "ccx")
    subprocess.run([exe, "export", case, "--format", "calculix", "-o", d, "-q"], check=True)
    env = dict(os.environ, OMP_NUM_THREADS="2", CCX_NPROC_EQUATION_SOLVER="2")
    out, wall, rss, cpu = timed(["ccx", "-i", stem], cwd=d, env=env)
    m = re.search(r"number of equations\s*\n\s*(\d+)", out)
    return {"name": "CalculiX", "dofs": int(m.group(1)) if m else 0, "wall": wall, "cpu": cpu,
            "rss": rss,
            "f": dat_frequencies(os.path.join(d, stem + ".dat"))}


def run_scipy(exe, case, work, modes):
    d = os.path.join(work, "mm")
    subprocess.run([exe, "export", case, "--format", "matrix-market", "-o", d, "-q"], check=True)
    out, wall, rss, cpu = timed(["/usr/bin/python3", "-c", SCIPY, d, str(modes)])
    vals = dict(line.split(" ", 1) for line in out.strip().splitlines())
    return {"name": "scipy eigsh", "dofs": int(vals["dofs"]), "wall": wall, "cpu": cpu, "rss": rss,
            "f": [float(x) for x in vals["frequencies"].split()],
            "note": "read %.1f s + eigsh %.1f s (scipy %s, SuperLU)" % (
                float(vals["read_seconds"]), float(vals["eigsh_seconds"]), vals["scipy"])}


def have_scipy():
    return subprocess.run(["/usr/bin/python3", "-c", "import scipy"],
                          capture_output=True).returncode == 0


def report(n, rows):
    base = rows[0]
    print("\nNAFEMS FV16 plate, %d x %d MITC4, first six frequencies (Hz); FV16 targets %s"
          % (n, n, " ".join("%.3f" % f for f in FV16_HZ)))
    print("%-12s %9s %9s %9s %10s %7s %7s %7s  %s" % (
        "program", "DOF", "wall s", "CPU s", "peak RSS", "wall/x", "CPU/x", "RSS/x",
        "f1..f6 (error vs FV16 %)"))
    for r in rows:
        fs = " ".join("%.4f(%+.2f)" % (f, 100 * (f / t - 1)) for f, t in zip(r["f"][:6], FV16_HZ))
        print("%-12s %9d %9.1f %9.1f %7.2f GB %7.2f %7.2f %7.2f  %s" % (
            r["name"], r["dofs"], r["wall"], r["cpu"], r["rss"] / 1e9, r["wall"] / base["wall"],
            r["cpu"] / base["cpu"], r["rss"] / base["rss"], fs))
        if r is not base:
            diff = max(abs(a / b - 1) for a, b in zip(r["f"][:6], base["f"][:6]))
            print("%-12s max |f/f_tmdfe - 1| over f1..f6: %.3g %%%s" % (
                "", 100 * diff, "; " + r["note"] if "note" in r else ""))
    print("wall/x, CPU/x, RSS/x: the program's wall time, CPU time (user + system) and peak RSS "
          "over tmdfe's (> 1: tmdfe is faster / smaller); on a loaded machine CPU/x is the "
          "steadier ratio")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", type=int, help="plate divisions per side (n x n MITC4)")
    ap.add_argument("--tmdfe", default="build/app/tmdfe")
    ap.add_argument("--work", default="build/peer_bench")
    ap.add_argument("--modes", type=int, default=20)
    a = ap.parse_args()
    work = os.path.abspath(os.path.join(a.work, "n%d" % a.n))
    case, stem = write_case(work, a.n, a.modes)
    exe = os.path.abspath(a.tmdfe)
    rows = [run_tmdfe(exe, case, work)]
    print("tmdfe: %d DOF, %.1f s" % (rows[0]["dofs"], rows[0]["wall"]), flush=True)
    if shutil.which("ccx"):
        rows.append(run_ccx(exe, case, work, stem))
        print("CalculiX: %d equations, %.1f s" % (rows[-1]["dofs"], rows[-1]["wall"]), flush=True)
    else:
        print("CalculiX: skipped (no ccx; scripts/install-bench-deps.sh installs calculix-ccx)")
    if have_scipy():
        rows.append(run_scipy(exe, case, work, a.modes))
        print("scipy: %.1f s" % rows[-1]["wall"], flush=True)
    else:
        print("scipy: skipped (no scipy for /usr/bin/python3; install python3-scipy)")
    report(a.n, rows)


if __name__ == "__main__":
    main()
