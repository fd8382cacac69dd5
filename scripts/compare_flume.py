#!/usr/bin/python3
"""Compares flume runs with the USGS gate-release gauge data.

    scripts/compare_flume.py RUN_DIR [RUN_DIR ...] [--data DIR] [--plots DIR] [--labels a,b,...]

For every run and each gauge with data (x = 32 and 66 m) it reports, measured and
modelled side by side:
  - arrival time: the first time the flow thickness exceeds 1 cm for 0.05 s;
  - peak thickness and its time;
  - the RMS difference of h(t) over the passage of the flow (from the measured arrival
    to 10 s after it);
  - the mean thickness over the 3 s after arrival (measured and modelled each after its
    own), which a train of pulses moves less than it moves the peak;
  - the front's position at 4, 6, 8 and 10 s (front_x, and front_h_x, the front by
    thickness, where the run has it: diagnostics.front_depth);
  - the basal pore-pressure ratio p_b/sigma in each of the four seconds after arrival
    (measured and modelled each after its own arrival: the mean of pbed over the mean of
    sigma in the second), where the run has the columns sigma_<x> and pbed_<x>, and
    what each second's ratio is made of: the mean h and the mean sigma - p_b (Pa);
  - where the run has diagnostics.reaches, the share of the flowing volume upstream of
    each section at 2, 4, 6, 7, 8 and 10 s (volume_behind_0 is what the hopper holds).
With --plots it writes flow_thickness_x32m.png and flow_thickness_x66m.png (runs against
the data's mean and standard-deviation band; below it, where the run has them, the basal
normal stress and pore pressure against the measured, all averaged as h is), front_position.png (x(t) of all runs) and
pore_pressure_ratio.png (the one-second means).
The modelled h(t) is first averaged over a centred window of --smooth seconds (0.25 by
default): the measured series is the mean of 28 experiments, smooth, while a single
particle run at coarse resolution flickers as clumps of particles cross the gauge.
A run is a debrisflow run directory: its diagnostics.csv has columns time, front_x and
h_<x> for the gauges. Exit status 0; 2 for unusable input.
Needs numpy and matplotlib (Debian's /usr/bin/python3 has them with ParaView).
"""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "tests", "data")
GAUGES = [32, 66]
ARRIVAL_H = 0.01       # m
ARRIVAL_HOLD = 0.05    # s
PASSAGE = 10.0         # s after the measured arrival


def fail(message):
    print("error: " + message, file=sys.stderr)
    sys.exit(2)


def read_data_columns(data_dir, x):
    path = os.path.join(data_dir, "usgs_flume_SGM_rough_x%dm.csv" % x)
    if not os.path.exists(path):
        fail("no measured data at %s" % path)
    rows = [l for l in open(path) if not l.startswith("#")]
    names = rows[0].strip().split(",")
    cols = {n: [] for n in names}
    for line in rows[1:]:
        for n, v in zip(names, line.strip().split(",")):
            cols[n].append(float(v))
    return cols


def read_data(data_dir, x):
    cols = read_data_columns(data_dir, x)
    return cols["t_s"], cols["h_m"], cols["sd_h_m"]


def read_data_pressures(data_dir, x):
    cols = read_data_columns(data_dir, x)
    if "sigma_kPa" not in cols or "pbed_kPa" not in cols:
        return None
    return cols["t_s"], cols["sigma_kPa"], cols["pbed_kPa"]


RATIO_SECONDS = 4
FRONT_TIMES = [4, 6, 8, 10]
REACH_TIMES = [2, 4, 6, 7, 8, 10]
REACH_PREFIX = "volume_behind_"  # diagnostics.reaches: volume_behind_<x>
PASSAGE_MEAN = 3.0    # s: the mean thickness over this long after arrival (pulses averaged out)


def second_means(t, y, start):
    """The mean of y in each of the RATIO_SECONDS seconds after start (nan where none)."""
    out = []
    for k in range(RATIO_SECONDS):
        idx = [i for i in range(len(t)) if start + k <= t[i] < start + k + 1]
        out.append(sum(y[i] for i in idx) / len(idx) if idx else math.nan)
    return out


def ratio_means(t, sigma, pbed, start):
    """p_b/sigma in each of the RATIO_SECONDS seconds after start: mean pbed / mean sigma."""
    return [p / s_ if s_ > 0 else math.nan
            for p, s_ in zip(second_means(t, pbed, start), second_means(t, sigma, start))]


def read_run(run):
    path = os.path.join(run, "diagnostics.csv")
    if not os.path.exists(path):
        fail("%s: no diagnostics.csv (is it a debrisflow run directory?)" % run)
    rows = list(csv.DictReader(open(path)))
    if not rows:
        fail("%s: diagnostics.csv is empty" % path)
    return rows


def column(rows, name):
    return [float(r[name]) if r[name] not in ("", "nan") else math.nan for r in rows]


def arrival(t, h):
    for i in range(len(t)):
        if h[i] <= ARRIVAL_H:
            continue
        j = i
        while j < len(t) and h[j] > ARRIVAL_H and t[j] - t[i] < ARRIVAL_HOLD:
            j += 1
        if j < len(t) and h[j] > ARRIVAL_H:
            return t[i]
        if j == len(t) and t[-1] - t[i] >= ARRIVAL_HOLD:
            return t[i]
    return math.nan


def interp(t, y, at):
    if at <= t[0]:
        return y[0]
    if at >= t[-1]:
        return y[-1]
    lo, hi = 0, len(t) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if t[mid] <= at:
            lo = mid
        else:
            hi = mid
    w = (at - t[lo]) / (t[hi] - t[lo])
    return y[lo] * (1 - w) + y[hi] * w


def window_mean(t, y, start, width):
    """The mean of y over [start, start + width), or nan where the series does not cover it."""
    if math.isnan(start) or t[-1] < start + width:
        return math.nan
    v = [y[i] for i in range(len(t)) if start <= t[i] < start + width]
    return sum(v) / len(v) if v else math.nan


def smooth(t, y, width):
    """Centred moving average over `width` seconds."""
    if width <= 0:
        return list(y)
    out, lo, hi, total = [], 0, 0, 0.0
    for i in range(len(t)):
        while hi < len(t) and t[hi] <= t[i] + 0.5 * width:
            total += y[hi]
            hi += 1
        while t[lo] < t[i] - 0.5 * width:
            total -= y[lo]
            lo += 1
        out.append(total / (hi - lo))
    return out


def member_columns(run):
    rows = read_run(run)
    cols = {"time": column(rows, "time"), "front_x": column(rows, "front_x")}
    if "front_h_x" in rows[0]:  # the front by thickness (diagnostics.front_depth)
        cols["front_h_x"] = column(rows, "front_h_x")
    for x in GAUGES:
        name = "h_%d" % x
        if name not in rows[0]:
            fail("%s: diagnostics.csv has no column %s (add %d to diagnostics.gauges)" % (run, name, x))
        cols[name] = column(rows, name)
        for extra in ("sigma_%d" % x, "pbed_%d" % x):
            if extra in rows[0]:
                cols[extra] = column(rows, extra)
    for name in rows[0]:
        if name.startswith(REACH_PREFIX):
            cols[name] = column(rows, name)
    return cols


def ensemble_columns(runs):
    """The members' series averaged, each interpolated to the first member's times (the
    diagnostics fall on the first step past each interval, a fraction of a step apart
    from member to member), over the time they all cover."""
    members = [member_columns(r) for r in runs]
    end = min(m["time"][-1] for m in members)
    t = [tt for tt in members[0]["time"] if tt <= end]
    keys = [k for k in members[0] if all(k in m for m in members)]
    return {k: ([sum(interp(m["time"], m[k], tt) for m in members) / len(members) for tt in t] if k != "time" else t)
            for k in keys}


def compare(run, data_dir, width, cols=None):
    cols = cols if cols is not None else member_columns(run)
    t = cols["time"]
    out = {"run": run, "t": t, "front": cols["front_x"], "front_h": cols.get("front_h_x"), "gauges": {}, "smooth": width,
           "reaches": sorted((float(k[len(REACH_PREFIX):]), cols[k]) for k in cols if k.startswith(REACH_PREFIX))}
    for x in GAUGES:
        h = smooth(t, cols["h_%d" % x], width)
        td, hd, sd = read_data(data_dir, x)
        a_m, a_s = arrival(td, hd), arrival(t, h)
        k_m = max(range(len(hd)), key=lambda i: hd[i])
        k_s = max(range(len(h)), key=lambda i: h[i])
        window = [tt for tt in td if a_m <= tt <= a_m + PASSAGE and tt <= t[-1]]
        rms = math.sqrt(sum((interp(t, h, tt) - interp(td, hd, tt)) ** 2 for tt in window) / len(window)) \
            if window else math.nan
        out["gauges"][x] = {
            "h": h, "data": (td, hd, sd),
            "arrival": (a_m, a_s), "peak": (hd[k_m], h[k_s]), "peak_time": (td[k_m], t[k_s]), "rms": rms,
            "passage": (window_mean(td, hd, a_m, PASSAGE_MEAN), window_mean(t, h, a_s, PASSAGE_MEAN)),
        }
        pressures = read_data_pressures(data_dir, x)
        if pressures and "sigma_%d" % x in cols and not math.isnan(a_s):
            tp, sp, pp = pressures
            out["gauges"][x]["ratio"] = (ratio_means(tp, sp, pp, a_m),
                                         ratio_means(t, cols["sigma_%d" % x], cols["pbed_%d" % x], a_s))
            # what the ratio is made of: the thickness and the effective stress sigma - p_b (Pa)
            out["gauges"][x]["parts"] = (
                (second_means(td, hd, a_m), second_means(tp, [1000.0 * (s_ - p) for s_, p in zip(sp, pp)], a_m)),
                (second_means(t, cols["h_%d" % x], a_s),
                 second_means(t, [s_ - p for s_, p in zip(cols["sigma_%d" % x], cols["pbed_%d" % x])], a_s)))
            out["gauges"][x]["stress"] = ((tp, sp, pp), (smooth(t, [v / 1000.0 for v in cols["sigma_%d" % x]], width),
                                                         smooth(t, [v / 1000.0 for v in cols["pbed_%d" % x]], width)))
    return out


def report(results):
    lines = []
    for r in results:
        lines.append("run %s (to t = %.1f s; model h averaged over %.2f s)" % (r["run"], r["t"][-1], r["smooth"]))
        lines.append("  gauge   arrival (s)            peak h (m)             peak time (s)     RMS h (m)")
        lines.append("          measured model  diff   measured model  diff   measured model")
        for x, g in r["gauges"].items():
            (am, asim), (pm, ps), (tm, ts) = g["arrival"], g["peak"], g["peak_time"]
            lines.append("  x=%-4d  %6.2f  %6.2f %+5.0f%%   %6.3f  %6.3f %+5.0f%%   %6.2f  %6.2f     %.3f" % (
                x, am, asim, 100 * (asim - am) / am, pm, ps, 100 * (ps - pm) / pm, tm, ts, g["rms"]))
        for x, g in r["gauges"].items():
            pm, ps = g["passage"]
            if not math.isnan(ps):
                lines.append("  x=%-4d  mean h over the %g s after arrival: measured %.3f, model %.3f (%+.0f%%)" % (
                    x, PASSAGE_MEAN, pm, ps, 100 * (ps - pm) / pm))
        fronts = [(T, interp(r["t"], r["front"], T)) for T in FRONT_TIMES if T <= r["t"][-1]]
        if fronts:
            lines.append("  front: " + ", ".join("%.1f m at %g s" % (xf, T) for T, xf in fronts))
        if r["front_h"] is not None and fronts:
            lines.append("  front by thickness (front_h_x): " + ", ".join(
                "%.1f m at %g s" % (interp(r["t"], r["front_h"], T), T) for T, _ in fronts))
        if r["reaches"]:
            times = [T for T in REACH_TIMES if T <= r["t"][-1]]
            last, total = r["reaches"][-1][0], r["reaches"][-1][1][0]
            lines.append("  volume upstream of x (share of what was upstream of x = %g at the start) at %s s:" % (
                last, " / ".join("%g" % T for T in times)))
            for x, v in r["reaches"]:
                lines.append("    x < %-5g %s" % (x, " ".join("%.3f" % (interp(r["t"], v, T) / total) for T in times)))
        for x, g in r["gauges"].items():
            if "ratio" in g:
                m, s_ = g["ratio"]
                lines.append("  x=%-4d  p_b/sigma in seconds 1-%d after arrival: measured %s, model %s" % (
                    x, RATIO_SECONDS, " ".join("%.2f" % v for v in m), " ".join("%.2f" % v for v in s_)))
                (hm, em), (hs, es) = g["parts"]
                lines.append("  x=%-4d  h (m) / sigma - p_b (Pa) in those seconds: measured %s, model %s" % (
                    x, " ".join("%.3f/%.0f" % v for v in zip(hm, em)), " ".join("%.3f/%.0f" % v for v in zip(hs, es))))
    return "\n".join(lines)


def plots(results, out_dir, labels):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(out_dir, exist_ok=True)
    for x in GAUGES:
        stress = [r for r in results if "stress" in r["gauges"][x]]
        if stress:  # the thickness above, the basal normal stress and pore pressure below
            fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
        else:
            fig, ax = plt.subplots(figsize=(8, 4))
        td, hd, sd = results[0]["gauges"][x]["data"]
        ax.fill_between(td, [a - b for a, b in zip(hd, sd)], [a + b for a, b in zip(hd, sd)], color="0.85",
                        label="measured, mean +- 1 SD")
        ax.plot(td, hd, color="k", lw=1.5, label="measured, mean")
        for r, label in zip(results, labels):
            ax.plot(r["t"], r["gauges"][x]["h"], lw=1.5, label=label)
        ax.set_ylabel("flow thickness (m)")
        ax.set_title("flow thickness at x = %d m" % x)
        ax.set_xlim(0, max(td[-1], results[0]["t"][-1]))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        if stress:
            (tp, sp, pp), _ = stress[0]["gauges"][x]["stress"]
            bx.plot(tp, sp, color="k", lw=1.3, label="measured normal stress")
            bx.plot(tp, pp, color="k", lw=1.3, ls=":", label="measured pore pressure")
            for k, (r, label) in enumerate(zip(results, labels)):
                if "stress" not in r["gauges"][x]:
                    continue
                _, (sm, pm) = r["gauges"][x]["stress"]
                bx.plot(r["t"], sm, color="C%d" % k, lw=1.3, label="%s: normal stress" % label)
                bx.plot(r["t"], pm, color="C%d" % k, lw=1.3, ls=":", label="%s: pore pressure" % label)
            bx.set_ylabel("basal stress (kPa)")
            bx.set_title("basal normal stress and pore pressure at x = %d m" % x)
            bx.grid(alpha=0.3)
            bx.legend(fontsize=7, ncol=2)
            bx.set_xlabel("time since the gate opened (s)")
        else:
            ax.set_xlabel("time since the gate opened (s)")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "flow_thickness_x%dm.png" % x), dpi=110)
        plt.close(fig)
    if any("ratio" in g for r in results for g in r["gauges"].values()):
        fig, axes = plt.subplots(1, len(GAUGES), figsize=(9, 3.8), sharey=True)
        seconds = [k + 0.5 for k in range(RATIO_SECONDS)]
        for ax, x in zip(axes, GAUGES):
            shown = False
            for r, label in zip(results, labels):
                g = r["gauges"][x]
                if "ratio" not in g:
                    continue
                if not shown:
                    ax.plot(seconds, g["ratio"][0], "ks-", lw=2, label="measured")
                    shown = True
                ax.plot(seconds, g["ratio"][1], "o--", lw=1.2, label=label)
            ax.set_title("x = %d m" % x)
            ax.set_xlabel("second after the arrival")
            ax.set_xticks(seconds)
            ax.set_xticklabels(["%d" % (k + 1) for k in range(RATIO_SECONDS)])
            ax.set_ylim(0, 1.15)
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("basal pore pressure / normal stress")
        axes[-1].legend(fontsize=7)
        fig.suptitle("basal pore-pressure ratio, one-second means after each one's arrival")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "pore_pressure_ratio.png"), dpi=110)
        plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 4))
    for r, label in zip(results, labels):
        ax.plot(r["t"], r["front"], lw=1.5, label=label)
    ax.set_xlabel("time since the gate opened (s)")
    ax.set_ylabel("front position x (m)")
    ax.set_title("flow front")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "front_position.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--data", default=DEFAULT_DATA)
    ap.add_argument("--plots")
    ap.add_argument("--labels")
    ap.add_argument("--smooth", type=float, default=0.25, help="moving-average window for the model (s)")
    ap.add_argument("--peaks-at", nargs="+", type=int, metavar="X",
                    help="--check the peak thickness at these gauges only (a run that ends before a "
                         "gauge's passage does); arrivals are checked at every gauge")
    ap.add_argument("--ensemble", action="store_true",
                    help="the runs are members of one ensemble: compare the mean of their series")
    ap.add_argument("--check", nargs=2, type=float, metavar=("ARRIVAL", "PEAK"),
                    help="exit 1 unless every arrival time and peak thickness is within these relative errors")
    args = ap.parse_args()
    if args.ensemble:
        name = "ensemble mean of %d runs (%s)" % (len(args.runs), ", ".join(args.runs))
        results = [compare(name, args.data, args.smooth, ensemble_columns(args.runs))]
        labels = args.labels.split(",") if args.labels else ["ensemble mean of %d runs" % len(args.runs)]
    else:
        results = [compare(r, args.data, args.smooth) for r in args.runs]
        labels = args.labels.split(",") if args.labels else [os.path.basename(os.path.normpath(r)) for r in args.runs]
    if len(labels) != len(results):
        fail("--labels needs one label per run")
    text = report(results)
    print(text)
    if args.plots:
        plots(results, args.plots, labels)
        with open(os.path.join(args.plots, "comparison.txt"), "w") as f:
            f.write(text + "\n")
        print("plots and comparison.txt in " + args.plots)
    if args.check:
        bad = []
        for r in results:
            for x, g in r["gauges"].items():
                checks = [("arrival", g["arrival"], args.check[0])]
                if args.peaks_at is None or x in args.peaks_at:
                    checks.append(("peak", g["peak"], args.check[1]))
                for what, (m, s_), limit in checks:
                    err = (s_ - m) / m
                    if not abs(err) <= limit:
                        bad.append("%s x = %d m: %s off by %+.0f %% (limit %.0f %%)" % (r["run"], x, what, 100 * err, 100 * limit))
        for b in bad:
            print("FAIL: " + b)
        if bad:
            sys.exit(1)
        where = "" if args.peaks_at is None else " (at x = %s m)" % ", ".join(str(x) for x in args.peaks_at)
        print("all arrival times within %.0f %% and peak thicknesses%s within %.0f %%" % (
            100 * args.check[0], where, 100 * args.check[1]))


if __name__ == "__main__":
    main()
