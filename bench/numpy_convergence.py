#!/usr/bin/env python3
"""The seed's Euler convergence sweep vectorised with numpy: the baseline that
`gyropanel converge FLIGHT --steps 1..3000 --csv` is compared against in docs/performance.md.

Same scheme as gyropanel's `euler`: within maneuver n, speeds and heading go linearly from
row n-1 to row n, and every step k = 1..n_p uses the values at the END of the step.
Prints steps,x_m,y_m,z_m,path_length_m like gyropanel (without the error/order columns).

Usage: numpy_convergence.py FLIGHT.csv [MAX_STEPS]   (Debian: apt-get install python3-numpy)
"""
import csv
import sys

import numpy as np


def read_table(path):
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    header = [h.strip() for h in rows[0]]
    col = {name: header.index(name) for name in ("v_hor_kmh", "v_vert_kmh", "heading_deg", "duration_min")}
    table = np.array([[float(r[col[c]]) for c in col] for r in rows[1:]])
    v_hor = table[:, 0] / 3.6
    v_vert = table[:, 1] / 3.6
    heading = np.radians(table[:, 2])
    duration = table[:, 3] * 60.0
    return v_hor, v_vert, heading, duration


def euler_final(v_hor, v_vert, heading, duration, n):
    k = np.arange(1, n + 1) / n
    x = y = z = path = 0.0
    for m in range(1, len(duration)):
        dt = duration[m] / n
        v = v_hor[m - 1] + (v_hor[m] - v_hor[m - 1]) * k
        w = v_vert[m - 1] + (v_vert[m] - v_vert[m - 1]) * k
        h = heading[m - 1] + (heading[m] - heading[m - 1]) * k
        x += np.sum(v * np.cos(h)) * dt
        y += np.sum(v * np.sin(h)) * dt
        z += np.sum(w) * dt
        path += np.sum(np.sqrt(v * v + w * w)) * dt
    return x, y, z, path


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    plan = read_table(sys.argv[1])
    max_steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
    out = ["steps,x_m,y_m,z_m,path_length_m"]
    for n in range(1, max_steps + 1):
        x, y, z, path = euler_final(*plan, n)
        out.append(f"{n},{x!r},{y!r},{z!r},{path!r}")
    print("\n".join(out))


if __name__ == "__main__":
    main()
