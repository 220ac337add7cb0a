#!/usr/bin/python3
"""The platen's start-up wave: for runs of bench/readings/ramp.plan (out/readings/ramp_*), the
largest deviation of the axial stress from the quasi-static line E·ε over the first 0.5 ms,
E the run's own fitted modulus, as a fraction of the reference stress (σ_t 10.1 MPa for tension,
UCS 184.7 MPa for compression). Prints one line a run (stdout), with units."""
import csv, glob, json, os, sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "out", "readings")
for d in sorted(glob.glob(os.path.join(root, "ramp_*"))):
    if not os.path.exists(os.path.join(d, "summary.json")):
        continue
    s = json.load(open(os.path.join(d, "summary.json")))
    E = s["figures"]["youngs_modulus_GPa"] * 1e3  # MPa
    ref = 10.1 if "tension" in d else 184.7
    dev, at = 0.0, 0.0
    with open(os.path.join(d, "timeseries.csv")) as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"])
            if t > 5e-4:
                break
            e = abs(float(row["axial_strain"]))
            x = abs(float(row["axial_stress_MPa"]) - E * e)
            if x > dev:
                dev, at = x, t
    print(f"{os.path.basename(d):24s} E {E / 1e3:7.3f} GPa  start-up wave {dev:7.4f} MPa = {100 * dev / ref:6.2f} % of "
          f"{ref} MPa (at t = {at * 1e3:.3f} ms)")
