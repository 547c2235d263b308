#!/usr/bin/python3
"""tmdfe export checked by other programs (exit 77 = skipped when the program is missing).

    export_peer_test.py TMDFE CASES_DIR WORK_DIR scipy|calculix

scipy:    the Matrix Market K and M of an FV16 plate (8 x 8 MITC4) and of cases/cantilever_beam
          read with scipy.io.mmread; eigsh(K, k, M, sigma=0) gives tmdfe's frequencies to 1e-7.
calculix: the CalculiX decks of an FV16 plate (48 x 48, S4) and of cases/cantilever_beam (B31,
          RECT) run by ccx; its lowest frequencies within 0.5 % of tmdfe's.
"""
import json
import os
import shutil
import subprocess
import sys

# The .dat reading is shared with bench/peer_bench.py (no bench/__pycache__ in the source tree).
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
from ccx_dat import dat_frequencies  # noqa: E402

PLATE = """title: FV16 plate for the export test
materials: {steel: {E: 200e9, nu: 0.3, rho: 8000}}
shell_sections: {plate: {thickness: 0.05, material: steel}}
platforms: {plate: {length: 10, width: 10, shell: plate, divisions: [N, N], root: edge}}
analyses: [{type: modal, modes: 8}]
"""


def tmdfe_frequencies(exe, case, out):
    subprocess.run([exe, "run", case, "-o", out, "-q"], check=True)
    with open(os.path.join(out, "results.json")) as f:
        r = json.load(f)
    first = r["analyses"][0]["name"]
    return [m["frequency_hz"] for m in r[first]["modes"]]


def scipy_frequencies(folder, k):
    import numpy as np
    import scipy.io
    import scipy.sparse.linalg as sla
    K = scipy.io.mmread(os.path.join(folder, "K.mtx")).tocsc()
    M = scipy.io.mmread(os.path.join(folder, "M.mtx")).tocsc()
    assert abs(K - K.T).max() == 0, "mmread gives the full symmetric matrix"
    w = sla.eigsh(K, k=k, M=M, sigma=0.0, which="LM", return_eigenvectors=False)
    return list(np.sqrt(np.sort(w)) / (2 * np.pi))


def ccx_frequencies(folder, stem):
    env = dict(os.environ, OMP_NUM_THREADS="1", CCX_NPROC_EQUATION_SOLVER="1")
    p = subprocess.run(["ccx", "-i", stem], cwd=folder, env=env, capture_output=True, text=True)
    if p.returncode != 0 or "ERROR" in p.stdout:
        sys.exit("ccx failed:\n" + p.stdout[-3000:] + p.stderr[-2000:])
    return dat_frequencies(os.path.join(folder, stem + ".dat"))


def compare(name, ours, theirs, tol, n):
    print("%s: tmdfe %s" % (name, " ".join("%.6g" % f for f in ours[:n])))
    print("%s: peer  %s" % (name, " ".join("%.6g" % f for f in theirs[:n])))
    worst = max(abs(a / b - 1) for a, b in zip(theirs[:n], ours[:n]))
    print("%s: max relative difference %.3g (tolerance %.3g)" % (name, worst, tol))
    return worst <= tol and len(theirs) >= n


def main():
    exe, cases, work, peer = sys.argv[1:5]
    if peer == "scipy":
        try:
            import scipy  # noqa: F401
        except ImportError:
            print("skipped: no scipy for /usr/bin/python3 (scripts/install-bench-deps.sh)")
            return 77
    elif shutil.which("ccx") is None:
        print("skipped: no ccx (scripts/install-bench-deps.sh installs calculix-ccx)")
        return 77
    work = os.path.join(work, "export_peer_" + peer)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # CalculiX's S4 (a C3D8I brick per shell) converges more slowly than MITC4: at 16 x 16 its
    # f6 is 11 % high, at 32 x 32 0.6 %, at 48 x 48 0.08 %.
    n_plate = 8 if peer == "scipy" else 48
    plate = os.path.join(work, "fv16.yaml")
    with open(plate, "w") as f:
        f.write(PLATE.replace("N, N", "%d, %d" % (n_plate, n_plate)))
    ok = True
    # (case, modes compared): the beam's first 4 bending modes (its torsion modes depend on the
    # section model: St Venant J in tmdfe, the brick expansion in CalculiX).
    for case, n in ((plate, 6), (os.path.join(cases, "cantilever_beam.yaml"), 4)):
        stem = os.path.splitext(os.path.basename(case))[0]
        ours = tmdfe_frequencies(exe, case, os.path.join(work, stem + "_run"))
        out = os.path.join(work, stem + "_" + peer)
        fmt = "matrix-market" if peer == "scipy" else "calculix"
        subprocess.run([exe, "export", case, "--format", fmt, "-o", out, "-q"], check=True)
        if peer == "scipy":
            ok &= compare(stem, ours, scipy_frequencies(out, 8), 1e-7, 8)
        else:
            ok &= compare(stem, ours, ccx_frequencies(out, stem), 5e-3, n)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
