"""How much of a flume run's debris is inside its floor, read from its particle files: for
each output time, the debris particles (state 1) over the hopper's floor (x < 0) and the
chute's (0 <= x < 78 m, the straight 31 degree part), and how many of them lie below the
floor's surface z = 0 (bed-aligned coordinates, as the flume cases write them), below
-0.3 dp, and the lowest one in dp; in 3-D also those beyond the side walls' surfaces
(|y| > width / 2). A particle on the floor rests with its centre half a spacing up, so
what lies below z = 0 has gone between the wall particles (docs/validation.md, "Debris
leaks into the 3-D floor"). With walls.impermeable (the default) a particle that crossed
the face is put back on it, to rounding: "below" and "beyond" here mean by more than
1e-6 dp.

    /usr/bin/python3 scripts/wall_leak.py RUN DP [WIDTH]      (WIDTH: 3-D, default 2 m)
"""
import sys

import numpy as np

from flow_profile import particle_files, read  # a run's particle files; one file's positions, velocities, states

CHUTE_END = 78.0


def main(run, dp, width):
    files = particle_files(run)
    print("    t (s)  reach    debris  z<0  z<-0.3dp  lowest (dp)  beyond the side walls")
    for t, path in files:
        x, _, state = read(path)
        three_d = np.ptp(x[:, 1]) > 0
        debris = state == 1
        for name, lo, hi in (("hopper", -np.inf, 0.0), ("chute", 0.0, CHUTE_END)):
            k = debris & (x[:, 0] >= lo) & (x[:, 0] < hi)
            n = int(k.sum())
            if n == 0:
                continue
            z = x[k, 2]
            eps = 1e-6 * dp  # rounding: a particle put back on a face
            side = int((np.abs(x[k, 1]) > 0.5 * width + eps).sum()) if three_d else 0
            print("  %7.2f  %-7s %7d %5d %9d %12.2f  %d" % (t, name, n, (z < -eps).sum(), (z < -0.3 * dp).sum(),
                                                           z.min() / dp, side))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    try:
        dp, width = float(sys.argv[2]), float(sys.argv[3]) if len(sys.argv) == 4 else 2.0
    except ValueError as e:
        sys.exit(f"error: DP and WIDTH are lengths in m: {e}")
    if dp <= 0 or width <= 0:
        sys.exit("error: DP and WIDTH must be > 0")
    main(sys.argv[1], dp, width)
