"""The end of a run with in-situ pipelines (called by the adaptor, CatalystSink::end, in
ParaView's Python once the last step is done):
  - movies: each image series <insitu>/<stem>_<step>.png becomes <insitu>/<stem>.mp4
    (ffmpeg, 10 frames a second) when ffmpeg is installed; without it, a note;
  - summary.png: one page with the front position against time, the flow thickness and
    the basal normal stress at each gauge (with the measured series where the case names
    them, insitu.gauge_data) and the erosion-depth profile at the end.
Nothing here raises: each part that fails says so in a line of <insitu>/finish.txt (the
adaptor repeats those lines in the run's log) and the run's results stay as they are.
By hand, to redraw a finished run's summary (any Python with matplotlib):
  DEBRISFLOW_INSITU_DIR=RUN/insitu DEBRISFLOW_RUN_DIR=RUN DEBRISFLOW_MOVIE=0 \
  DEBRISFLOW_GAUGE_DATA=tests/data/usgs_flume_SGM_rough_x{x}m.csv python3 pipelines/debrisflow_finish.py"""
import csv
import math
import os
import re
import shutil
import subprocess

FPS = 10
SMOOTH = 0.2  # s: the running mean of the model's basal stresses in the summary (SPH pressure noise)


def main():
    out = os.environ.get("DEBRISFLOW_INSITU_DIR", ".")
    notes = []
    if os.environ.get("DEBRISFLOW_MOVIE", "1") == "1":
        try:
            notes += movies(out)
        except Exception as e:  # a failed movie must not lose the run
            notes.append("warning: the movies failed: %s" % e)
    if os.environ.get("DEBRISFLOW_SUMMARY", "1") == "1":
        try:
            notes.append(summary(out, os.environ.get("DEBRISFLOW_RUN_DIR", os.path.dirname(out)),
                                 os.environ.get("DEBRISFLOW_GAUGE_DATA", "")))
        except Exception as e:
            notes.append("warning: the summary figure failed (%s: %s); the run's other results are kept"
                         % (type(e).__name__, e))
    with open(os.path.join(out, "finish.txt"), "w") as f:
        f.write("\n".join(notes) + "\n")


def series(out):
    """{stem: [frame paths in step order]}"""
    found = {}
    for name in os.listdir(out):
        m = re.match(r"^(.+)_(\d{6,})\.png$", name)
        if m:
            found.setdefault(m.group(1), []).append((int(m.group(2)), os.path.join(out, name)))
    return {stem: [p for _, p in sorted(frames)] for stem, frames in sorted(found.items())}


def movies(out):
    frames = {stem: paths for stem, paths in series(out).items() if len(paths) >= 2}
    if not frames:
        return []
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        return ["note: no ffmpeg on the PATH: the frames stay as PNGs, no movies (apt-get install ffmpeg)"]
    made = []
    for stem, paths in frames.items():
        listing = os.path.join(out, ".%s_frames.txt" % stem)
        with open(listing, "w") as f:
            for p in paths:
                f.write("file '%s'\nduration %g\n" % (p.replace("'", "'\\''"), 1.0 / FPS))
            f.write("file '%s'\n" % paths[-1].replace("'", "'\\''"))
        movie = os.path.join(out, stem + ".mp4")
        run = subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i", listing,
                              "-vf", "fps=%d,pad=ceil(iw/2)*2:ceil(ih/2)*2" % FPS, "-c:v", "libx264",
                              "-pix_fmt", "yuv420p", "-crf", "23", movie],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
        os.remove(listing)
        if run.returncode != 0:
            tail = run.stdout.decode(errors="replace").strip().splitlines()
            made.append("warning: ffmpeg failed on %s: %s" % (stem, tail[-1] if tail else "exit %d" % run.returncode))
        else:
            made.append(movie)
    ok = [m for m in made if not m.startswith("warning:")]
    notes = [m for m in made if m.startswith("warning:")]
    if ok:
        notes.insert(0, "movies (%d frames a second): %s" % (FPS, ", ".join(ok)))
    return notes


def read_csv(path):
    rows = list(csv.DictReader(open(path)))
    cols = {}
    for r in rows:
        for k, v in r.items():
            if k is None:  # values beyond the header's columns
                continue
            try:
                cols.setdefault(k, []).append(float(v))
            except (TypeError, ValueError):
                cols.setdefault(k, []).append(float("nan"))
    return cols


def read_data(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    names = lines[0].strip().split(",")
    cols = {n: [] for n in names}
    for l in lines[1:]:
        for n, v in zip(names, l.strip().split(",")):
            cols[n].append(float(v))
    return cols


def running_mean(t, values, window):
    """The mean of `values` over the samples within window/2 of each time (t ascending)."""
    out, lo, hi, total = [], 0, 0, 0.0
    for i, ti in enumerate(t):
        while hi < len(t) and t[hi] <= ti + 0.5 * window:
            total += values[hi]
            hi += 1
        while t[lo] < ti - 0.5 * window:
            total -= values[lo]
            lo += 1
        out.append(total / (hi - lo))
    return out


def summary(out, run_dir, gauge_data):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = os.path.join(run_dir, "diagnostics.csv")
    if not os.path.exists(path):
        path = os.path.join(out, "diagnostics.csv")
    if not os.path.exists(path):
        return "note: no diagnostics.csv (output.diagnostics is off and no extracts pipeline): no summary figure"
    d = read_csv(path)
    t = d["time"]
    gauges = sorted((float(k[2:]), k[2:]) for k in d if k.startswith("h_"))
    unit = "m^3/m" if os.environ.get("DEBRISFLOW_DIMENSION", "3") == "2" else "m^3"

    plt.rcParams.update({"axes.titlesize": 10, "axes.labelsize": 9, "xtick.labelsize": 8, "ytick.labelsize": 8})
    fig, ax = plt.subplots(2, 2, figsize=(12, 7.5))
    a = ax[0][0]
    a.plot(t, d.get("front_x", [math.nan] * len(t)), color="C3", lw=2)
    a.set_xlabel("t (s)")
    a.set_ylabel("front x (m)")
    last_front = next((v for v in reversed(d.get("front_x", [])) if math.isfinite(v)), math.nan)
    a.set_title("front position (at the end %.1f m)" % last_front)
    a.grid(alpha=0.3)

    a, b = ax[0][1], ax[1][0]
    with_data = [name for _, name in gauges if gauge_data and os.path.exists(gauge_data.replace("{x}", name))]
    for k, (x, name) in enumerate(gauges):
        colour = "C%d" % k
        a.plot(t, d["h_" + name], color=colour, lw=1.5, label="model, x = %s m" % name)
        if name in with_data or not with_data:  # the stresses where there are data to compare with
            b.plot(t, [v / 1000.0 for v in running_mean(t, d["sigma_" + name], SMOOTH)], color=colour, lw=1.5,
                   label="model normal stress, x = %s m" % name)
            if "pbed_" + name in d:
                b.plot(t, [v / 1000.0 for v in running_mean(t, d["pbed_" + name], SMOOTH)], color=colour, lw=1.2,
                       ls="-.", label="model pore pressure, x = %s m" % name)
        if name in with_data:
            m = read_data(gauge_data.replace("{x}", name))
            a.plot(m["t_s"], m["h_m"], color=colour, ls="--", lw=1.2, label="measured, x = %s m" % name)
            a.fill_between(m["t_s"], [h - s for h, s in zip(m["h_m"], m["sd_h_m"])],
                           [h + s for h, s in zip(m["h_m"], m["sd_h_m"])], color=colour, alpha=0.12, lw=0)
            if "sigma_kPa" in m:
                b.plot(m["t_s"], m["sigma_kPa"], color=colour, ls="--", lw=1.2,
                       label="measured normal stress, x = %s m" % name)
            if "pbed_kPa" in m:
                b.plot(m["t_s"], m["pbed_kPa"], color=colour, ls=":", lw=1.2,
                       label="measured pore pressure, x = %s m" % name)
    a.set_xlabel("t (s)")
    a.set_ylabel("flow thickness h (m)")
    a.set_title("flow thickness at the gauges" + ("" if with_data else " (the case names no measured data)"))
    a.set_xlim(t[0], t[-1])
    a.grid(alpha=0.3)
    if gauges:
        a.legend(fontsize=7, ncol=2)
    b.set_xlabel("t (s)")
    b.set_ylabel("basal stress (kPa)")
    b.set_title("basal normal stress and pore pressure at the gauges\n(model: the flow's weight over the gauge\nand "
                "its pore pressure at the bed, running mean over %g s)" % SMOOTH, fontsize=10)
    b.set_xlim(t[0], t[-1])
    b.grid(alpha=0.3)
    if gauges:
        b.legend(fontsize=7, ncol=2)

    a = ax[1][1]
    bed_path = os.path.join(out, "bed_final.csv")
    if os.path.exists(bed_path):
        bed = read_csv(bed_path)
        ys = sorted(set(bed["y"]))
        yc = ys[len(ys) // 2]
        xs = [x for x, y in zip(bed["x"], bed["y"]) if y == yc]
        layers = [v for v, y in zip(bed["erosion_depth"], bed["y"]) if y == yc]
        if "surface_erosion_depth" in bed:  # the rate criterion: its eroded surface, and the layers gone
            ds = [v for v, y in zip(bed["surface_erosion_depth"], bed["y"]) if y == yc]
            a.plot(xs, ds, color="C3", lw=1.8, label="eroded surface")
            a.plot(xs, layers, color="C3", lw=0.8, ls="--", label="particle layers mobilised")
            a.legend(fontsize=8)
            vol = d.get("surface_eroded_volume", [math.nan])[-1]
        else:
            a.plot(xs, layers, color="C3", lw=1.8)
            vol = d.get("entrained_volume", [math.nan])[-1]
        a.axhline(0.0, color="0.5", lw=0.8)
        a.set_title("erosion depth along the centre line at t = %.2f s\n(eroded %.3g %s)" % (t[-1], vol, unit))
    else:
        a.set_title("no bed in this case")
    a.set_xlabel("x along the bed (m)")
    a.set_ylabel("erosion depth (m)")
    a.grid(alpha=0.3)
    fig.suptitle("%s: summary" % os.path.basename(os.path.normpath(run_dir)))
    fig.tight_layout()
    target = os.path.join(out, "summary.png")
    fig.savefig(target, dpi=90)
    plt.close(fig)
    return "summary figure: %s" % target


if __name__ == "__main__":
    main()
