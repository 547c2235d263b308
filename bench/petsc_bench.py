#!/usr/bin/python3
"""PETSc backend benchmark: the NAFEMS FV16 plate (n x n MITC4, 20 modes and the Sturm check)
solved by tmdfe's serial backend and by `--backend petsc` on 1 and 2 MPI ranks, in one run.

    bench/petsc_bench.py N [--tmdfe build/app/tmdfe] [--work build/petsc_bench] [--modes 20]
                           [--ranks 1,2]

Prints per run: DOF, wall time of the whole command, the driver's own peak RSS (its VmHWM,
sampled every 20 ms from /proc), the peak RSS of the process tree (what /usr/bin/time -f %M
reports: the kernel folds reaped children into it, so with the backend it is max(driver,
mpirun, ranks), not the driver), every rank's peak memory and factor entries (tmdfe's
"rank k: ..." lines), rank 0's partition / assembly / solve times, ratios to the serial run
and the largest relative frequency difference to it (modes.csv's eigenvalue column, 10
significant digits); exit 1 above 1e-8. (Before the backend took the Rayleigh quotient as each
eigenvalue, its sigma + 1/theta carried a shift-dependent absolute error, 2e-8 of lambda_1 at
128 x 128: this check found it.) Then a paper extrapolation to N ranks of 24 GiB from the
measured factor entries and peaks, with its assumptions printed. Each size's figures are kept
in WORK/nN/summary.json; the extrapolation prints the fill constant of every size found there
and fits a power law through the two largest.
`make petsc-bench N=128` runs it; above ~3 GiB (n >= 256) run it under
`flock /tmp/tmdfe-bigmem.lock` on a shared machine. The case is bench/peer_bench.py's.
"""
import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys
import threading
import time

sys.dont_write_bytecode = True  # no bench/__pycache__ in the source tree
from peer_bench import write_case  # noqa: E402

FREQ_TOL = 1e-8       # largest relative frequency difference to the serial run accepted
RANK_BYTES = 24 * 2**30  # the memory of one rank's node in the extrapolation
PAPER_RANKS = (2, 8, 32, 128)
UNITS = {"B": 1, "kB": 1e3, "MB": 1e6, "GB": 1e9, "TB": 1e12, "PB": 1e15}

BACKEND_RE = re.compile(
    r"backend solve (\d+): (.*?); partition (\S+) s, assembly (\S+) s, solve (\S+) s "
    r"\(rank 0, wall\); (\d+) node-graph edges cut")
RANK_RE = re.compile(
    r"rank (\d+): (\d+) rows, (\d+) nonzeros of K, (\d+) elements, factor (\S+) entries, "
    r"peak memory (\S+) (\S+)")


def vm_hwm(pid):
    """The process's own peak RSS (bytes) from /proc/PID/status, None once it has exited."""
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def run(cmd, log):
    """Runs cmd with stdout and stderr to log; returns (stdout text, wall s, CPU s of the
    tree, tree peak RSS, the process's own peak RSS)."""
    hwm = [0]
    with open(log, "w") as out:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT)

        def sample():
            while True:
                v = vm_hwm(p.pid)
                if v is None:
                    return
                hwm[0] = max(hwm[0], v)
                time.sleep(0.02)

        th = threading.Thread(target=sample, daemon=True)
        th.start()
        _, status, ru = os.wait4(p.pid, 0)  # the rusage of the tree (children reaped)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        th.join()
    with open(log) as f:
        text = f.read()
    if p.returncode != 0:
        sys.exit("petsc_bench: %s failed (exit %d):\n%s" % (" ".join(cmd), p.returncode,
                                                             text[-4000:]))
    return text, wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss * 1024, hwm[0]


def eigenvalues(out_dir):
    """The eigenvalue column of out_dir/modes.csv."""
    with open(os.path.join(out_dir, "modes.csv")) as f:
        rows = [line.strip().split(",") for line in f if line.strip()]
    col = [c.strip() for c in rows[0]].index("eigenvalue")
    return [float(r[col]) for r in rows[1:]]


def parse_backend(text):
    """The figures of tmdfe's "backend solve" and "rank k" lines (the last solve's)."""
    solves = BACKEND_RE.findall(text)
    if not solves:
        sys.exit("petsc_bench: no 'backend solve' line in tmdfe's output")
    s = solves[-1]
    tail = text[text.rfind("backend solve %s:" % s[0]):]
    ranks = []
    for m in RANK_RE.finditer(tail):
        ranks.append({"rows": int(m.group(2)), "nonzeros": int(m.group(3)),
                      "factor_entries": float(m.group(5)),
                      "peak": float(m.group(6)) * UNITS[m.group(7)]})
    return {"backend": s[1], "partition": float(s[2]), "assembly": float(s[3]),
            "solve": float(s[4]), "edge_cut": int(s[5]), "per_rank": ranks}


def dofs_of(out_dir):
    with open(os.path.join(out_dir, "results.json")) as f:
        return json.load(f)["model"]["free_dofs"]


def bench_one(exe, case, work, ranks):
    """One tmdfe run: serial when ranks is 0, else --backend petsc --ranks ranks."""
    name = "serial" if ranks == 0 else "petsc-%d" % ranks
    out_dir = os.path.join(work, name)
    cmd = [exe, "run", case, "-o", out_dir]
    if ranks:
        cmd += ["--backend", "petsc", "--ranks", str(ranks)]
    text, wall, cpu, tree, driver = run(cmd, os.path.join(work, name + ".log"))
    r = {"name": name, "ranks": ranks, "wall": wall, "cpu": cpu, "tree_rss": tree,
         "driver_rss": driver, "dofs": dofs_of(out_dir), "lambda": eigenvalues(out_dir)}
    if ranks:
        r.update(parse_backend(text))
    print("%s: %.1f s" % (name, wall), flush=True)
    return r


def gb(b):
    return "%.2f" % (b / 1e9)


def report(n, rows):
    base = rows[0]
    print("\nNAFEMS FV16 plate %d x %d MITC4, %d DOF, %d modes + the Sturm check; %s"
          % (n, n, base["dofs"], len(base["lambda"]), rows[-1].get("backend", "")))
    print("%-9s %8s %7s %7s %8s %8s %8s %7s %7s %7s %6s %6s %9s %9s" % (
        "run", "wall s", "CPU s", "wall/x", "driver", "tree", "ranks", "total", "part s",
        "asm s", "solve", "mem/x", "max df/f", "max dlam"))
    print("%-9s %8s %7s %7s %8s %8s %8s %7s %7s %7s %6s %6s %9s %9s" % (
        "", "", "", "", "GB", "GB", "max GB", "GB", "rank 0", "rank 0", "s", "", "", "rad2/s2"))
    worst, bad = 0.0, []
    for r in rows:
        peaks = [k["peak"] for k in r.get("per_rank", [])]
        r["total"] = r["driver_rss"] + sum(peaks)
        if len(r["lambda"]) != len(base["lambda"]):
            sys.exit("petsc_bench: %s found %d modes, serial %d" % (
                r["name"], len(r["lambda"]), len(base["lambda"])))
        pairs = list(zip(r["lambda"], base["lambda"]))
        df = max(abs(math.sqrt(a / b) - 1) for a, b in pairs)
        dl = max(abs(a - b) for a, b in pairs)
        worst = max(worst, df)
        bad += ["%s mode %d: df/f %.3g, dlambda %.3g" % (r["name"], i + 1,
                                                        math.sqrt(a / b) - 1, a - b)
                for i, (a, b) in enumerate(pairs)
                if abs(math.sqrt(a / b) - 1) > FREQ_TOL]
        print("%-9s %8.1f %7.1f %7.2f %8s %8s %8s %7s %7s %7s %6s %6.2f %9.2g %9.2g" % (
            r["name"], r["wall"], r["cpu"], r["wall"] / base["wall"], gb(r["driver_rss"]),
            gb(r["tree_rss"]), gb(max(peaks)) if peaks else "-", gb(r["total"]),
            "%.2f" % r["partition"] if peaks else "-", "%.2f" % r["assembly"] if peaks else "-",
            "%.1f" % r["solve"] if peaks else "-", r["total"] / base["total"], df, dl))
    for r in rows[1:]:
        for k, f in enumerate(r["per_rank"]):
            print("  %s rank %d: %d rows, %d nonzeros of K, factor %.3g entries (%.2f GB at "
                  "8 B), peak %.2f GB" % (r["name"], k, f["rows"], f["nonzeros"],
                                          f["factor_entries"], 8e-9 * f["factor_entries"],
                                          f["peak"] / 1e9))
        print("  %s: %d node-graph edges cut" % (r["name"], r["edge_cut"]))
    print("driver: the tmdfe process's own peak RSS (VmHWM); tree: peak RSS of the tree "
          "(/usr/bin/time %M: max of driver, mpirun and ranks); ranks: the largest rank's "
          "peak (tmdfe's rank lines, 2-3 digits); total = driver + every rank; wall/x, mem/x: "
          "over serial (total memory); max df/f: max |f/f_serial - 1| over the modes; max dlam: "
          "max |lambda - lambda_serial|")
    return worst, bad


def fill_constant(dofs, entries):
    """c of the fill law entries = c * n * log2(n) (2D nested dissection)."""
    return entries / (dofs * math.log2(dofs))


def solve_n(per_rank_bytes, limit):
    """The largest n with per_rank_bytes(n) <= limit (bisection on a log scale)."""
    lo, hi = 1e3, 1e13
    if per_rank_bytes(lo) > limit:
        return 0
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if per_rank_bytes(mid) <= limit else (lo, mid)
    return lo


def measured_sizes(work):
    """(DOF, 1-rank factor entries, 1-rank peak) of every size's summary.json in work."""
    sizes = []
    for path in glob.glob(os.path.join(work, "n*", "summary.json")):
        with open(path) as f:
            s = json.load(f)
        o = next((r for r in s["rows"] if r["ranks"] == 1), None)
        if o:
            sizes.append((o["dofs"], sum(k["factor_entries"] for k in o["per_rank"]),
                          o["per_rank"][0]["peak"]))
    return sorted(sizes)


def fill_laws(work, n, e1):
    """The factor entries E(n): c n log2 n from this size, and a power law n^alpha through the
    two largest sizes measured (None with one size)."""
    sizes = measured_sizes(work)
    print("factor entries of 1 rank at each size in %s (c of E = c * n * log2(n)):" % work)
    for d, e, p in sizes:
        print("  n = %9d DOF: E = %.3g, c = %.3f, 1-rank peak / (8 B * E) = %.2f" % (
            d, e, fill_constant(d, e), p / (8 * e)))
    c = fill_constant(n, e1)
    laws = {"nlogn": lambda m: c * m * math.log2(m)}
    if len(sizes) >= 2 and sizes[-1][0] > sizes[-2][0]:
        (d1, f1, _), (d2, f2, _) = sizes[-2], sizes[-1]
        alpha = math.log(f2 / f1) / math.log(d2 / d1)
        laws["power"] = lambda m: f2 * (m / d2) ** alpha
        print("fill laws: (n log n) E = %.3f * n * log2(n) from this run (n = %d); (power) "
              "E = %.3g * (n/%d)^%.3f through the two largest sizes (n log2 n's own local "
              "exponent there: %.3f)" % (c, n, f2, d2, alpha, 1 + 1 / math.log(d2)))
    else:
        print("fill law: E = %.3f * n * log2(n) from this run (n = %d); run a second size "
              "for the power law" % (c, n))
    return laws


def extrapolate(work, rows):
    """The paper extrapolation to N ranks of 24 GiB (see the assumptions printed)."""
    one = next((r for r in rows if r["ranks"] == 1), None)
    two = next((r for r in rows if r["ranks"] == 2), None)
    if one is None or two is None:
        return
    print("\nPaper extrapolation: DOF that N ranks of 24 GiB would hold (FV16-like 2D shell)")
    n = one["dofs"]
    e1 = sum(k["factor_entries"] for k in one["per_rank"])
    laws = fill_laws(work, n, e1)
    over = max(f["peak"] / (8 * f["factor_entries"]) for x in (one, two)
               for f in x["per_rank"])
    # (b): a part every rank holds whatever N (the whole model, its constraints, rank 0's
    # gathered modes), a = 2 P(2) - P(1) per DOF, and a part that splits, b = P(1) - a.
    p1, p2 = one["per_rank"][0]["peak"], max(f["peak"] for f in two["per_rank"])
    repl = max(0.0, 2 * p2 - p1) / n
    split = (p1 - repl * n) / e1  # bytes per factor entry of the part that splits
    drv = max(one["driver_rss"], two["driver_rss"]) / n
    print("(a) the brief's law: per rank 8 B * E(n)/N * overhead, overhead = peak / (8 B * "
          "entries) = %.2f (the largest of this size's ranks), no replicated part" % over)
    print("(b) rank peak = a*n + b*E(n)/N, fitted from this size's 1- and 2-rank peaks: "
          "a = %.0f B/DOF held by every rank, b = %.1f B per factor entry for the part that "
          "splits" % (repl, split))
    print("driver: the serial model and System stay on the driver, %.0f B/DOF measured: on "
          "its own 24 GiB node it caps n at %.3g DOF whatever N" % (drv, RANK_BYTES / drv))
    cols = [("(a) n log n", lambda m, N: 8 * laws["nlogn"](m) / N * over),
            ("(b) n log n", lambda m, N: repl * m + split * laws["nlogn"](m) / N)]
    if "power" in laws:
        cols.append(("(b) power", lambda m, N: repl * m + split * laws["power"](m) / N))
    print("%6s" % "ranks" + "".join("%14s" % name for name, _ in cols))
    for N in PAPER_RANKS:
        print("%6d" % N + "".join("%14.3g" % solve_n(lambda m: f(m, N), RANK_BYTES)
                                  for _, f in cols))
    print("assumptions: the factor split evenly over the ranks (the measured 2-rank split is "
          "above), this size's overhead, a and b, the same 20-mode job, in-core MUMPS without "
          "a ScaLAPACK root, 24 GiB = 25.8 GB per rank; a 3D solid fills as n^(4/3), not "
          "n log n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", type=int, help="plate divisions per side (n x n MITC4)")
    ap.add_argument("--tmdfe", default="build/app/tmdfe")
    ap.add_argument("--work", default="build/petsc_bench")
    ap.add_argument("--modes", type=int, default=20)
    ap.add_argument("--ranks", default="1,2", help="comma-separated rank counts")
    a = ap.parse_args()
    root = os.path.abspath(a.work)
    work = os.path.join(root, "n%d" % a.n)
    case, _ = write_case(work, a.n, a.modes)
    exe = os.path.abspath(a.tmdfe)
    rows = [bench_one(exe, case, work, 0)]
    for k in (int(x) for x in a.ranks.split(",")):
        rows.append(bench_one(exe, case, work, k))
    worst, bad = report(a.n, rows)
    with open(os.path.join(work, "summary.json"), "w") as f:
        json.dump({"n": a.n, "rows": rows}, f, indent=1)
    extrapolate(root, rows)
    if bad:
        sys.exit("petsc_bench: frequencies differ from the serial run by more than %g "
                 "relative:\n  %s" % (FREQ_TOL, "\n  ".join(bad)))
    print("\nfrequencies agree with the serial run: max |f/f_serial - 1| %.2g (limit %g)"
          % (worst, FREQ_TOL))

if __name__ == "__main__":
    main()
