#!/usr/bin/env python3
"""The two-point Hoek-Brown sigma_c and m_i of pairs of rows in bench/results/readings.tsv: a UCS run
and a run at sigma_3 (MPa), fitted as scripts/paper_comparison.py (and host/analysis/hoek_brown.cpp) fit.
    /usr/bin/python3 bench/readings/two_point_m_i.py UCS_LABEL:S3_LABEL[:S3_MPA] ...   (sigma_3 default 40)
The table of docs/model.md "Angle friction":
    ... two_point_m_i.py cal:cal lab_b5_seed1:lab_b5_s40_seed1 lab_b25_seed1:lab_b25_s40_seed1
        lab_b0_seed1:lab_b0_s40_seed1 lab_conf6_seed1:lab_conf6_s40_seed1
("cal" stands for the fifth calibration's seed-1 pair, 192.1 / 471.9 MPa, which are not readings rows.)"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from paper_comparison import ROOT, hoek_brown  # noqa: E402

rows = {}
with open(os.path.join(ROOT, "bench", "results", "readings.tsv")) as f:
    for line in f:
        cols = line.rstrip("\n").split("\t")
        figs = dict(c.split("=", 1) for c in cols[3:] if "=" in c)
        if "peak_stress_MPa" in figs:
            rows[cols[0]] = float(figs["peak_stress_MPa"])
rows["cal"] = 192.1  # the fifth calibration's seed-1 UCS and sigma_3 40 MPa peak (bench/results/calibration_intact)
for arg in sys.argv[1:]:
    parts = arg.split(":")
    s3 = float(parts[2]) if len(parts) > 2 else 40.0
    ucs = rows[parts[0]]
    s1 = 471.9 if parts[1] == "cal" else rows[parts[1]]
    sc, mi = hoek_brown([0.0, s3], [ucs, s1])
    print(f"{arg}: UCS {ucs:.1f} MPa, sigma_1 {s1:.1f} MPa at sigma_3 {s3:g} MPa: sigma_c {sc:.1f} MPa, m_i {mi:.1f}")
