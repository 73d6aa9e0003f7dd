#!/usr/bin/env python3
"""The moving window's whole-hull run against the long cover's (issue 14 item 1).

Reads a run folder's summary.json and forces.csv and prints: the whole-hull stage's mean
resistance with five batch means, the split by region and by ice state, the spheres the cover
held, and the same figures for the long-cover run when its folder is given.

  python3 doc/results/whole-hull-window-5kn/analyse.py RUN_DIR [LONG_COVER_DIR]
"""
import csv
import json
import sys


def stage_figures(run):
    s = json.load(open(f"{run}/summary.json"))
    rows = list(csv.DictReader(open(f"{run}/forces.csv")))
    t0, t1 = s["stages"]["whole_hull"]
    steady = [r for r in rows if t0 <= float(r["t"]) <= t1]
    res = [float(r["resistance"]) for r in steady]
    k = len(res) // 5
    batches = [sum(res[i * k:(i + 1) * k]) / k for i in range(5)]
    spheres = [int(r["spheres"]) for r in steady] if "spheres" in rows[0] else []
    return s, res, batches, spheres, (t0, t1)


def report(run, label):
    s, res, batches, spheres, (t0, t1) = stage_figures(run)
    mean = sum(res) / len(res)
    sd_b = (sum((b - sum(batches) / 5) ** 2 for b in batches) / 4) ** 0.5
    print(f"## {label}: {run}")
    print(f"whole-hull stage {t0:.2f}-{t1:.2f} s ({t1 - t0:.1f} s), steady_basis: {s['steady_basis']}")
    print(f"mean resistance {mean / 1e3:.1f} kN, batch error {sd_b / 5 ** 0.5 / 1e3:.1f} kN "
          f"(summary.json mean_resistance {s['mean_resistance'] / 1e3:.1f} kN)")
    print("batch means (kN): " + ", ".join(f"{b / 1e3:.1f}" for b in batches))
    print("by region (kN): " + ", ".join(f"{k} {v / 1e3:.1f}" for k, v in s["resistance_by_region"].items()))
    print("by ice state (kN): " + ", ".join(f"{k} {v / 1e3:.1f}" for k, v in s["resistance_by_ice_state"].items()))
    if spheres:
        print(f"spheres over the stage: {min(spheres)} to {max(spheres)}")
    print(f"particles at the end {s['particles']}, bonds broken {s['bonds_broken']}, steps {s['steps']}, "
          f"wall {s['wall_seconds'] / 60:.1f} min on {s['threads']} thread(s)")
    if s.get("window"):
        w = s["window"]
        print("window: " + ", ".join(f"{k} {v}" for k, v in w.items()))
    print(f"energy watch events: {len(s['energy_watch']['events'])}")
    print()


report(sys.argv[1], "moving window")
if len(sys.argv) > 2:
    report(sys.argv[2], "long cover")
