# The forces identify.yaml finds at the pump's CG from before.csv: the 47 Hz tone of each
# component (results.json of the identify analysis: amplitude N, phase deg), as a load set.
# Written by scripts/study-loop.sh; design.yaml includes it.
loads:
  identified:
    - {type: force, at: pump, force: [3.00246, 1.80059, 2.00149], force_phase_deg: [-0.0136487, 90.0371, 0.0308007]}
