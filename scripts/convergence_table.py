#!/usr/bin/python3
"""The convergence table of scripts/convergence_check.sh: for each variant and superficial
velocity, the bed's solid fraction, the granular temperature and the wall pressures (direct and
its collisional part), each as its change against the case as it is and that change over its
standard error (the two sweeps' seed errors combined), and how many runs are valid and how many
the grid flag marks (docs/artefact_flag.md).

   scripts/convergence_table.py OUT
"""
import csv
import json
import math
import os
import sys

VARIANTS = [("cell_1d", "cell height 1 d (8 mm)"), ("cell_2d", "cell height 2 d (16 mm)"),
            ("sigma_0.75d", "kernel width 0.75 d"), ("sigma_1.5d", "kernel width 1.5 d"),
            ("dt_1e-4", "time step 1e-4 s"), ("k_10x", "stiffness 10 k")]
QUANTITIES = [("bed.solid_fraction", "eps_s"), ("granular_temperature_m2_s2", "theta"),
              ("granular_pressure_pa.direct", "P direct"),
              ("granular_pressure_pa.collisional", "P collisional")]


def points(directory):
    with open(os.path.join(directory, "sweep.csv")) as f:
        return {round(float(r["liquid.superficial_velocity_m_s"]), 4): r for r in csv.DictReader(f)}


def flags(directory):
    """valid, locked and all runs per velocity: runs.csv, and each run's summary for the flag."""
    out = {}
    with open(os.path.join(directory, "runs.csv")) as f:
        for r in csv.DictReader(f):
            u = round(float(r["liquid.superficial_velocity_m_s"]), 4)
            path = os.path.join(directory, "point_%02d" % int(r["point"]), "seed_" + r["seed"],
                                "summary.json")
            g = json.load(open(path)).get("voidage_diagnostics", {}).get("grid_layering") or {}
            valid, locked, runs = out.get(u, (0, 0, 0))
            out[u] = (valid + (r["valid"] in ("1", "true", "True")), locked + bool(g.get("locked")),
                      runs + 1)
    return out


def change(base, other, key):
    b, o = float(base[key]), float(other[key])
    se = math.hypot(float(base[key + "_stderr"]), float(other[key + "_stderr"]))
    rel = (o - b) / b if b else float("nan")
    return "%+.1f%% (%+.1f se)" % (100 * rel, (o - b) / se if se > 0 else float("nan"))


def main():
    out = sys.argv[1]
    base = points(os.path.join(out, "base"))
    base_flags = flags(os.path.join(out, "base"))
    print("| variant | u_sf [m/s] | valid, locked | " +
          " | ".join(label for _, label in QUANTITIES) + " |")
    print("|---|---|---|" + "---|" * len(QUANTITIES))
    for u, row in sorted(base.items()):
        valid, locked, runs = base_flags.get(u, (0, 0, 0))
        values = ["%.4g ± %.2g" % (float(row[k]), float(row[k + "_stderr"])) for k, _ in QUANTITIES]
        print("| as it is | %.2f | %d/%d, %d | %s |" % (u, valid, runs, locked, " | ".join(values)))
    for name, label in VARIANTS:
        directory = os.path.join(out, name)
        if not os.path.isfile(os.path.join(directory, "sweep.csv")):
            continue
        other, other_flags = points(directory), flags(directory)
        for u, row in sorted(other.items()):
            valid, locked, runs = other_flags.get(u, (0, 0, 0))
            cells = [change(base[u], row, k) for k, _ in QUANTITIES]
            print("| %s | %.2f | %d/%d, %d | %s |" % (label, u, valid, runs, locked, " | ".join(cells)))


if __name__ == "__main__":
    main()
