#!/usr/bin/env python3
"""The bow's load against resolution through the thickness (issue 14 item 4's shortfall).

Reads each run folder (NAME=DIR) of the 5-knot thickness-series scene at h = 1.0 m, each packing
calibrated by `icedem run` to the same ice (sigma_f 0.5 MPa, E 2 GPa) at its own resolution, and
prints one row per run over its steady stage (summary.json `steady_window`, the bow in the ice):
the mean resistance with its batch-means error (five equal parts of the stage: the standard
error of their means, as `icedem sweep`'s mean_resistance_stderr_N), the split by hull region,
the bonds broken, the median piece, the spheres, the step and the wall time. Runs whose
summary.json has `steady_power_w` (energy.csv by mechanism, from stop 33) get a second table:
where the hull's power goes over the steady stage, in kW and as a share of it.

  python3 doc/results/resolution-h1/table.py NAME=DIR...
"""
import csv
import json
import statistics
import sys


def batch_error(rows, t0, t1, parts=5):
    means = []
    for k in range(parts):
        a, b = t0 + (t1 - t0) * k / parts, t0 + (t1 - t0) * (k + 1) / parts
        part = [float(r["resistance"]) for r in rows if a <= float(r["t"]) < b]
        means.append(sum(part) / len(part))
    return statistics.stdev(means) / parts ** 0.5


def main():
    print("| run | packing, layers | d (m) | spheres | bonds | dt (ms) | bond.strength (MPa) | mean R (kN) +- batch error "
          "| bow / sides / bottom (kN) | bonds broken | median piece (m) | wall (min) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        name, run = arg.split("=", 1)
        s = json.load(open(f"{run}/summary.json"))
        t0, t1 = s["steady_window"]
        rows = list(csv.DictReader(open(f"{run}/forces.csv")))
        err = batch_error(rows, t0, t1)
        reg = s["resistance_by_region"]
        der = s["material"]["derived"]
        print(f"| {name} | {s['material']['packing']}, {s['layers']} | {s['particle_diameter']:.3f} "
              f"| {s['particles']} | {s['bonds']} | {s['dt'] * 1e3:.4f} | {der['bond.strength'] / 1e6:.3f} "
              f"| {s['mean_resistance'] / 1e3:.1f} +- {err / 1e3:.1f} "
              f"| {reg['bow'] / 1e3:.1f} / {reg['sides'] / 1e3:.1f} / {reg['bottom'] / 1e3:.1f} "
              f"| {s['bonds_broken']} | {s['breaking_length']:.2f} | {s['wall_seconds'] / 60:.1f} |")


def power_table():
    keys = ["stored", "dissipated_bond_fracture", "dissipated_bond_damping", "dissipated_contact_damping",
            "dissipated_contact_friction", "dissipated_hull_damping", "dissipated_hull_friction",
            "dissipated_hull_crushing", "dissipated_water", "dissipated_boundary", "dissipated_rest"]
    runs = []
    for arg in sys.argv[1:]:
        name, run = arg.split("=", 1)
        pw = json.load(open(f"{run}/summary.json")).get("steady_power_w")
        if pw:
            runs.append((name, pw))
    if not runs:
        return
    print()
    print("| run | hull power (kW) | " + " | ".join(k.replace("dissipated_", "") for k in keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for name, pw in runs:
        h = pw["hull_work"]
        # Runs written before stop 33's split of contacts and hull into damping and friction
        # give dissipated_contacts and dissipated_hull: shown (marked *) under the damping
        # columns, with - under friction.
        old = {"dissipated_contact_damping": "dissipated_contacts",
               "dissipated_hull_damping": "dissipated_hull"}

        def cell(k):
            key = k if k in pw else old.get(k)
            if key not in pw:
                return "-"
            mark = "*" if key != k else ""
            return f"{pw[key] / 1e3:.0f}{mark} ({100 * pw[key] / h:.0f} %)"
        cells = [cell(k) for k in keys]
        print(f"| {name} | {h / 1e3:.0f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
    power_table()
