#!/usr/bin/env bash
# The study's loop on cases/study_rig/, closed with the bars tmdfe designs:
#   measured (before.csv) -> identify (forces at the pump CG) -> design (optimise the three
#   cantilever bars over 46-48 Hz) -> simulate the after record with those bars -> evaluate
#   (3rd-order Butterworth 25-55 Hz, as the study) -> the predicted and evaluated reductions
#   beside the study's 78/56/50 %.
# Regenerates the committed copies cases/study_rig/identified_loads.yaml (the identified
# tones as a load set), bars_designed.yaml (the design snippet) and after_designed.csv; `git
# diff` then shows whether anything moved. Results go to $OUT (default results/study_loop).
#
#   scripts/study-loop.sh            # uses build/app/tmdfe (TMDFE=... to choose another)
set -euo pipefail

cd "$(dirname "$0")/.."
TMDFE=${TMDFE:-build/app/tmdfe}
OUT=${OUT:-results/study_loop}
RIG=cases/study_rig
if [ ! -x "$TMDFE" ]; then
  echo "study-loop: $TMDFE not found; build first (make build)" >&2
  exit 1
fi
mkdir -p "$OUT"

step() { echo "== $*"; }
# logged LOG CMD...: runs CMD with its output in LOG; on failure shows the log and stops.
logged() {
  local log=$1
  shift
  if ! "$@" > "$log" 2>&1; then
    cat "$log" >&2
    echo "study-loop: failed: $*" >&2
    exit 1
  fi
}

step "measured: $RIG/before.csv (simulated by $RIG/rig_before.yaml)"
step "identify: forces at the pump's CG from before.csv"
logged "$OUT/identify.log" "$TMDFE" run "$RIG/identify.yaml" -o "$OUT/identify"
python3 - "$OUT/identify/results.json" "$RIG/identified_loads.yaml" <<'EOF'
import json, sys
tones = json.load(open(sys.argv[1]))["identify"]["tones"]
force, phase = [], []
for comp in "xyz":
    t = min((t for t in tones if t["component"] == comp), key=lambda t: abs(t["frequency_hz"] - 47))
    force.append("%.6g" % t["amplitude"])
    phase.append("%.6g" % t["phase_deg"])
with open(sys.argv[2], "w") as f:
    f.write("# The forces identify.yaml finds at the pump's CG from before.csv: the 47 Hz tone of each\n"
            "# component (results.json of the identify analysis: amplitude N, phase deg), as a load set.\n"
            "# Written by scripts/study-loop.sh; design.yaml includes it.\n"
            "loads:\n  identified:\n"
            "    - {type: force, at: pump, force: [%s], force_phase_deg: [%s]}\n"
            % (", ".join(force), ", ".join(phase)))
print("   identified 47 Hz tones: force [%s] N, phase [%s] deg" % (", ".join(force), ", ".join(phase)))
EOF

step "design: three 6x6 mm steel bars over 46-48 Hz ($RIG/design.yaml; about two minutes)"
logged "$OUT/design.log" "$TMDFE" run "$RIG/design.yaml" -o "$OUT/design"
cp "$OUT/design/bars_designed.yaml" "$RIG/bars_designed.yaml"
grep -A1 '^# Objective' "$RIG/bars_designed.yaml" | sed 's/^#/  /'

step "simulate: the after record with the designed bars ($RIG/rig_after_designed.yaml)"
logged "$OUT/simulate.log" "$TMDFE" simulate "$RIG/rig_after_designed.yaml"

step "evaluate: before.csv vs after_designed.csv, 3rd-order Butterworth 25-55 Hz"
logged "$OUT/evaluate.log" "$TMDFE" run "$RIG/evaluate_designed.yaml" -o "$OUT/evaluate"

python3 - "$OUT/design/results.json" "$OUT/evaluate/results.json" <<'EOF'
import json, math, sys
design = json.load(open(sys.argv[1]))["bars"]
ev = json.load(open(sys.argv[2]))["evaluate_designed"]
f = design["frequencies_hz"]
i47 = min(range(len(f)), key=lambda i: abs(f[i] - 47))
study = {"x": 78, "y": 56, "z": 50}  # the study's abstract, "respectively in the three principal directions"

def reduction(before, after):
    return 100 * (1 - math.sqrt(sum(a * a for a in after)) / math.sqrt(sum(b * b for b in before)))

rows = []
for d in "xyz":
    outs = [o for o in design["outputs"] if o["direction"] == d]
    chans = [c for c in ev["channels"] if c["channel"].split(".")[-2] == d]
    rows.append((d,
                 reduction([o["before"][i47] for o in outs], [o["after"][i47] for o in outs]),
                 reduction([b for o in outs for b in o["before"]], [a for o in outs for a in o["after"]]),
                 reduction([c["running_amplitude_before"] for c in chans],
                           [c["running_amplitude_after"] for c in chans]),
                 reduction([c["band_rms_before"] for c in chans], [c["band_rms_after"] for c in chans]),
                 study[d]))
print()
print("Reductions at the three sensors (pump.top, pump.drive_end, pump.pump_end; RMS over the")
print("three of each direction), %:")
print()
print("direction | predicted at %g Hz | predicted %g-%g Hz | evaluated at %g Hz | evaluated band-pass | study measured"
      % (f[i47], f[0], f[-1], ev["running_hz"]))
for d, p47, pband, e47, eband, s in rows:
    print("%-9s | %17.1f | %17.1f | %18.1f | %19.1f | %14d" % (d, p47, pband, e47, eband, s))
print()
print("predicted: the design's displacements at the sensors (optimise outputs, identified forces);")
print("evaluated: the simulated records (true forces, flow noise 10-20 Hz, sensor noise), at the")
print("running speed and as band RMS after the 3rd-order Butterworth 25-55 Hz band-pass (forward).")
print("study: abstract 78/56/50 % 'in the three principal directions'; its section 5 gives 78 %")
print("along the vertical (which it there calls y) and 50 and 65 % along the horizontal x and z.")
EOF
