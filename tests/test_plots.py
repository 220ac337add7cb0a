#!/usr/bin/python3
"""The plot scripts on made-up tables: plot_curves.py on an old time series (no phase, no
ejection columns) and on a rock-burst one (with snapshot events from an HDF5 file): the four
crack classes against strain are the table's columns, the title names the case and mesh of
summary.json, peak and release are marked apart; plot_study.py on a two-parameter study with
failure pictures and time series (the stress–strain overlay: a curve per run that has one, a
colour per combination) and on a one-parameter study of text values. Each must exit 0 and
write its PNGs.

Usage: tests/test_plots.py SOURCE_DIR   (run by /usr/bin/python3, which sees Debian's modules)
"""
import csv
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OLD = ["time_s", "axial_strain", "axial_stress_MPa", "broken_bonds", "broken_angles", "strain_energy_J_per_m",
       "kinetic_energy_J_per_m", "external_work_J_per_m", "damping_dissipation_J_per_m", "rupture_energy_J_per_m",
       "balance_residual_J_per_m", "intra_tensile", "intra_shear", "inter_tensile", "inter_shear"]
NEW = OLD + ["phase", "broken_cells", "ejected_fragments", "ejected_mass_kg_per_m", "ejected_kinetic_energy_J_per_m"]

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(script, arg):
    p = subprocess.run(["/usr/bin/python3", script, arg], capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout + p.stderr)
    return p.returncode == 0


def load(src, name):
    """scripts/<name>.py as a module, to look into the figures it draws."""
    spec = importlib.util.spec_from_file_location(name, os.path.join(src, "scripts", name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def series(path, head, n=40, release=30):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        for i in range(n):
            t, e = 1e-5 * i, 1e-4 * i
            s = 100 * (1 - (i / 25 - 1) ** 2) if i < 50 else 0
            row = [t, e, s, i * i, i, 0.1 * i, 0.01 * i, 0.2 * i, 0.05 * i, 0.03 * i, 1e-4, i * i, i, 2 * i, i]
            if "phase" in head:
                burst = i >= release
                row += ["unloading" if burst else "loading", i, (i - 29) // 3 if burst else 0,
                        0.01 * (i - 29) if burst else 0, 0.5 * (i - 29) if burst else 0]
            w.writerow(row)


def curves(src, tmp):
    plot = os.path.join(src, "scripts", "plot_curves.py")
    old = os.path.join(tmp, "old")
    os.makedirs(old)
    series(os.path.join(old, "timeseries.csv"), OLD)
    check(run(plot, old) and os.path.getsize(os.path.join(old, "curves.png")) > 0, "plot_curves.py: an old time series")
    new = os.path.join(tmp, "burst")
    os.makedirs(new)
    series(os.path.join(new, "timeseries.csv"), NEW)
    check(run(plot, new) and os.path.getsize(os.path.join(new, "curves.png")) > 0,
          "plot_curves.py: a rock-burst time series, events from the curve")
    with h5py.File(os.path.join(new, "snapshots.h5"), "w") as f:
        for k, (ev, e, s) in enumerate([("interval", 0.0, 0.0), ("peak", 0.0025, 100.0), ("release", 0.003, 96.0)]):
            g = f.create_group(f"snapshots/{k:06d}")
            g.attrs["event"] = ev
            g.attrs["strain"] = e
            g.attrs["stress_MPa"] = s
    os.remove(os.path.join(new, "curves.png"))
    check(run(plot, new) and os.path.exists(os.path.join(new, "curves.png")),
          "plot_curves.py: events from snapshots.h5")
    w = plt.imread(os.path.join(new, "curves.png")).shape[1]
    w_old = plt.imread(os.path.join(old, "curves.png")).shape[1]
    check(w > 1.3 * w_old, "plot_curves.py: the rock-burst picture has the third panel")
    # the strain panel: the four classes as the table has them, the case and mesh in the title,
    # peak and release apart
    with open(os.path.join(new, "summary.json"), "w") as f:
        json.dump({"cells": 1234, "mesh_algorithm": "frontal",
                   "resolved_case": {"name": "burst_case", "mesh": {"size_mm": 0.5}}}, f)
    fig = load(src, "plot_curves").curves_figure(new)
    title = fig.axes[0].get_title()
    check("burst_case" in title and "mesh 0.5 mm" in title and "1234 cells" in title,
          f"plot_curves.py: case and mesh in the title ({title!r})")
    lines = {l.get_label(): l for ax in fig.axes for l in ax.get_lines()}
    with open(os.path.join(new, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    for key, label in [("intra_tensile", "intra-granular tensile"), ("intra_shear", "intra-granular shear"),
                       ("inter_tensile", "inter-granular tensile"), ("inter_shear", "inter-granular shear")]:
        l = lines.get(label)
        check(l is not None and list(l.get_ydata()) == [float(r[key]) for r in rows] and
              list(l.get_xdata()) == [100 * float(r["axial_strain"]) for r in rows],
              f"plot_curves.py: {label} against strain is the column {key}")
    peak = next((l for k, l in lines.items() if k.startswith("peak (")), None)
    rel = next((l for k, l in lines.items() if k.startswith("release (")), None)
    check(peak is not None and rel is not None and list(peak.get_xdata()) == [0.25] and
          list(rel.get_xdata()) == [0.3] and peak.get_marker() != rel.get_marker() and
          peak.get_markeredgecolor() != rel.get_markeredgecolor(),
          "plot_curves.py: peak (0.25 %) and release (0.3 %) marked apart, each its own marker and colour")
    plt.close(fig)
    ucs = os.path.join(tmp, "ucs_new")
    os.makedirs(ucs)
    series(os.path.join(ucs, "timeseries.csv"), NEW, release=10**9)  # the columns, all zero; no release
    check(run(plot, ucs) and plt.imread(os.path.join(ucs, "curves.png")).shape[1] == w_old,
          "plot_curves.py: no ejection panel for a run without release or ejection")


def study(src, tmp):
    plot = os.path.join(src, "scripts", "plot_study.py")
    d = os.path.join(tmp, "study")
    os.makedirs(d)
    keys = ["grains.heterogeneity", "loading.confining_pressure_MPa"]
    figs = ["peak_stress_MPa", "ejected_mass_kg_per_m", "ejected_kinetic_energy_J_per_m", "tensile_shear_ratio"]
    runs, summary = [], []
    for h in (0.0, 0.5, 1.0):
        for p in (0, 10):
            vals = []
            for seed in (1, 2, 3):
                label = f"heterogeneity={h}_p={p}_seed={seed}"
                v = [100 + 20 * h + 3 * p + seed, 0.01 * seed * (1 + h), 0.5 * seed + h, 2 + h - 0.1 * seed]
                status = "completed" if not (h == 1.0 and seed == 3) else "blew_up"
                runs.append([label, h, p, seed, status] + v)
                if status == "completed":
                    vals.append(v)
            n = len(vals)
            mean = [sum(v[k] for v in vals) / n for k in range(4)]
            sd = [(sum((v[k] - mean[k]) ** 2 for v in vals) / (n - 1)) ** 0.5 for k in range(4)]
            summary.append([f"heterogeneity={h}_p={p}", h, p, 3, n] + [x for k in range(4) for x in (mean[k], sd[k])])
    with open(os.path.join(d, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label"] + keys + ["seed", "status"] + figs)
        w.writerows(runs)
    with open(os.path.join(d, "study_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["combination"] + keys + ["runs", "n"] + [x for g in figs for x in (g + "_mean", g + "_std")])
        w.writerows(summary)
    for r in runs[:-2]:  # the last two runs have no picture
        rd = os.path.join(d, "runs", r[0])
        os.makedirs(rd)
        if r[0] != runs[0][0]:  # the first run has no time series
            series(os.path.join(rd, "timeseries.csv"), OLD, n=10 + int(r[3]))
        fig, ax = plt.subplots(figsize=(1, 2))
        ax.imshow([[r[1], 1 - r[1]], [r[2] / 10, 0.5]])
        fig.savefig(os.path.join(rd, "failure_end_000001000.png"), dpi=40)
        plt.close(fig)
    ok = run(plot, d)
    check(ok and all(os.path.exists(os.path.join(d, f"study_{g}.png")) for g in figs),
          "plot_study.py: a study_<figure>.png per figure")
    check(os.path.exists(os.path.join(d, "failure_grid.png")), "plot_study.py: failure_grid.png")
    check(os.path.exists(os.path.join(d, "study_stress_strain.png")), "plot_study.py: study_stress_strain.png")
    ps = load(src, "plot_study")
    head, table = ps.read_table(os.path.join(d, "study.csv"))
    fig, missing = ps.overlay_figure(d, head, table)
    curves_drawn = [l for l in fig.axes[0].get_lines() if l.get_linestyle() != "None"]
    with_series = [r[0] for r in runs[1:-2]]
    check(len(curves_drawn) == len(with_series) and
          sorted(len(l.get_xdata()) for l in curves_drawn) == sorted(10 + int(r[3]) for r in runs[1:-2]),
          f"plot_study.py: a stress-strain curve per run with a time series ({len(curves_drawn)} drawn)")
    check(sorted(missing) == sorted([runs[0][0]] + [r[0] for r in runs[-2:]]),
          f"plot_study.py: the runs without a time series said ({missing})")
    colours = {(r[1], r[2]): set() for r in runs}
    for l, label in zip(curves_drawn, with_series):
        r = next(x for x in runs if x[0] == label)
        colours[(r[1], r[2])].add(l.get_color())
    check(all(len(c) <= 1 for c in colours.values()) and
          len({next(iter(c)) for c in colours.values() if c}) == len([c for c in colours.values() if c]),
          "plot_study.py: one colour per combination, the combinations apart")
    plt.close(fig)

    # one text-valued parameter, one seed each (no spread), no pictures
    d2 = os.path.join(tmp, "study_text")
    os.makedirs(d2)
    with open(os.path.join(d2, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "solver.precision", "seed", "status", "peak_stress_MPa"])
        w.writerows([["precision=f64", "f64", 1, "completed", 101.5], ["precision=f32", "f32", 1, "completed", 101.4]])
    with open(os.path.join(d2, "study_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["combination", "solver.precision", "runs", "n", "peak_stress_MPa_mean", "peak_stress_MPa_std"])
        w.writerows([["precision=f64", "f64", 1, 1, 101.5, ""], ["precision=f32", "f32", 1, 1, 101.4, ""]])
    check(run(plot, d2) and os.path.exists(os.path.join(d2, "study_peak_stress_MPa.png")) and
          not os.path.exists(os.path.join(d2, "failure_grid.png")),
          "plot_study.py: a text-valued parameter, no spread, no pictures")


def main(src):
    with tempfile.TemporaryDirectory(prefix="gbdvib_plots_") as tmp:
        curves(src, tmp)
        study(src, tmp)
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
