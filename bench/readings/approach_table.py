#!/usr/bin/python3
"""The fast approach against loading at 0.05 m/s throughout (docs/model.md, "Loading"): writes
bench/results/approach.csv from the rows of bench/results/readings.tsv (plans approach_ucs.plan,
approach_ucs_control.plan, approach_sfut.plan) and the SFUT run at 0.05 m/s throughout kept in
bench/results/calibrated_intact_sfut/summary.json. One line per run: its reference (the same seed
at 0.05 m/s throughout), steps, peak, modulus, first-crack stress and their differences.

Usage: /usr/bin/python3 bench/readings/approach_table.py"""
import csv
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = os.path.join(ROOT, "bench", "results")

# label -> (test, seed, how it was loaded, the label of its reference)
RUNS = [
    ("band_intact_ucs_1mm_seed1", "UCS", 1, "0.05 m/s throughout", None),
    ("approach_ucs_seed1", "UCS", 1, "0.2 m/s to 90 MPa", "band_intact_ucs_1mm_seed1"),
    ("band_intact_ucs_1mm_seed2", "UCS", 2, "0.05 m/s throughout", None),
    ("approach_ucs_seed2", "UCS", 2, "0.2 m/s to 90 MPa", "band_intact_ucs_1mm_seed2"),
    ("band_intact_ucs_1mm_seed3", "UCS", 3, "0.05 m/s throughout", None),
    ("approach_ucs_seed3", "UCS", 3, "0.2 m/s to 90 MPa", "band_intact_ucs_1mm_seed3"),
    ("approach60_ucs_seed3", "UCS", 3, "0.2 m/s to 60 MPa", "band_intact_ucs_1mm_seed3"),
    ("control_ucs_ramp0.19_seed3", "UCS", 3, "0.05 m/s throughout, start ramp 0.19 ms (a control)", "band_intact_ucs_1mm_seed3"),
    ("control_ucs_ramp0.21_seed3", "UCS", 3, "0.05 m/s throughout, start ramp 0.21 ms (a control)", "band_intact_ucs_1mm_seed3"),
    ("plain_ucs_seed4", "UCS", 4, "0.05 m/s throughout", None),
    ("approach_ucs_seed4", "UCS", 4, "0.2 m/s to 90 MPa", "plain_ucs_seed4"),
    ("sfut_seed1", "SFUT", 1, "0.05 m/s throughout", None),
    ("approach_sfut_seed1", "SFUT", 1, "0.2 m/s to 90 MPa", "sfut_seed1"),
]


def readings():
    rows = {}
    with open(os.path.join(RESULTS, "readings.tsv")) as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            figs = {}
            for p in parts[3:]:
                k, _, v = p.partition("=")
                try:
                    figs[k] = float(v)
                except ValueError:
                    pass
            rows[parts[0]] = figs  # the last row of a label wins
    s = json.load(open(os.path.join(RESULTS, "calibrated_intact_sfut", "summary.json")))
    rows["sfut_seed1"] = dict(s["figures"], steps=s["steps"])
    return rows


def main():
    rows = readings()
    out = []
    for label, test, seed, how, ref in RUNS:
        r = rows.get(label)
        if r is None:
            continue
        first = r["onset_first_crack_fraction"] * r["peak_stress_MPa"]
        line = {"run": label, "test": test, "seed": seed, "loading": how, "steps": int(r["steps"]),
                "peak_stress_MPa": f"{r['peak_stress_MPa']:.6g}", "youngs_modulus_GPa": f"{r['youngs_modulus_GPa']:.6g}",
                "first_crack_MPa": f"{first:.5g}", "reference": ref or "", "steps_ratio": "", "peak_diff_pct": "",
                "first_crack_diff_pct": ""}
        if ref and ref in rows:
            q = rows[ref]
            line["steps_ratio"] = f"{q['steps'] / r['steps']:.3f}"
            line["peak_diff_pct"] = f"{100 * (r['peak_stress_MPa'] / q['peak_stress_MPa'] - 1):+.2f}"
            qf = q["onset_first_crack_fraction"] * q["peak_stress_MPa"]
            line["first_crack_diff_pct"] = f"{100 * (first / qf - 1):+.3f}"
        out.append(line)
    path = os.path.join(RESULTS, "approach.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        w.writerows(out)
    print(f"approach_table: wrote {path} ({len(out)} runs)")


if __name__ == "__main__":
    main()
