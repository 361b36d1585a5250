#!/usr/bin/python3
"""Figures of one tdem run folder.

    /usr/bin/python3 scripts/plot_run.py RUN_DIR [--out DIR] [--snapshots 0,3,5]

Reads RUN_DIR/probes.csv, summary.json, snapshot_*.csv and energy.csv and writes into
RUN_DIR/figures/ (or --out):

  probe_temperatures.png  probe temperature rise against log time since the fitted stage
                          (relaxation) began, with each probe's fitted dT = A ln t + B over
                          its window and its half-rise time
  temperature_map.png     particles coloured by temperature at up to 4 snapshot times
                          (2D: the disks; 3D: the spheres cut by the mid plane y = const)
  energy.png              the energy ledger against time and its closure error

A figure whose input file is missing is skipped with a message. Exit status: 0 when every
figure whose inputs exist was written, 1 when an input could not be read, 2 when RUN_DIR
does not exist or the arguments are wrong. Needs only Debian's python3-matplotlib and
python3-numpy. See docs/OUTPUTS_PLOTS.md.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

# The energy ledger's accounts (energy.csv columns, docs/INPUT.md); the last three break
# another account down by cause and are drawn dashed.
LEDGER_ACCOUNTS = ["kinetic", "rotational", "elastic", "gravitational", "hammer_kinetic",
                   "wall_work", "heat_particles", "heat_walls", "heat_thermostats",
                   "dissipated"]
LEDGER_BREAKDOWN = ["friction_heat", "damping_heat", "mindlin_work"]
RELAX_KINDS = ("relax", "relaxation")


class InputProblem(Exception):
    """An input file exists but cannot be used."""


def log(msg):
    print(f"plot: {msg}", flush=True)


# ----------------------------------------------------------------------------------------
# Reading


def to_float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def read_csv(path, text_columns=()):
    """A CSV file with a header as {column: numpy array (float) or list (text columns)}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise InputProblem(f"{path}: empty file (no header)")
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if r]
    table = {}
    for j, name in enumerate(header):
        col = [r[j].strip() if j < len(r) else "" for r in body]
        table[name] = col if name in text_columns else np.array([to_float(v) for v in col])
    table["__columns__"] = header
    return table


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputProblem(f"{path}: {e}") from e


def read_summary(run_dir):
    """summary.json as a dict, or {} when it is missing."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return {}
    s = read_json(path)
    return s if isinstance(s, dict) else {}


def number(x, default=math.nan):
    return default if x is None else to_float(x)


def fit_window(probe):
    """The (t0, t1) [s] of a probe's fit ("fit_window" in summary.json), or None."""
    w = probe.get("fit_window")
    if isinstance(w, (list, tuple)) and len(w) == 2:
        return number(w[0]), number(w[1])
    return None


class ProbeRises:
    """Probe temperature rises as tdem fits them (src/tdem/io/probe_recorder.hpp).

    The series is the rows of the fitted stage: the probes' "fit_stage" in summary.json,
    else the first stage of kind relax, else a stage whose label holds "relax"; without
    one, every row. times: t [s] since that stage began (its start_time in summary.json;
    since the run began for every row), only t > 0. rises: {probe: dT [K]}, dT = T minus the
    probe's "initial_temperature" in summary.json, else minus its first sample of the
    series. fits: {probe: its summary.json entry, updated by `fits`}.
    """

    def __init__(self, run_dir, summary=None, fits=None):
        path = os.path.join(run_dir, "probes.csv")
        table = read_csv(path, text_columns=("stage",))
        columns = table["__columns__"]
        if "time" not in table:
            raise InputProblem(f"{path}: no 'time' column (header: {','.join(columns)})")
        self.names = [c for c in columns if c not in ("stage", "time")]
        if not self.names:
            raise InputProblem(f"{path}: no probe columns")
        summary = summary or {}
        stages = [st for st in summary.get("stages") or [] if isinstance(st, dict)]
        self.fits = {}
        for p in summary.get("probes") or []:
            if isinstance(p, dict) and "name" in p:
                self.fits[p["name"]] = dict(p)
        for p in fits or []:
            if isinstance(p, dict) and "name" in p:
                self.fits.setdefault(p["name"], {}).update(p)
        time = table["time"]
        labels = table.get("stage", [""] * len(time))
        stage = self._fitted_stage(stages, labels)
        if stage is not None:
            mask = np.array([s == stage for s in labels], dtype=bool)
            first = int(np.argmax(mask))
            t_start = next((number(st.get("start_time")) for st in stages
                            if st.get("name") == stage), math.nan)
            t_first = np.nanmin(time[mask])
            if not math.isfinite(t_start):  # no summary: the sample before the stage
                t_start = time[first - 1] if first > 0 else t_first
            # probes.csv holds simulated time; tolerate a file with stage time instead
            offset = t_start if t_first >= t_start - 1e-12 * max(1.0, abs(t_start)) else 0.0
            self.xlabel = f"time since the {stage} stage began, t [s]"
        else:
            mask = np.ones(len(time), dtype=bool)
            offset = 0.0
            self.xlabel = "time since the run began, t [s]"
        self.stage = stage
        t = time[mask] - offset
        # t > 0 only; the stage's first sample sits at t = 0 up to round-off of the offset
        finite_t = t[np.isfinite(t)]
        keep = t > (1e-9 * np.abs(finite_t).max() if len(finite_t) else 0.0)
        self.times = t[keep]
        self.rises = {}
        for name in self.names:
            series = table[name][mask]
            finite = series[np.isfinite(series)]
            base = number(self.fits.get(name, {}).get("initial_temperature"),
                          finite[0] if len(finite) else math.nan)
            if not math.isfinite(base):
                base = finite[0] if len(finite) else math.nan
            self.rises[name] = series[keep] - base

    def _fitted_stage(self, stages, labels):
        present = set(labels)
        for p in self.fits.values():
            if p.get("fit_stage") in present:
                return p["fit_stage"]
        if self.fits and all(p.get("fit_stage") == "" for p in self.fits.values()):
            return None  # fitted over the whole run
        for st in stages:
            if st.get("kind") in RELAX_KINDS and st.get("name") in present:
                return st["name"]
        return next((s for s in labels if "relax" in s.lower()), None)


def half_rise_time(t, y):
    """First time the rise reaches half its final value (linear interpolation) [s]."""
    if len(y) == 0 or not np.isfinite(y[-1]) or y[-1] == 0:
        return math.nan
    target = 0.5 * y[-1]
    for k in range(len(y)):
        if (y[k] - target) * np.sign(y[-1]) >= 0:
            if k == 0:
                return t[0]
            f = (target - y[k - 1]) / (y[k] - y[k - 1])
            return t[k - 1] + f * (t[k] - t[k - 1])
    return math.nan


def draw_probe_rises(ax, rises, legend=True, small=False):
    """Probe rises and their log fits on a log-time axis; returns nothing."""
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    t = rises.times
    for j, name in enumerate(rises.names):
        c = colors[j % len(colors)]
        y = rises.rises[name]
        ax.plot(t, y, "o-", color=c, ms=2.5 if small else 3.5, lw=1.0, label=name)
        fit = rises.fits.get(name, {})
        th = number(fit.get("t_half_s"))
        if not math.isfinite(th):
            th = half_rise_time(t, y)
        if math.isfinite(th) and th > 0 and len(t):
            ax.plot([th], [np.interp(th, t, y)], "v", color=c, ms=7, mec="k", mew=0.6,
                    zorder=5, label=None)
        if not fit:
            continue
        a, b, r2 = number(fit.get("A")), number(fit.get("B")), number(fit.get("R2"))
        if not (math.isfinite(a) and math.isfinite(b)):
            ax.plot([], [], "--", color=c, label="  fit: n/a")
            continue
        w = fit_window(fit)
        t0, t1 = w if w else (t.min() if len(t) else 1.0, t.max() if len(t) else 10.0)
        if not (math.isfinite(t0) and t0 > 0):
            t0 = t.min() if len(t) else 1e-3
        if not math.isfinite(t1) or t1 <= t0:
            t1 = t.max() if len(t) else 10 * t0
        tt = np.geomspace(t0, t1, 50)
        r2s = f"{r2:.4f}" if math.isfinite(r2) else "n/a"
        ax.plot(tt, a * np.log(tt) + b, "--", color=c, lw=1.8, alpha=0.9,
                label=f"  fit {a:.3g} ln t {'+' if b >= 0 else '-'} {abs(b):.3g} K, "
                      f"R\u00b2 = {r2s}")
    ax.set_xscale("log")
    ax.grid(True, which="both", alpha=0.25)
    if legend:
        ax.plot([], [], "v", color="0.5", mec="k", mew=0.6, label="t\u00bd (half the final rise)")
        ax.legend(fontsize=7 if small else 8, loc="upper left")


# ----------------------------------------------------------------------------------------
# Figures


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    target = os.path.join(out_dir, name)
    tmp = os.path.join(out_dir, f".{name}.tmp")
    fig.savefig(tmp, dpi=150, format="png")
    plt.close(fig)
    os.replace(tmp, target)
    log(f"wrote {target}")


def figure_probes(run_dir, out_dir, summary):
    if not os.path.isfile(os.path.join(run_dir, "probes.csv")):
        return "no probes.csv"
    rises = ProbeRises(run_dir, summary)
    if len(rises.times) == 0:
        raise InputProblem(f"{run_dir}/probes.csv: no samples with t > 0")
    fig, ax = plt.subplots(figsize=(8, 5.2))
    draw_probe_rises(ax, rises)
    ax.set_xlabel(rises.xlabel)
    ax.set_ylabel("probe temperature rise \u0394T [K]")
    ax.set_title("Probe temperatures and log-law fits  \u0394T = A ln t + B  (t in s)")
    fig.tight_layout()
    save(fig, out_dir, "probe_temperatures.png")
    return None


def snapshot_time(summary, filename):
    for s in summary.get("snapshots") or []:
        if isinstance(s, dict) and s.get("file") == filename:
            return number(s.get("time"))
    return math.nan


def format_time(t):
    if not math.isfinite(t):
        return "t = ?"
    if t == 0:
        return "t = 0 s"
    if abs(t) < 1e-3:
        return f"t = {t * 1e6:.4g} \u00b5s"
    if abs(t) < 1:
        return f"t = {t * 1e3:.4g} ms"
    if abs(t) < 600:
        return f"t = {t:.4g} s"
    if abs(t) < 7200:
        return f"t = {t / 60:.4g} min"
    return f"t = {t / 3600:.4g} h"


def snapshot_disks(table, path):
    """(horizontal, vertical, radius, temperature) arrays [m, m, m, K] of what to draw, and
    the axis names: the disks in 2D, the cut of the spheres by the plane y = mid in 3D."""
    for c in ("x", "y", "radius", "temperature"):
        if c not in table:
            raise InputProblem(f"{path}: no '{c}' column")
    x, y, r, temp = table["x"], table["y"], table["radius"], table["temperature"]
    if "z" not in table:
        return x, y, r, temp, ("x", "y")
    z = table["z"]
    mid = 0.5 * (np.nanmin(y - r) + np.nanmax(y + r))
    dy = y - mid
    cut = np.abs(dy) < r
    section = np.sqrt(np.maximum(r[cut] ** 2 - dy[cut] ** 2, 0.0))
    return x[cut], z[cut], section, temp[cut], ("x", "z")


def figure_temperature_map(run_dir, out_dir, summary, choose=None):
    files = sorted(glob.glob(os.path.join(run_dir, "snapshot_*.csv")))
    if not files:
        return "no snapshot_*.csv"
    if choose:
        picked = [files[k] for k in choose if -len(files) <= k < len(files)]
        if not picked:
            raise InputProblem(f"--snapshots {choose}: only {len(files)} snapshots")
    else:
        n = min(4, len(files))
        picked = [files[k] for k in sorted(set(np.linspace(0, len(files) - 1, n).round()
                                                  .astype(int)))]
    panels = []
    for path in picked:
        table = read_csv(path, text_columns=("material",))
        h, v, r, temp, axes = snapshot_disks(table, path)
        panels.append((os.path.basename(path), h, v, r, temp, axes))
    temps = np.concatenate([p[4] for p in panels])
    temps = temps[np.isfinite(temps)]
    lo, hi = (temps.min(), temps.max()) if len(temps) else (0.0, 1.0)
    # a few hot particles (a hot spot, a heated particle that lost its contacts) would
    # squeeze everything else into one colour: the scale ends at the 99.5th percentile
    # and the colour bar's arrow stands for the hotter ones
    extend = "neither"
    if len(temps):
        top = float(np.percentile(temps, 99.5))
        if lo < top < hi:
            hi, extend = top, "max"
    if hi - lo < 1e-9 * max(1.0, abs(hi)):
        lo, hi = lo - 0.5, hi + 0.5
    norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi)
    extent = max((np.nanmax(np.abs(np.concatenate([p[1], p[2]]))) for p in panels
                  if len(p[1])), default=1.0)
    scale, unit = (1e3, "mm") if extent < 0.5 else (1.0, "m")
    dim3 = panels[0][5] == ("x", "z")
    # one set of limits for all panels (they share axes): the union of what they draw
    drawn = [p for p in panels if len(p[1])]
    if drawn:
        h_all = np.concatenate([p[1] for p in drawn])
        v_all = np.concatenate([p[2] for p in drawn])
        r_all = np.concatenate([p[3] for p in drawn])
        xlim = (np.nanmin(h_all - r_all) * scale, np.nanmax(h_all + r_all) * scale)
        ylim = (np.nanmin(v_all - r_all) * scale, np.nanmax(v_all + r_all) * scale)
    else:
        xlim, ylim = (0.0, 1.0), (0.0, 1.0)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0]) if xlim[1] > xlim[0] else 1.0
    width = 4.0 if len(panels) > 1 else 6.0
    fig, axs = plt.subplots(1, len(panels), squeeze=False, sharex=True, sharey=True,
                            figsize=(width * len(panels) + 1.4,
                                     min(max(width * aspect, 2.0), 9.0) + 1.6),
                            layout="constrained")
    coll = None
    for ax, (name, h, v, r, temp, axes) in zip(axs[0], panels):
        if len(h):
            coll = EllipseCollection(2 * r * scale, 2 * r * scale, np.zeros_like(r), units="xy",
                                     offsets=np.column_stack([h, v]) * scale,
                                     offset_transform=ax.transData, cmap="inferno", norm=norm,
                                     edgecolors="0.3", linewidths=0.15)
            coll.set_array(np.ma.masked_invalid(temp))
            ax.add_collection(coll)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
        ax.set_title(f"{format_time(snapshot_time(summary, name))}\n{name}", fontsize=9)
        ax.set_xlabel(f"{axes[0]} [{unit}]")
    axs[0][0].set_ylabel(f"{panels[0][5][1]} [{unit}]")
    title = "Particle temperatures"
    if dim3:
        title += " (3D: spheres cut by the mid plane y = const, true section radii)"
    fig.suptitle(title)
    if coll is None:
        coll = matplotlib.cm.ScalarMappable(norm=norm, cmap="inferno")
    bar = fig.colorbar(coll, ax=axs[0].tolist(), label="temperature T [K]", shrink=0.95,
                       extend=extend)
    bar.formatter = matplotlib.ticker.ScalarFormatter(useOffset=False)  # 300.02, not +3e2
    bar.update_ticks()
    save(fig, out_dir, "temperature_map.png")
    return None


def figure_energy(run_dir, out_dir, summary):
    path = os.path.join(run_dir, "energy.csv")
    if not os.path.isfile(path):
        return "no energy.csv"
    table = read_csv(path)
    if "time" not in table:
        raise InputProblem(f"{path}: no 'time' column")
    t = table["time"]
    if len(t) == 0:
        raise InputProblem(f"{path}: no rows")
    positive = t[t > 0]
    logx = len(positive) > 1 and positive.max() / positive.min() > 1e4
    fig, (ax, ax_err) = plt.subplots(2, 1, figsize=(9, 6.8), sharex=True,
                                     gridspec_kw={"height_ratios": [3, 1.2]})
    zero = []
    for name in LEDGER_ACCOUNTS + LEDGER_BREAKDOWN:
        if name not in table:
            continue
        y = table[name]
        if np.all(np.nan_to_num(y) == 0):
            zero.append(name)
            continue
        style = "--" if name in LEDGER_BREAKDOWN else "-"
        ax.plot(t, y, style, lw=1.3, label=name.replace("_", " "))
    if "total" in table:
        ax.plot(t, table["total"], "k-", lw=2.2, label="total")
    ax.set_ylabel("energy [J]")
    title = "Energy ledger"
    if zero:
        title += f"  (all zero, not drawn: {', '.join(zero)})"
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, ncol=2, loc="best")
    err = table.get("closure_error")
    if err is None and "total" in table:
        err = table["total"] - table["total"][0]
    if err is not None:
        ax_err.plot(t, err, "r-", lw=1.2)
    ax_err.set_ylabel("closure error [J]")
    ax_err.set_xlabel("simulated time [s]" + (" (log scale, t > 0)" if logx else ""))
    for a in (ax, ax_err):
        a.grid(True, alpha=0.25)
        if logx:
            a.set_xscale("log")
    for st in summary.get("stages") or []:
        t0 = number(st.get("start_time"))
        if math.isfinite(t0) and (t0 > 0 or not logx):
            for a in (ax, ax_err):
                a.axvline(t0, color="0.5", lw=0.8, ls=":")
            ax.annotate(st.get("name", ""), (t0, 0.0), xycoords=("data", "axes fraction"),
                        xytext=(3, 4), textcoords="offset points", fontsize=8, color="0.35")
    fig.tight_layout()
    save(fig, out_dir, "energy.png")
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", help="a tdem run folder (tdem run --out DIR)")
    ap.add_argument("--out", help="where to write the figures (default RUN_DIR/figures)")
    ap.add_argument("--snapshots", help="snapshot indices for temperature_map.png, e.g. 0,2,5 "
                                        "(default: up to 4 spread over the run)")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.run_dir):
        print(f"plot_run.py: error: run folder '{a.run_dir}' does not exist", file=sys.stderr)
        return 2
    choose = None
    if a.snapshots:
        try:
            choose = [int(s) for s in a.snapshots.split(",") if s.strip()]
        except ValueError:
            print(f"plot_run.py: error: --snapshots '{a.snapshots}' is not a list of integers",
                  file=sys.stderr)
            return 2
    out_dir = a.out or os.path.join(a.run_dir, "figures")
    failed = False
    try:
        summary = read_summary(a.run_dir)
    except InputProblem as e:
        log(f"cannot read summary.json ({e}); going on without it")
        summary, failed = {}, True
    jobs = [("probe_temperatures.png", lambda: figure_probes(a.run_dir, out_dir, summary)),
            ("temperature_map.png",
             lambda: figure_temperature_map(a.run_dir, out_dir, summary, choose)),
            ("energy.png", lambda: figure_energy(a.run_dir, out_dir, summary))]
    for name, job in jobs:
        try:
            why = job()
            if why:
                log(f"skipped {name}: {why} in {a.run_dir}")
        except (InputProblem, OSError, KeyError, ValueError, IndexError) as e:
            plt.close("all")
            log(f"FAILED {name}: {e}")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
