#!/usr/bin/env python3
"""report.html in a real browser: runs `tmdfe run CASE`, opens the report in headless Chromium,
fails on any console message, checks through the DOM that every plot has the curves and points
results.json says it must, that each plot is a standalone well-formed SVG file under plots/, that
the page refers to no other file or address, that a second run writes byte-identical report
files, and keeps a screenshot (BUILD/tests/study/report_<case>.png).

Exit 77 (ctest SKIP_RETURN_CODE) only when no chromium is installed; every other problem fails.
Standard library only (run by /usr/bin/python3 or any python3).

usage: report_browser_test.py TMDFE CASE WORKDIR
"""
import filecmp
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SKIP = 77


class Dom(html.parser.HTMLParser):
    """The plots of the rendered DOM: per svg.plot its curves (name, kind, declared points,
    counted points) and every src/href of the page."""

    def __init__(self):
        super().__init__()
        self.plots = {}  # id -> {"curves": declared, "list": [...]}
        self.refs = []
        self._plot = None
        self._curve = None
        self._depth = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for k in ("src", "href"):
            if k in a:
                self.refs.append(a[k])
        cls = a.get("class", "")
        if tag == "svg" and "plot" in cls.split():
            self._plot = {"curves": int(a["data-curves"]), "list": []}
            self.plots[a["id"]] = self._plot
        elif tag == "g" and cls == "curve" and self._plot is not None:
            self._curve = {"name": a["data-name"], "kind": a["data-kind"],
                           "declared": int(a["data-points"]), "counted": 0}
            self._plot["list"].append(self._curve)
            self._depth = 0
        elif self._curve is not None:
            kind = self._curve["kind"]
            if tag == "g":
                self._depth += 1  # the marks of a line with markers: not counted twice
            elif kind == "line" and tag == "path":
                self._curve["counted"] += len(re.findall(r"[ML]", a.get("d", "")))
            elif kind == "markers" and tag == "circle":
                self._curve["counted"] += 1
            elif kind == "bars" and tag == "rect" and "bar" in a.get("class", ""):
                self._curve["counted"] += 1

    def handle_endtag(self, tag):
        if tag == "g" and self._curve is not None:
            if self._depth == 0:
                self._curve = None
            else:
                self._depth -= 1
        elif tag == "svg":
            self._plot = None


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def expected_plots(res):
    """plot id -> (curve count, points per curve: a number or {name prefix: number}) from
    results.json."""
    exp = {}
    for a in res["analyses"]:
        name, kind, e = a["name"], a["type"], res[a["name"]]
        if kind == "modal":
            exp[name + "_effective_mass"] = (6, e["n_modes"])
        elif kind == "harmonic":
            n = len(e["frequencies_hz"])
            exp[name + "_magnitude"] = (len(e["outputs"]), n)
            exp[name + "_phase"] = (len(e["outputs"]), n)
        elif kind == "optimise":  # before and after per output
            exp[name + "_design_grid"] = (2 * len(e["outputs"]), len(e["frequencies_hz"]))
        elif kind == "sensitivity":  # a bar per mode for each parameter
            exp[name + "_normalised"] = (len(e["parameters"]), len(e["modes"]))
        elif kind == "campbell":  # the modes, the order lines, the critical speeds
            exp[name + "_campbell"] = (len(e["curves"]) + len(e["excitation_orders"]) + 1,
                                       {"mode ": len(e["speeds_hz"]),
                                        "critical": len(e["critical_speeds"])})
        elif kind == "evaluate":  # before and after per channel, in a plot per point
            exp[name + "_spectra_*"] = (2 * len(e["channels"]), None)
        elif kind == "identify":  # one spectrum per identified component, a point per line
            exp[name + "_loads"] = (len(e["components"]), e["lines"])
    return {"plot-" + re.sub(r"[^A-Za-z0-9_*-]", "_", k): v for k, v in exp.items()}


def chromium():
    for exe in ("chromium", "chromium-browser", "google-chrome"):
        p = shutil.which(exe)
        if p:
            return p
    return None


def browse(browser, url, *extra):
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--enable-logging=stderr", "--v=0", *extra, url]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        fail(" ".join(cmd) + f" exited {p.returncode}:\n{p.stderr[-3000:]}")
    console = [l for l in p.stderr.splitlines() if ":CONSOLE" in l or "Uncaught" in l]
    if console:
        fail("console messages while loading the report:\n" + "\n".join(console))
    return p.stdout


def run_case(tmdfe, case, out):
    p = subprocess.run([tmdfe, "run", case, "-o", out], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        fail(f"tmdfe run {case} exited {p.returncode}:\n{p.stderr}")


def check_plots(dom, res, folder):
    exp = expected_plots(res)
    for pid, (n_curves, n_points) in exp.items():
        if pid.endswith("*"):  # a family of plots: their curves together
            family = [p for k, p in dom.plots.items() if k.startswith(pid[:-1])]
            if not family or sum(len(p["list"]) for p in family) != n_curves:
                fail(f"{pid}: {len(family)} plots with {sum(len(p['list']) for p in family)} "
                     f"curves, expected {n_curves} curves")
            continue
        if pid not in dom.plots:
            fail(f"plot {pid} missing from the report (plots: {sorted(dom.plots)})")
        got = dom.plots[pid]["list"]
        if len(got) != n_curves:
            fail(f"{pid}: {len(got)} curves, expected {n_curves}")
        for c in got:
            # points per curve: one number, or by the start of the curve's name
            want = n_points if isinstance(n_points, int) else next(
                (v for k, v in n_points.items() if c["name"].startswith(k)), None)
            if want is not None and c["declared"] != want:
                fail(f"{pid} curve {c['name']}: data-points {c['declared']}, expected {want}")
    for pid, p in dom.plots.items():
        if p["curves"] != len(p["list"]):
            fail(f"{pid}: data-curves {p['curves']} but {len(p['list'])} curves in the DOM")
        for c in p["list"]:
            if c["counted"] != c["declared"]:
                fail(f"{pid} curve {c['name']}: {c['counted']} points drawn, {c['declared']} declared")
        svg = os.path.join(folder, "plots", pid[len("plot-"):] + ".svg")
        if not os.path.isfile(svg):
            fail(f"{svg} missing")
        root = ET.parse(svg).getroot()  # a standalone, well-formed SVG file
        if root.tag != "{http://www.w3.org/2000/svg}svg":
            fail(f"{svg}: root element {root.tag}")
    return len(dom.plots), sum(len(p["list"]) for p in dom.plots.values())


def check_refs(dom, folder):
    for r in dom.refs:
        if r.startswith("#"):
            continue
        if re.match(r"^[a-z]+:", r) or not os.path.isfile(os.path.join(folder, r)):
            fail(f"the report refers to {r}: neither a part of the page nor a file of the folder")


def main():
    if len(sys.argv) != 4:
        fail(__doc__)
    tmdfe, case, work = sys.argv[1:]
    browser = chromium()
    if browser is None:
        print("SKIP: no chromium installed (scripts/install-deps.sh installs Debian's)")
        return SKIP
    stem = os.path.splitext(os.path.basename(case))[0]
    first, second = os.path.join(work, stem + "_a"), os.path.join(work, stem + "_b")
    for d in (first, second):
        shutil.rmtree(d, ignore_errors=True)
        run_case(tmdfe, case, d)
    report = os.path.join(first, "report.html")
    with open(os.path.join(first, "results.json")) as f:
        res = json.load(f)
    # byte-identical run to run: the page and every plot file
    cmp = filecmp.dircmp(os.path.join(first, "plots"), os.path.join(second, "plots"))
    if cmp.left_only or cmp.right_only or cmp.diff_files or cmp.funny_files:
        fail(f"plots differ between two runs: {cmp.diff_files + cmp.left_only + cmp.right_only}")
    if not filecmp.cmp(report, os.path.join(second, "report.html"), shallow=False):
        fail("report.html differs between two runs")
    dom = Dom()
    dom.feed(browse(browser, "file://" + os.path.abspath(report), "--dump-dom"))
    n_plots, n_curves = check_plots(dom, res, first)
    check_refs(dom, first)
    shot = os.path.join(work, f"report_{stem}.png")
    if os.path.exists(shot):
        os.remove(shot)
    browse(browser, "file://" + os.path.abspath(report), "--window-size=1280,6000",
           "--screenshot=" + shot)
    if not os.path.isfile(shot) or os.path.getsize(shot) < 20000:
        fail(f"no screenshot (or an empty one) at {shot}")
    print(f"OK: {n_plots} plots, {n_curves} curves as results.json expects; no console message; "
          f"screenshot {shot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
