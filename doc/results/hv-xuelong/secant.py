#!/usr/bin/env python3
"""The DEM's balance speed of a free hull from two runs of one case started at different speeds
(issue 16 item 4): each run's acceleration over its steady stage (the least-squares slope of
forces.csv's ship_speed) at its mean speed (summary.json), and the speed where the line through
the two points crosses zero.

    python3 secant.py RUN_STARTED_LOW RUN_STARTED_HIGH
"""
import csv
import json
import sys


def speed_and_acceleration(run):
    s = json.load(open(run + "/summary.json"))
    t0, t1 = s["steady_window"]
    pts = [(float(r["t"]), float(r["ship_speed"])) for r in csv.DictReader(open(run + "/forces.csv"))
           if t0 <= float(r["t"]) <= t1]
    mt = sum(t for t, _ in pts) / len(pts)
    mv = sum(v for _, v in pts) / len(pts)
    a = sum((t - mt) * (v - mv) for t, v in pts) / sum((t - mt) ** 2 for t, _ in pts)
    return s["mean_speed"], a


(v1, a1), (v2, a2) = (speed_and_acceleration(r) for r in sys.argv[1:3])
print(f"v1 {v1:.3f} m/s, a1 {a1:+.4f} m/s^2; v2 {v2:.3f} m/s, a2 {a2:+.4f} m/s^2; "
      f"balance by secant {v1 + (v2 - v1) * a1 / (a1 - a2):.2f} m/s")
