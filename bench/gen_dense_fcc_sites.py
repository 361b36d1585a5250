#!/usr/bin/env python3
"""Writes bench/dense_fcc_sites.csv: the sites of the LIGGGHTS reference case
(/work/shared/bench/liggghts-dense-fcc-thermal.in, see bench/dense_fcc_thermal.toml).

Cubic FCC cell a = 2.828427 mm, origin 0: sites at multiples of a/2, i, j = 0..27 (x, y up
to 13.5a), k = 0..55 (z up to 27.5a), i + j + k even -> 21,952 sites. Diameter 2.004 mm.
Spheres with z <= 5a start at 1000 K, the others at 300 K.
Run: python3 bench/gen_dense_fcc_sites.py [out.csv]
"""
import sys

A = 0.002828427
R = 0.5 * 0.002004


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else __file__.rsplit("/", 1)[0] + "/dense_fcc_sites.csv"
    n = 0
    with open(out, "w") as f:
        f.write("x,y,z,radius,temperature\n")
        for k in range(56):
            for j in range(28):
                for i in range(28):
                    if (i + j + k) % 2:
                        continue
                    t = 1000.0 if k <= 10 else 300.0  # z = k a/2 <= 5a
                    f.write(f"{i * A / 2:.10g},{j * A / 2:.10g},{k * A / 2:.10g},{R:.10g},{t:g}\n")
                    n += 1
    assert n == 21952, n
    print(f"wrote {n} sites to {out}")


if __name__ == "__main__":
    main()
