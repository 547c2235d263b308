#!/usr/bin/python3
"""The ParaView files of shipped cases read back with a real reader (Debian python3-meshio):
every .vtu and each .pvd's datasets open, and the point data read back equals what tmdfe
computed: binary and zlib exactly equal to each other and to the ascii file (12 digits);
static displacements equal to NAME_displacements.csv; each series file's arrays equal to the
combined file's; the .pvd timesteps are the mode numbers / the ODS frequencies; the mode
frequencies in the array names are those of results.json.

usage: vtu_meshio_test.py TMDFE_EXE CASES_DIR WORK_DIR CASE..."""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import meshio
    import numpy as np
except ImportError as e:
    sys.exit(f"{e}: install python3-meshio (scripts/install-deps.sh) and run with /usr/bin/python3")

FORMATS = ("binary", "zlib", "ascii")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(exe, case, out, fmt):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([exe, "run", "-q", case, "-o", out, "--vtu", fmt], check=True,
                   stdout=subprocess.DEVNULL)


def read(path):
    return meshio.read(path, file_format="vtu")


def header(path):
    with open(path, "rb") as f:
        return f.read(400).decode("latin-1")


def pvd_entries(path):
    root = ET.parse(path).getroot()
    assert root.get("type") == "Collection", path
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def same(a, b, rtol, what):
    a, b = np.asarray(a), np.asarray(b)
    scale = max(np.abs(b).max(initial=0.0), 1e-300)
    check(a.shape == b.shape and np.abs(a - b).max(initial=0.0) <= rtol * scale,
          f"{what}: max |diff| {np.abs(a - b).max(initial=0.0) if a.shape == b.shape else a.shape} "
          f"vs scale {scale}")


def check_vtu_set(outs, name, rel):
    """One .vtu in every format: the same points, cells and point data."""
    meshes = {fmt: read(os.path.join(outs[fmt], rel)) for fmt in FORMATS}
    check('header_type="UInt64"' in header(os.path.join(outs["binary"], rel)), f"{rel}: UInt64")
    check('vtkZLibDataCompressor' in header(os.path.join(outs["zlib"], rel)), f"{rel}: zlib")
    b = meshes["binary"]
    for fmt in ("zlib", "ascii"):
        m = meshes[fmt]
        tol = 0 if fmt == "zlib" else 1e-11
        same(m.points, b.points, tol, f"{name} {rel} {fmt} points")
        check(sorted(m.point_data) == sorted(b.point_data), f"{rel} {fmt}: array names")
        for key in b.point_data:
            same(m.point_data[key], b.point_data[key], tol, f"{rel} {fmt} '{key}'")
        check([c.type for c in m.cells] == [c.type for c in b.cells], f"{rel} {fmt}: cell types")
        for cm, cb in zip(m.cells, b.cells):
            check(np.array_equal(cm.data, cb.data), f"{rel} {fmt}: connectivity")
    return b


def check_series(out, pvd, combined, steps, arrays_of_step):
    entries = pvd_entries(os.path.join(out, pvd))
    same([t for t, _ in entries], steps, 1e-9, f"{pvd}: timesteps")
    for k, (t, f) in enumerate(entries):
        m = read(os.path.join(out, f))
        for own, in_combined in arrays_of_step(k):
            same(m.point_data[own], combined.point_data[in_combined], 0, f"{f} '{own}'")


def check_case(exe, cases_dir, work, case):
    outs = {fmt: os.path.join(work, f"{case}_{fmt}") for fmt in FORMATS}
    for fmt in FORMATS:
        run(exe, os.path.join(cases_dir, case + ".yaml"), outs[fmt], fmt)
    res = json.load(open(os.path.join(outs["binary"], "results.json")))
    n_checked = 0
    for a in res["analyses"]:
        name, kind, files = a["name"], a["type"], res[a["name"]].get("files", {})
        if kind == "modal":
            b = check_vtu_set(outs, name, files["mode_shapes_vtu"])
            freqs = [m["frequency_hz"] for m in res[name]["modes"]]
            labels = sorted(k for k in b.point_data if k.endswith(" displacement"))
            check(len(labels) == len(freqs), f"{name}: {len(labels)} mode arrays")
            for i, lab in enumerate(labels):
                f = float(re.match(r"mode \d+ \((.*) Hz\) displacement", lab).group(1))
                check(abs(f - freqs[i]) <= 1e-3 * max(abs(freqs[i]), 1e-3),
                      f"{lab} vs results.json {freqs[i]}")
            check_series(outs["binary"], files["mode_shapes_pvd"], b,
                         list(range(1, len(freqs) + 1)),
                         lambda k: [("displacement", labels[k]),
                                    ("rotation", labels[k].replace("displacement", "rotation"))])
            n_checked += 1
        elif kind == "harmonic" and "ods_vtu" in files:
            b = check_vtu_set(outs, name, files["ods_vtu"])
            real = [k for k in b.point_data if k.endswith(" real displacement")]
            hz = [float(re.match(r"ODS (.*) Hz real", k).group(1)) for k in real]
            check_series(outs["binary"], files["ods_pvd"], b, hz,
                         lambda k: [("real displacement", real[k]),
                                    ("imag displacement", real[k].replace("real", "imag"))])
            n_checked += 1
        elif kind == "static":
            b = check_vtu_set(outs, name, files["displacements_vtu"])
            rows = list(csv.DictReader(open(os.path.join(outs["binary"],
                                                         files["displacements_csv"]))))
            u = np.array([[float(r[c]) for c in ("ux", "uy", "uz")] for r in rows])
            x = np.array([[float(r[c]) for c in ("x", "y", "z")] for r in rows])
            same(b.point_data["displacement"], u, 1e-9, f"{name}: VTU vs CSV displacement")
            same(b.points, x, 1e-9, f"{name}: VTU vs CSV node coordinates")
            n_checked += 1
    print(f"{case}: {n_checked} analyses' ParaView files checked")
    check(n_checked > 0, f"{case}: no ParaView file checked")


def main():
    exe, cases_dir, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    for case in sys.argv[4:]:
        check_case(exe, cases_dir, work, case)
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    print("ok")


main()
