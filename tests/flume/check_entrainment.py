"""The entrainment runs at t = 10 s (tests/flume/entrainment.cmake, 2-D, dp = 0.1 m).

The cases are the gate release's model (Coulomb bed with Voellmy's resistance, the
evolving pore pressure, erosion at Iverson's (2012) rate, the paper's softening rule).
Checked, the paper's findings (its Fig. 6 and section 4) that hold at this resolution:
  - the front over the wet bed is ahead of the rigid-bed front, which is ahead of the
    dry-bed front (the dry bed drains the flow's base: docs/model.md, "Over a bed that
    drains"; with impermeable walls the dry front is 0.3 m behind at dp 0.05 and 3.3 m
    behind at dp 0.02: docs/validation.md, "Rigid, dry and wet beds");
  - the dry bed is eroded over its first metres at most (less than 20 m; the paper: 6-15 m;
    the rate criterion erodes it by less than a millimetre);
  - the wet bed is entrained more than the dry bed (by the eroded surfaces' volume, the
    rate integrated, where the runs have it: not rounded to whole particle layers).
Not checked, because the model does not reproduce it: the paper's wet bed "entrained almost
all the bed sediment in the upstream"; with the rate criterion the wet bed's surface falls
a few centimetres of its 12 (docs/validation.md gives the depths at dp 0.1 to 0.03).
"""
import csv
import sys

BED_LENGTH = 47.0


_rows = {}


def at(run, t):
    if run not in _rows:  # each run's diagnostics read once
        _rows[run] = list(csv.DictReader(open(run + "/diagnostics.csv")))
    row = min(_rows[run], key=lambda r: abs(float(r["time"]) - t))
    return {k: float(v) for k, v in row.items()}


rigid, dry, wet = (at(r, 10.0) for r in sys.argv[1:4])
print("t = 10 s       front (m)   by thickness (m)   entrained (m^2/m)   eroded length (m)")
for name, r in [("rigid bed", rigid), ("dry bed", dry), ("wet bed", wet)]:
    line = "%-12s  %8.1f   %16.1f" % (name, r["front_x"], r.get("front_h_x", float("nan")))
    if name != "rigid bed":
        line += "   %17.2f   %17.1f" % (r["entrained_volume"], r["eroded_length"])
    print(line)
print("kinetic energy (kJ/m) at 4 / 6 / 8 / 10 s (a measure of the braking that a few-particle tip does not move)")
for name, run in zip(["rigid bed", "dry bed", "wet bed"], sys.argv[1:4]):
    print("%-12s  %s" % (name, " / ".join("%.0f" % (at(run, t)["kinetic_energy"] / 1e3) for t in (4, 6, 8, 10))))
failures = []
if not wet["front_x"] > rigid["front_x"]:
    failures.append("the wet-bed front is not ahead of the rigid-bed front")
print("dry - rigid front: %+.1f m" % (dry["front_x"] - rigid["front_x"]))
if not dry["front_x"] < rigid["front_x"]:
    failures.append("the dry-bed front is not behind the rigid-bed front")
if not dry["front_x"] < wet["front_x"]:
    failures.append("the dry-bed front is not behind the wet-bed front")
if not dry["eroded_length"] < 20.0:
    failures.append("the dry bed is eroded over %.1f m" % dry["eroded_length"])
volume = "surface_eroded_volume" if "surface_eroded_volume" in wet and "surface_eroded_volume" in dry else "entrained_volume"
print("eroded volume (%s, m^2/m): dry %.4f, wet %.3f, of the bed's %.2f" %
      (volume, dry[volume], wet[volume], 0.12 * BED_LENGTH))
if not wet[volume] > dry[volume]:
    failures.append("the wet bed is not entrained more than the dry bed")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
