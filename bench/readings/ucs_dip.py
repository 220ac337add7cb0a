#!/usr/bin/python3
"""Whether a UCS run may stop at 0.9 of its peak (stop.post_peak_fraction): the deepest dip below the
running maximum before its true peak (stress over the running maximum, once past 0.3 of the peak),
and the share of its simulated time after the first sample below 0.9 of the peak past it.
Usage: bench/readings/ucs_dip.py timeseries.csv ...   (a run's, e.g. out/study/NAME/reference_runs/*/)"""
import csv, sys
for p in sys.argv[1:]:
    r = list(csv.DictReader(open(p)))
    s = [float(x["axial_stress_MPa"]) for x in r]; t = [float(x["time_s"]) for x in r]
    k = max(range(len(s)), key=lambda i: s[i])
    run_max, dip = 0.0, 1.0
    for i in range(k):
        run_max = max(run_max, s[i])
        if run_max > 0.3 * s[k]: dip = min(dip, s[i] / run_max)
    after = next((i for i in range(k, len(s)) if s[i] < 0.9 * s[k]), len(s) - 1)
    print(f"{p}: peak {s[k]:.1f} MPa at t {t[k]*1e3:.2f} ms, deepest dip before it {dip:.4f}, "
          f"post-peak to 0.9 at {t[after]*1e3:.2f} ms, end {t[-1]*1e3:.2f} ms: 0.9 saves {(t[-1]-t[after])/t[-1]*100:.1f} % of the simulated time")
