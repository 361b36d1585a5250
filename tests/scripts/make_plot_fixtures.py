#!/usr/bin/python3
"""Writes small synthetic run and study folders for the plot-script tests.

    make_plot_fixtures.py run DIR [--dim 2|3] [--no-energy] [--no-snapshots]
    make_plot_fixtures.py study DIR

The data imitate a tdem run (fill, impact, relaxation; probes warming as A ln t + B at late
times) in the formats documented in docs/INPUT.md and docs/OUTPUTS_PLOTS.md. Standard
library only, so that it runs wherever python3 does.
"""
import argparse
import json
import math
import os
import random

LEDGER = ["kinetic", "rotational", "elastic", "gravitational", "hammer_kinetic", "wall_work",
          "heat_particles", "heat_walls", "heat_thermostats", "dissipated", "friction_heat",
          "damping_heat", "mindlin_work"]


def rise(t, amplitude, tau):
    """A probe's rise [K] at t [s] since relaxation began: ~ amplitude ln(t/tau) late."""
    return amplitude * math.log1p(t / tau)


def fit(ts, ys):
    xs = [math.log(t) for t in ts]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    a = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    b = my - a * mx
    ss_res = sum((y - (a * x + b)) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    return a, b, 1.0 - ss_res / ss_tot


def write_run(out, dim=2, energy=True, snapshots=True, scale=1.0, radius=0.5e-3, seed=1,
              slowness=1.0):
    os.makedirs(out, exist_ok=True)
    rng = random.Random(seed)
    t_fill, t_impact, t_relax = 0.02, 0.023, 3600.0
    stages = [
        {"name": "fill", "kind": "fill", "start_time": 0.0, "end_time": t_fill},
        {"name": "impact", "kind": "impact", "start_time": t_fill, "end_time": t_impact},
        {"name": "relax", "kind": "relax", "start_time": t_impact,
         "end_time": t_impact + t_relax},
    ]
    probes = [("P1 (r = 2 mm)", [0.0, 0.004, 0.0][:dim], 1.8 * scale, 4.0 * slowness),
              ("P2 (r = 5 mm)", [0.0, 0.007, 0.0][:dim], 1.2 * scale, 25.0 * slowness),
              ("P3 (r = 9 mm)", [0.0, 0.011, 0.0][:dim], 0.7 * scale, 120.0 * slowness)]
    base = [300.0, 300.0, 300.0]
    impact_end = [1.5 * scale, 0.3 * scale, 0.02 * scale]  # warming during the impact
    rows = []
    for k in range(11):  # impact: linear grid
        t = t_fill + (t_impact - t_fill) * k / 10
        rows.append(("impact", t, [b + e * k / 10 for b, e in zip(base, impact_end)]))
    window = (30.0, 3600.0)
    rel = [0.01 * 10 ** (k / 8) for k in range(int(8 * math.log10(t_relax / 0.01)) + 1)]
    rel.append(t_relax)
    fitted = []
    series = []
    for j, (name, pos, amp, tau) in enumerate(probes):
        ys = [rise(t, amp, tau) - rise(rel[0], amp, tau) for t in rel]  # since the first row
        series.append(ys)
        inside = [(t, y) for t, y in zip(rel, ys) if window[0] <= t <= window[1]]
        a, b, r2 = fit([t for t, _ in inside], [y for _, y in inside])
        half = next(t for t, y in zip(rel, ys) if y >= 0.5 * ys[-1])
        fitted.append({"name": name, "kind": "point", "position": pos, "members": 1,
                       "fit_stage": "relax", "fit_window": list(window), "A": a, "B": b,
                       "R2": r2, "n": len(inside), "t_half_s": half,
                       "initial_temperature": base[j] + impact_end[j], "final_rise": ys[-1]})
    start = [b + e for b, e in zip(base, impact_end)]
    for i, t in enumerate(rel):
        rows.append(("relax", t_impact + t, [s + series[j][i] for j, s in enumerate(start)]))
    with open(os.path.join(out, "probes.csv"), "w") as f:
        f.write("stage,time," + ",".join(p[0] for p in probes) + "\n")
        for stage, t, temps in rows:
            f.write(f"{stage},{t!r}," + ",".join(f"{x:.10g}" for x in temps) + "\n")

    snaps = []
    if snapshots:
        # a bed of particles on a square lattice with jitter; hot spot under the hammer
        # 2D: x across, y up; 3D: x, y across (7 rows, the middle one on y = 0), z up
        nx, ny, nz = (14, 10, 1) if dim == 2 else (10, 7, 8)
        pts = []
        for ix in range(nx):
            for iy in range(ny):
                for iz in range(nz):
                    r = radius * (0.8 + 0.4 * rng.random())
                    x = (ix - nx / 2 + 0.5) * 2.1 * radius + rng.uniform(-1, 1) * 0.05 * radius
                    if dim == 2:
                        y, z = (iy + 0.5) * 2.1 * radius, 0.0
                    else:
                        y = (iy - ny // 2) * 2.1 * radius + rng.uniform(-1, 1) * 0.2 * radius
                        z = (iz + 0.5) * 2.1 * radius
                    pts.append((x, y, z, r))
        times = [0.0, t_fill, t_impact, t_impact + 10.0, t_impact + 600.0, t_impact + t_relax]
        top = (ny if dim == 2 else nz) * 2.1 * radius
        for k, t in enumerate(times):
            name = f"snapshot_{k:06d}.csv"
            spread = 1e-9 + 1e-3 * math.sqrt(max(t - t_impact, 0.0) + 1e-6)
            amp = 0.0 if t < t_impact else 40.0 * scale / (1.0 + (t - t_impact) / 60.0)
            with open(os.path.join(out, name), "w") as f:
                if dim == 2:
                    f.write("id,x,y,vx,vy,w,radius,temperature,heat_rate,material\n")
                else:
                    f.write("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,temperature,heat_rate,"
                            "material\n")
                for i, (x, y, z, r) in enumerate(pts):
                    d2 = (x * x + (top - y) ** 2 if dim == 2 else
                          x * x + y * y + (top - z) ** 2)
                    temp = 300.0 + amp * math.exp(-d2 / (2 * (2e-3 + spread) ** 2))
                    pos = [x, y] if dim == 2 else [x, y, z]
                    vel = [0.0] * dim
                    spin = [0.0] if dim == 2 else [0.0, 0.0, 0.0]
                    vals = [i] + pos + vel + spin + [r, temp, 0.0]
                    f.write(",".join(f"{v:.10g}" for v in vals) + ",iron\n")
            snaps.append({"file": name, "step": 1000 * k, "time": t})

    if energy:
        with open(os.path.join(out, "energy.csv"), "w") as f:
            # drop one field to check that missing columns are skipped
            cols = [c for c in LEDGER if c != "heat_thermostats"]
            f.write("time," + ",".join(cols) + ",total,closure_error\n")
            e0 = 2.0
            for k in range(60):
                t = t_impact * k / 59
                kin = e0 * math.exp(-((t - t_fill) / 5e-4) ** 2) if t > t_fill - 2e-3 else 0.0
                hk = e0 if t < t_fill else e0 * max(0.0, 1 - (t - t_fill) / 1e-3) ** 2
                heat = (e0 - hk) * 0.9 if t > t_fill else 0.0
                vals = {"kinetic": 0.2 * kin, "rotational": 0.05 * kin, "elastic": 0.1 * kin,
                        "gravitational": -1e-3 * t / t_impact, "hammer_kinetic": hk,
                        "wall_work": 0.0, "heat_particles": 0.8 * heat,
                        "heat_walls": 0.2 * heat, "dissipated": heat, "friction_heat": 0.7 * heat,
                        "damping_heat": 0.3 * heat, "mindlin_work": 0.05 * heat}
                total = e0 + 1e-6 * math.sin(k)
                f.write(f"{t!r}," + ",".join(f"{vals[c]:.10g}" for c in cols) +
                        f",{total:.12g},{total - e0:.6g}\n")

    summary = {"status": "completed", "dimension": dim, "time": t_impact + t_relax,
               "stages": stages, "probes": fitted, "snapshots": snaps}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return fitted


def write_study(out):
    os.makedirs(out, exist_ok=True)
    systems = []
    specs = [("A dense polydisperse", 0.64, 5.8, 1.0, 0.5e-3, 1.0),
             ("B loose", 0.56, 4.1, 0.7, 0.5e-3, 2.5),
             ("C small uniform", 0.62, 5.5, 1.3, 0.25e-3, 0.6)]
    for k, (name, phi, z, scale, radius, slowness) in enumerate(specs):
        rel = f"runs/system_{'abc'[k]}"
        probes = write_run(os.path.join(out, rel), dim=2, energy=False, snapshots=False,
                           scale=scale, radius=radius, seed=k,
                           slowness=slowness)
        systems.append({"name": name, "solid_fraction": phi, "coordination": z,
                        "heat_generated_J": 1.5 * scale, "peak_temperature_K": 300 + 45 * scale,
                        "probes": probes, "run_dir": rel})
    findings = {"fastest_rise": "C small uniform", "note": "synthetic test data"}
    with open(os.path.join(out, "comparison.json"), "w") as f:
        json.dump({"systems": systems, "findings": findings}, f, indent=2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["run", "study"])
    ap.add_argument("dir")
    ap.add_argument("--dim", type=int, default=2, choices=[2, 3])
    ap.add_argument("--no-energy", action="store_true")
    ap.add_argument("--no-snapshots", action="store_true")
    a = ap.parse_args()
    if a.what == "run":
        write_run(a.dir, dim=a.dim, energy=not a.no_energy, snapshots=not a.no_snapshots)
    else:
        write_study(a.dir)


if __name__ == "__main__":
    main()
