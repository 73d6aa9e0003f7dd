#!/usr/bin/env python3
"""The whole-hull stage over realisations of the packing (issue 14 items 3-4): h = 0.8 m, 5 knots.

Reads each run folder's forces.csv and takes every run over the same stretch, from the start of
the whole-hull stage (summary.json stages.whole_hull, 59.23 s) to T_END (80 s, the shortest
run's end). Prints each run's mean resistance and its split by region and by ice state, the
ensemble's mean with its 95 % interval (Student's t with n - 1 degrees of freedom), and
DEM/Lindqvist and DEM/Riska, Lindqvist's and Riska's resistance taken for the same hull and ice
from the thickness sweep's table (SWEEP_CSV, the row at h = 0.8 m).

  python3 doc/results/whole-hull-window-5kn/ensemble.py T_END SWEEP_CSV RUN_DIR...
"""
import csv
import json
import statistics
import sys

# Student's t, two-sided 95 %, by degrees of freedom.
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
PARTS = ["resistance_bow", "resistance_sides", "resistance_bottom", "resistance_stern",
         "resistance_level", "resistance_broken"]


def stretch_means(run, t_end):
    s = json.load(open(f"{run}/summary.json"))
    t0 = s["stages"]["whole_hull"][0]
    rows = [r for r in csv.DictReader(open(f"{run}/forces.csv")) if t0 <= float(r["t"]) <= t_end]
    mean = {c: sum(float(r[c]) for r in rows) / len(rows) / 1e3 for c in ["resistance"] + PARTS}
    return t0, mean


def main():
    t_end, sweep = float(sys.argv[1]), sys.argv[2]
    ref = next(r for r in csv.DictReader(open(sweep)) if abs(float(r["ice.thickness"]) - 0.8) < 1e-9)
    lindqvist, riska = float(ref["lindqvist_N"]) / 1e3, float(ref["riska_N"]) / 1e3
    means = []
    print(f"stretch: whole-hull stage start to {t_end} s; Lindqvist {lindqvist:.1f} kN, Riska {riska:.1f} kN")
    print("run | R (kN) | " + " | ".join(p.replace("resistance_", "") for p in PARTS))
    for run in sys.argv[3:]:
        t0, m = stretch_means(run, t_end)
        means.append(m["resistance"])
        print(f"{run} (from {t0:.2f} s) | {m['resistance']:.1f} | " + " | ".join(f"{m[p]:.1f}" for p in PARTS))
    n = len(means)
    mu = statistics.mean(means)
    half = T95[n - 1] * statistics.stdev(means) / n ** 0.5 if n > 1 else float("nan")
    print(f"ensemble of {n}: {mu:.1f} +- {half:.1f} kN (95 %); "
          f"DEM/Lindqvist {mu / lindqvist:.3f} +- {half / lindqvist:.3f}, "
          f"DEM/Riska {mu / riska:.3f} +- {half / riska:.3f}")


if __name__ == "__main__":
    main()
