#!/usr/bin/python3
"""Plots the CSV of bench_scaling_3d: time per particle-step against N (log x), one line
per particle order (process CPU time of the fastest block; wall clock faint beside it, the
two agree on an idle machine), with the +30 % band above the lattice order's fastest size,
and bytes per particle (peak RSS / N) in a second panel.

Run: /usr/bin/python3 bench/plot_scaling.py SCALING.csv [OUT.png]
(default OUT: docs/figures/scaling_n.png). numpy and matplotlib only.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {"lattice": ("o-", "C0"), "shuffled": ("s--", "C3"), "morton": ("^-.", "C2"),
         "cells": ("v:", "C1")}
LABEL = {
    "lattice": "lattice order (neighbours close in memory)",
    "shuffled": "shuffled order (random insertion)",
    "morton": "shuffled, then Morton-sorted",
    "cells": "shuffled, then sorted as scenario runs sort (cells of edge R)",
}


def read(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["order"], []).append(r)
    out = {}
    for order, rs in rows.items():
        rs.sort(key=lambda r: int(r["n"]))
        out[order] = {k: np.array([float(r[k]) for r in rs]) for k in rs[0] if k != "order"}
    return out


def main():
    src = sys.argv[1]
    here = os.path.dirname(os.path.abspath(__file__))
    dst = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "docs", "figures",
                                                              "scaling_n.png")
    data = read(src)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.0, 7.0), sharex=True,
                                 gridspec_kw={"height_ratios": [3, 2]})
    for order, d in data.items():
        style, color = STYLE.get(order, ("x-", "k"))
        ax.plot(d["n"], d["cpu_ns_per_particle_step"], style, color=color,
                label=LABEL.get(order, order))
        ax.plot(d["n"], d["ns_per_particle_step"], style, color=color, alpha=0.3, lw=0.8,
                ms=3)
        bx.plot(d["n"], d["bytes_per_particle"], style, color=color, label="peak RSS / N")
        bx.plot(d["n"], d["net_bytes_per_particle"], style, color=color, alpha=0.4,
                label="(peak RSS - RSS before the scene) / N")
    ref = data.get("lattice") or next(iter(data.values()))
    lo = ref["cpu_ns_per_particle_step"].min()
    ax.axhspan(lo, 1.3 * lo, color="0.85", zorder=0, label="target: within +30 %")
    ax.set_ylabel("CPU time per particle-step [ns]\n(faint: wall clock)")
    ax.set_ylim(0, None)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    threads = int(ref["threads"][0])
    rounds = int(ref["rounds"][0]) if "rounds" in ref else 1
    best = "fastest timed block" + (f" of {rounds} rounds" if rounds > 1 else "")
    ax.set_title(f"Dense FCC box with conduction, {threads} thread(s), {best}", fontsize=10)
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel("particles N")
    bx.set_ylabel("bytes per particle")
    bx.grid(True, which="both", alpha=0.3)
    handles, labels = bx.get_legend_handles_labels()
    bx.legend(handles[:2], labels[:2], fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(dst)), exist_ok=True)
    fig.savefig(dst, dpi=120)
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
