#!/usr/bin/python3
"""The side-by-side figure of a tdem study (the three systems of MODEL.md §6).

    /usr/bin/python3 scripts/plot_study.py STUDY_DIR [--out DIR]

Reads STUDY_DIR/comparison.json and, for each system, its run folder's probes.csv (and
summary.json, for when relaxation began), and writes STUDY_DIR/figures/ (or --out)
systems_side_by_side.png: one panel per system with the probe temperature rises against
log time since relaxation began and their fitted A ln t + B lines (same axes for all), and
below them bars of each system's peak temperature and of the probes' half-rise times.

A system whose probes.csv is missing gets an empty panel with a note. Exit status: 0 when
the figure was written, 1 when comparison.json or a probes.csv could not be read, 2 when
STUDY_DIR or its comparison.json does not exist. See docs/OUTPUTS_PLOTS.md.
"""
import argparse
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402  (sets the Agg backend)
from plot_run import InputProblem, log, number  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load_system(study_dir, system):
    """(ProbeRises or None, a note when it is None, the initial probe temperature [K])."""
    run_dir = os.path.join(study_dir, str(system.get("run_dir", "")))
    if not system.get("run_dir") or not os.path.isfile(os.path.join(run_dir, "probes.csv")):
        return None, f"no probes.csv in {system.get('run_dir', '(no run_dir)')}", math.nan
    summary = plot_run.read_summary(run_dir)
    rises = plot_run.ProbeRises(run_dir, summary, fits=system.get("probes"))
    table = plot_run.read_csv(os.path.join(run_dir, "probes.csv"), text_columns=("stage",))
    first = [table[n][0] for n in rises.names if len(table[n]) and math.isfinite(table[n][0])]
    return rises, None, (min(first) if first else math.nan)


def figure(study_dir, out_dir):
    comparison = plot_run.read_json(os.path.join(study_dir, "comparison.json"))
    systems = comparison.get("systems") if isinstance(comparison, dict) else None
    if not systems:
        raise InputProblem(f"{study_dir}/comparison.json: no 'systems'")
    failed = False
    loaded = []
    for s in systems:
        try:
            loaded.append(load_system(study_dir, s))
        except (InputProblem, OSError, ValueError, KeyError, IndexError) as e:
            log(f"system {s.get('name')}: {e}")
            loaded.append((None, f"cannot read: {e}", math.nan))
            failed = True
    n = len(systems)
    fig = plt.figure(figsize=(max(4.6 * n, 10), 9.5), layout="constrained")
    grid = fig.add_gridspec(2, 1, height_ratios=[1.25, 1])
    top = grid[0].subgridspec(1, n)
    bottom = grid[1].subgridspec(1, 2, width_ratios=[1, 1.6])
    axes = []
    for k, (s, (rises, note, _)) in enumerate(zip(systems, loaded)):
        ax = fig.add_subplot(top[0, k], sharex=axes[0] if axes else None,
                             sharey=axes[0] if axes else None)
        axes.append(ax)
        if rises is not None and len(rises.times):
            plot_run.draw_probe_rises(ax, rises, legend=True, small=True)
            ax.set_xlabel(rises.xlabel, fontsize=9)
        else:
            ax.set_xscale("log")
            ax.text(0.5, 0.5, note or "no samples", transform=ax.transAxes, ha="center",
                    va="center", fontsize=9, color="0.4", wrap=True)
        phi, z = number(s.get("solid_fraction")), number(s.get("coordination"))
        ax.set_title(f"{s.get('name', f'system {k + 1}')}\n"
                     f"solid fraction {phi:.3f}, coordination {z:.2f}", fontsize=10)
        if k == 0:
            ax.set_ylabel("probe temperature rise \u0394T [K]")
        else:
            ax.tick_params(labelleft=False)

    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    names = [s.get("name", f"system {k + 1}") for k, s in enumerate(systems)]
    # peak temperature, bars rising from the initial temperature where it is known
    axp = fig.add_subplot(bottom[0, 0])
    peaks = np.array([number(s.get("peak_temperature_K")) for s in systems])
    initial = np.array([t0 for _, _, t0 in loaded])
    base = np.nanmin(initial) if np.isfinite(initial).any() else 0.0
    x = np.arange(n)
    axp.bar(x, np.nan_to_num(peaks - base), bottom=base, color=[colors[k % len(colors)]
                                                                 for k in range(n)])
    for k, s in enumerate(systems):
        q = number(s.get("heat_generated_J"))
        label = f"{peaks[k]:.1f} K" if math.isfinite(peaks[k]) else "n/a"
        if math.isfinite(q):
            label += f"\nQ = {q:.3g} J"
        y = peaks[k] if math.isfinite(peaks[k]) else base
        axp.annotate(label, (k, y), xytext=(0, 3), textcoords="offset points", ha="center",
                     va="bottom", fontsize=8)
    top_y = np.nanmax(peaks) if np.isfinite(peaks).any() else base + 1
    axp.set_ylim(base - 0.02 * (top_y - base + 1e-9), top_y + 0.25 * (top_y - base + 1e-9))
    axp.set_xticks(x, names, fontsize=8, rotation=10)
    axp.set_ylabel("peak temperature [K]")
    axp.set_title("Peak temperature (Q: heat generated)" if base <= 0 else
                  f"Peak temperature, bars from the initial {base:.4g} K\n"
                  "(Q: heat generated)", fontsize=10)
    axp.grid(True, axis="y", alpha=0.25)

    # half-rise times, grouped by probe
    axt = fig.add_subplot(bottom[0, 1])
    probes = []
    for s in systems:
        for p in s.get("probes") or []:
            if p.get("name") not in probes:
                probes.append(p.get("name"))
    width = 0.8 / max(n, 1)
    any_bar = False
    for k, s in enumerate(systems):
        by_name = {p.get("name"): number(p.get("t_half_s")) for p in s.get("probes") or []}
        th = np.array([by_name.get(p, math.nan) for p in probes])
        ok = np.isfinite(th) & (th > 0)
        any_bar |= bool(ok.any())
        pos = np.arange(len(probes)) + (k - (n - 1) / 2) * width
        axt.bar(pos[ok], th[ok], width=width * 0.95, color=colors[k % len(colors)],
                label=names[k])
    if any_bar:  # log scale; the bars start a factor 3 below the shortest time
        axt.set_yscale("log")
        lows = [number(p.get("t_half_s")) for s in systems for p in s.get("probes") or []]
        lows = [t for t in lows if math.isfinite(t) and t > 0]
        axt.set_ylim(min(lows) / 3, max(lows) * 2)
    axt.set_xticks(np.arange(len(probes)), probes, fontsize=8)
    axt.set_ylabel("half-rise time t\u00bd [s]")
    axt.set_title("Time for each probe to reach half its final rise", fontsize=10)
    axt.legend(fontsize=8)
    axt.grid(True, axis="y", which="both", alpha=0.25)
    fig.suptitle("Systems side by side: probe temperature rises after the impact")
    plot_run.save(fig, out_dir, "systems_side_by_side.png")
    return failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study_dir", help="a tdem study folder (holds comparison.json)")
    ap.add_argument("--out", help="where to write the figure (default STUDY_DIR/figures)")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.study_dir):
        print(f"plot_study.py: error: study folder '{a.study_dir}' does not exist",
              file=sys.stderr)
        return 2
    if not os.path.isfile(os.path.join(a.study_dir, "comparison.json")):
        print(f"plot_study.py: error: no comparison.json in '{a.study_dir}'", file=sys.stderr)
        return 2
    try:
        failed = figure(a.study_dir, a.out or os.path.join(a.study_dir, "figures"))
    except (InputProblem, OSError, ValueError, KeyError, IndexError, TypeError) as e:
        plt.close("all")
        log(f"FAILED systems_side_by_side.png: {e}")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
