"""Plots for docs/validation.md from the runs of scripts/make_figures.sh.

    python3 scripts/figures.py {dam_break|static_bed|fronts|sweep} RUNS FIGS [DP [NAME]]
    python3 scripts/figures.py erosion RUNS FIGS DP...   (the wet bed's erosion at a rate)
    pvpython scripts/figures.py {poiseuille|slump} RUNS FIGS     (reads particles)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")


def diagnostics(run):
    rows = list(csv.DictReader(open(os.path.join(run, "diagnostics.csv"))))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def value_at(d, key, t):
    """The diagnostics column `key` at the row nearest time t (NaN if there is no such column)."""
    if key not in d:
        return float("nan")
    return d[key][min(range(len(d["time"])), key=lambda i: abs(d["time"][i] - t))]


def arrival(d, x):
    """The first time the front reaches x (NaN: never)."""
    return next((t for t, f in zip(d["time"], d["front_x"]) if f >= x), float("nan"))


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote " + path)


def last_particles(run):
    from paraview import servermanager
    from paraview.simple import OpenDataFile, UpdatePipeline
    from vtk.util.numpy_support import vtk_to_numpy
    reader = OpenDataFile(os.path.join(run, "particles.pvd"))
    t = reader.TimestepValues[-1]
    UpdatePipeline(time=t, proxy=reader)
    d = servermanager.Fetch(reader)
    arrays = {n: vtk_to_numpy(d.GetPointData().GetArray(n)) for n in ("velocity", "state")}
    return vtk_to_numpy(d.GetPoints().GetData()), arrays, t


def dam_break(runs, figs):
    L, g = 0.146, 9.81
    ts = math.sqrt(2 * g / L)
    data = [l.split(",") for l in open(os.path.join(DATA, "koshizuka_oka_1996_front.csv"))
            if l.startswith("ko1996")]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot([float(d[1]) for d in data], [float(d[2]) for d in data], "ko", label="Koshizuka & Oka (1996)")
    for n in (20, 40, 80):
        d = diagnostics(os.path.join(runs, "dam_break_L%d" % n))
        dp = L / n
        ax.plot([t * ts for t in d["time"]], [(x + dp / 2) / L for x in d["front_x"]], label="SPH, dp = L/%d" % n)
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = front / L")
    ax.set_xlim(0, 3.2)
    ax.set_ylim(1, 4.1)
    ax.grid(alpha=0.3)
    ax.legend()
    save(fig, os.path.join(figs, "dam_break_front.png"))


def poiseuille(runs, figs):
    G, H, K, TY = 800.0, 0.5, 100.0, 80.0

    def bingham(z):
        a = max(abs(z), TY / G)
        return G / (2 * K) * (H * H - a * a) - TY / K * (H - a)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    zs = [-H + 2 * H * k / 400 for k in range(401)]
    ax.plot([bingham(z) for z in zs], zs, "k-", label="Bingham, analytic")
    for dp, mark in (("0.05", "o"), ("0.025", ".")):
        x, a, t = last_particles(os.path.join(runs, "poiseuille_dp" + dp))
        fluid = a["state"] == 1
        ax.plot(a["velocity"][fluid, 0], x[fluid, 2], mark, ms=3, label="SPH, dp = %s m (t = %.0f s)" % (dp, t))
    ax.axhspan(-TY / G, TY / G, color="0.9", label="plug |z| < tau_y / G")
    ax.set_xlabel("u (m/s)")
    ax.set_ylabel("z (m)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, os.path.join(figs, "bingham_poiseuille.png"))


def slump(runs, figs):
    ell, dp = 29.43 / (1000 * 9.81), 0.01
    x, a, t = last_particles(os.path.join(runs, "slump"))
    fluid = a["state"] == 1
    xs = x[fluid, 0]
    front = xs.max() + dp / 2
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.plot(x[fluid, 0], x[fluid, 2], ".", ms=2, color="0.5", label="SPH particles, t = %.1f s" % t)
    d = [front * k / 200 for k in range(201)]
    ax.plot([front - v for v in d], [math.sqrt(2 * ell * v) for v in d], "r-",
            label="h = sqrt(2 tau_y d / (rho g)), d behind the front")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_aspect(3)
    ax.legend(fontsize=8)
    save(fig, os.path.join(figs, "slump_deposit.png"))


def static_bed(runs, figs):
    fig, ax = plt.subplots(figsize=(6.5, 3.5))
    for name, label in (("static_bed", "with the phase change"), ("static_bed_no_phase_change", "without")):
        d = diagnostics(os.path.join(runs, name))
        ax.plot(d["time"], d["max_sediment_displacement"], label=label)
    ax.axhline(0.005, color="k", ls=":", label="dp / 2")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("largest bed displacement (m)")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, os.path.join(figs, "static_bed_creep.png"))


def fronts(runs, figs, dp, name=None):
    fig, ax = plt.subplots(figsize=(7, 4))
    print("bed    front at 5 s  10 s   15 s (m)  entrained (m^2/m)  eroded length (m) at 10 s")
    for bed, colour in (("rigid", "r"), ("dry", "orange"), ("wet", "b")):
        d = diagnostics(os.path.join(runs, "%s_dp%s" % (bed, dp)))
        ax.plot(d["time"], d["front_x"], color=colour, label="%s bed" % bed)
        print("%-5s  %6.1f  %6.1f  %6.1f   %8.2f   %8.1f" % (
            bed, value_at(d, "front_x", 5), value_at(d, "front_x", 10), value_at(d, "front_x", 15),
            value_at(d, "entrained_volume", 10), value_at(d, "eroded_length", 10)))
    ax.axvline(10, color="k", ls=":", lw=1)
    ax.set_xlabel("time since the gate opened (s)")
    ax.set_ylabel("front position x (m)")
    ax.set_title("6 m^3 release, 2-D, dp = %s m" % dp)
    ax.grid(alpha=0.3)
    ax.legend()
    save(fig, os.path.join(figs, name or "flume_fronts_dp%s.png" % dp))


def erosion(runs, figs, *dps):
    """The wet bed eroded at a rate (phase_change.criterion: rate) at each DP: the depth of
    its eroded surface along the bed at the end (RUNS/wet_dpDP/insitu/bed_final.csv; dashed:
    the particle layers mobilised), and the surfaces' volume in time (dashed: the particles')."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.8))
    for dp, colour in zip(dps, ("C0", "C1", "C2", "C3")):
        run = os.path.join(runs, "wet_dp%s" % dp)
        rows = [r for r in csv.DictReader(open(os.path.join(run, "insitu", "bed_final.csv")))
                if r["surface_erosion_depth"] not in ("", "nan")]
        x = [float(r["x"]) for r in rows]
        a.plot(x, [100 * float(r["surface_erosion_depth"]) for r in rows], color=colour, label="dp %s m" % dp)
        a.plot(x, [100 * float(r["erosion_depth"]) for r in rows], color=colour, ls="--", lw=0.8)
        d = diagnostics(run)
        b.plot(d["time"], d["surface_eroded_volume"], color=colour, label="dp %s m" % dp)
        b.plot(d["time"], d["entrained_volume"], color=colour, ls="--", lw=0.8)
        print("dp %s: surface eroded %.2f, particles entrained %.2f m^2/m at 10 s" % (
            dp, value_at(d, "surface_eroded_volume", 10), value_at(d, "entrained_volume", 10)))
    a.set_xlabel("x (m)")
    a.set_ylabel("erosion depth at the end (cm)")
    a.set_title("wet bed (12 cm): eroded surface (solid), whole layers (dashed)")
    b.set_xlabel("time since the gate opened (s)")
    b.set_ylabel("eroded volume (m^2 per m)")
    b.set_title("surfaces' volume (solid), particles mobilised (dashed)")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend()
    save(fig, os.path.join(figs, "flume_wet_erosion_rate.png"))


def sweep(runs, figs, dp="0.1"):
    """Front at 10 s, and the time the front reaches 66 m (before the bend, so the end of
    the domain does not cap it), against the bed saturation S: RUNS/rigid_dpDP and
    RUNS/wet_S<S> (dp 0.1) or RUNS/wet_dpDP_S<S>, those of the seven S that are there."""
    rigid = diagnostics(os.path.join(runs, "rigid_dp" + dp))
    prefix = "wet_S" if dp == "0.1" else "wet_dp%s_S" % dp
    S, f10, t66, ent, ero = [], [], [], [], []
    for s in ("0", "0.25", "0.5", "0.6", "0.7", "0.75", "1"):
        run = os.path.join(runs, prefix + s)
        if not os.path.exists(os.path.join(run, "diagnostics.csv")):
            continue
        d = diagnostics(run)
        S.append(float(s))
        f10.append(value_at(d, "front_x", 10))
        t66.append(arrival(d, 66))
        ent.append(value_at(d, "entrained_volume", 10))
        ero.append(value_at(d, "eroded_length", 10))
    print("S      front at 10 s (m)   front at 66 m (s)   entrained at 10 s (m^2/m)   eroded length at 10 s (m)")
    print("rigid  %8.1f           %8.2f" % (value_at(rigid, "front_x", 10), arrival(rigid, 66)))
    for row in zip(S, f10, t66, ent, ero):
        print("%-5g  %8.1f           %8.2f            %6.2f                      %6.1f" % row)
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8))
    a.plot(S, f10, "o-", label="erodible bed")
    a.axhline(value_at(rigid, "front_x", 10), color="r", ls=":", label="rigid bed")
    a.set_ylabel("front position at t = 10 s (m)")
    b.plot(S, t66, "o-", label="erodible bed (none: never)")
    b.axhline(arrival(rigid, 66), color="r", ls=":", label="rigid bed")
    b.set_ylabel("time the front reaches x = 66 m (s)")
    for ax in (a, b):
        ax.set_xlim(-0.05, 1.05)
        ax.set_xlabel("bed saturation S")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("6 m^3 release over a 47 m bed, 2-D, dp = %s m" % dp, fontsize=10)
    save(fig, os.path.join(figs, "saturation_sweep.png" if dp == "0.1" else "saturation_sweep_dp%s.png" % dp))


if __name__ == "__main__":
    what, runs, figs = sys.argv[1:4]
    extra = sys.argv[4:]
    globals()[what](runs, figs, *extra)
