#!/usr/bin/python3
"""Draws a parameter study from `gbdvib study`'s tables: per figure, its mean ± one standard
deviation over the seeds against the parameter's value (each run as a dot), the runs'
stress–strain curves overlaid (the paper's Fig. 7a), one colour per combination, and a grid of
the runs' final failure pictures.

Usage: scripts/plot_study.py DIR
Reads DIR/study_summary.csv (combination, the parameter keys, runs, n, <figure>_mean,
<figure>_std) and DIR/study.csv (label, the parameter keys, seed, status, the figures); writes
DIR/study_<figure>.png per figure, DIR/study_stress_strain.png from DIR/runs/<label>/timeseries.csv
(runs without one are left out, and said so) and DIR/failure_grid.png from
DIR/runs/<label>/failure_end_*.png (runs without one show an empty cell). Uses Debian's python3-matplotlib, seen by /usr/bin/python3.
"""
import csv
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# name suffix → unit, longest first where one ends another
UNITS = [("_kg_per_m", "kg per m"), ("_J_per_m", "J per m"), ("_N_per_m", "N per m"), ("_m_s", "m/s"),
         ("_MPa", "MPa"), ("_GPa", "GPa"), ("_Pa", "Pa"), ("_mm2", "mm²"), ("_m2", "m²"), ("_mm", "mm"),
         ("_ms", "ms"), ("_deg", "°"), ("_percent", "%"), ("_m", "m"), ("_s", "s")]


def label_with_unit(name):
    """'peak_stress_MPa' → 'peak stress (MPa)'; a name without a unit suffix is a ratio (1)."""
    base = name.split(".")[-1]
    for suffix, unit in UNITS:
        if base.endswith(suffix) and len(base) > len(suffix):
            return f"{name[:len(name) - len(suffix)].replace('_', ' ')} ({unit})"
    return f"{name.replace('_', ' ')} (1)"


def number(s):
    try:
        x = float(s)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def read_table(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r, None)
        if head is None:
            sys.exit(f"{path}: empty")
        return head, [dict(zip(head, row)) for row in r if row]


def parameter_keys(head, first, stop):
    """The columns between the first one and the first of `stop`."""
    end = min((head.index(s) for s in stop if s in head), default=len(head))
    return head[1:end]


def x_parameter(keys, rows):
    """The parameter drawn along x: the numeric one with most distinct values (None: categorical)."""
    best, count = None, 0
    for k in keys:
        vals = [number(r[k]) for r in rows]
        if all(v is not None for v in vals) and len(set(vals)) > count:
            best, count = k, len(set(vals))
    return best


def plot_figures(d, summary_head, summary, runs):
    keys = parameter_keys(summary_head, "combination", ["runs", "n"])
    figures = [h[:-5] for h in summary_head if h.endswith("_mean") and h[:-5] + "_std" in summary_head]
    xkey = x_parameter(keys, summary)
    others = [k for k in keys if k != xkey]
    series = {}  # the other parameters' values → combinations
    for row in summary:
        series.setdefault(tuple(row[k] for k in others), []).append(row)
    cats = [row["combination"] for row in summary]
    xpos = (lambda row: number(row[xkey])) if xkey else (lambda row: cats.index(row["combination"]))
    done = [r for r in runs if r.get("status") == "completed"]
    written = []
    for fig_name in figures:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for n, (other, rows) in enumerate(sorted(series.items())):
            rows = sorted(rows, key=xpos)
            x = [xpos(r) for r in rows]
            y = [number(r[fig_name + "_mean"]) for r in rows]
            e = [number(r[fig_name + "_std"]) or 0.0 for r in rows]
            ok = [i for i in range(len(x)) if y[i] is not None]
            if not ok:
                continue
            label = ", ".join(f"{k}={v}" for k, v in zip(others, other)) or "mean ± 1 standard deviation"
            ax.errorbar([x[i] for i in ok], [y[i] for i in ok], yerr=[e[i] for i in ok], marker="o", capsize=4,
                        color=f"C{n}", label=label)
            # the runs themselves, a little apart so that equal values stay visible
            mine = [r for r in done if tuple(r.get(k) for k in others) == other]
            for r in mine:
                v = number(r.get(fig_name))
                xr = number(r[xkey]) if xkey else next((cats.index(c["combination"]) for c in rows
                                                        if all(c[k] == r.get(k) for k in keys)), None)
                if v is not None and xr is not None:
                    ax.plot([xr], [v], linestyle="none", marker=".", color=f"C{n}", alpha=0.35)
        if xkey:
            ax.set_xlabel(label_with_unit(xkey))
        else:
            ax.set_xticks(range(len(cats)))
            ax.set_xticklabels(cats, rotation=30, ha="right", fontsize=8)
            ax.set_xlabel("combination (" + ", ".join(label_with_unit(k) for k in keys) + ")")
        ax.set_ylabel(label_with_unit(fig_name))
        ax.set_title(f"{os.path.basename(os.path.abspath(d))}: {fig_name}, mean ± 1 s.d. over seeds; dots: runs",
                     fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        out = os.path.join(d, f"study_{fig_name}.png")
        fig.savefig(out, dpi=110)
        plt.close(fig)
        written.append(out)
    return written


def overlay_figure(d, runs_head, runs):
    """Every run's stress against strain in one plot, a colour per combination (its parameters'
    values), a line style per seed within it; the peaks as dots. Returns (figure or None, the
    labels of the runs left out for want of a time series)."""
    keys = parameter_keys(runs_head, "label", ["seed", "status"])
    combos, curves, missing = [], [], []
    for r in runs:
        path = os.path.join(d, "runs", r["label"], "timeseries.csv")
        if not os.path.exists(path):
            missing.append(r["label"])
            continue
        with open(path, newline="") as f:
            rows = [x for x in csv.DictReader(f) if number(x.get("axial_strain")) is not None
                    and number(x.get("axial_stress_MPa")) is not None]
        if not rows:
            missing.append(r["label"])
            continue
        combo = tuple(r[k] for k in keys)
        if combo not in combos:
            combos.append(combo)
        curves.append((r, combo, [100 * float(x["axial_strain"]) for x in rows],
                       [float(x["axial_stress_MPa"]) for x in rows]))
    if not curves:
        return None, missing
    fig, ax = plt.subplots(figsize=(6.8, 4.6))
    styles = ["-", "--", ":", "-."]
    labelled, seen = set(), {}
    for r, combo, e, s in curves:
        n = combos.index(combo)
        k = seen.get(combo, 0)
        seen[combo] = k + 1
        label = ", ".join(f"{key}={v}" for key, v in zip(keys, combo)) or "runs"
        ax.plot(e, s, color=f"C{n % 10}", linestyle=styles[k % len(styles)], linewidth=1.2,
                label=label if combo not in labelled else None)
        labelled.add(combo)
        i = max(range(len(s)), key=s.__getitem__)
        ax.plot([e[i]], [s[i]], linestyle="none", marker="o", markersize=4, color=f"C{n % 10}")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa)")
    ax.set_title(f"{os.path.basename(os.path.abspath(d))}: stress–strain of {len(curves)} runs "
                 f"(line styles: seeds; dots: peaks)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig, missing


def stress_strain_overlay(d, runs_head, runs):
    fig, missing = overlay_figure(d, runs_head, runs)
    if missing:
        print(f"plot_study: no timeseries.csv for {len(missing)} of {len(runs)} runs ({', '.join(missing[:3])}"
              f"{', …' if len(missing) > 3 else ''}): left out of study_stress_strain.png")
    if fig is None:
        print(f"plot_study: no runs/<label>/timeseries.csv in {d}: no study_stress_strain.png")
        return None
    out = os.path.join(d, "study_stress_strain.png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def failure_grid(d, runs_head, runs):
    keys = parameter_keys(runs_head, "label", ["seed", "status"])
    combos = {}  # combination (the parameters' values) → its runs, in the table's order
    for r in runs:
        combos.setdefault(tuple(r[k] for k in keys), []).append(r)
    pictures = {}
    for r in runs:
        found = sorted(glob.glob(os.path.join(d, "runs", r["label"], "failure_end_*.png")))
        if found:
            pictures[r["label"]] = found[-1]
    if not pictures:
        print(f"plot_study: no runs/<label>/failure_end_*.png in {d}: no failure_grid.png")
        return None
    nrow, ncol = len(combos), max(len(v) for v in combos.values())
    first = plt.imread(next(iter(pictures.values())))
    aspect = first.shape[0] / first.shape[1]
    cell_w = min(2.6, 26.0 / ncol)  # inches; a wide study stays within a printable width
    height = (cell_w * aspect + 0.45) * nrow + 0.4
    fig, axes = plt.subplots(nrow, ncol, figsize=(cell_w * ncol, height), squeeze=False)
    for i, (combo, rs) in enumerate(combos.items()):
        for j in range(ncol):
            ax = axes[i][j]
            ax.set_xticks([])
            ax.set_yticks([])
            if j >= len(rs):
                ax.axis("off")
                continue
            r = rs[j]
            if r["label"] in pictures:
                ax.imshow(plt.imread(pictures[r["label"]]))
            else:
                ax.text(0.5, 0.5, "no failure picture", ha="center", va="center", transform=ax.transAxes, fontsize=8)
            ax.set_title(f"{r['label']}\nseed {r.get('seed', '')}, {r.get('status', '')}", fontsize=7)
    fig.suptitle(f"{os.path.basename(os.path.abspath(d))}: final failure patterns "
                 f"(rows: {', '.join(keys) or 'runs'}; columns: seeds)", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.4 / height))  # room for the title above the grid
    out = os.path.join(d, "failure_grid.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(d):
    summary_head, summary = read_table(os.path.join(d, "study_summary.csv"))
    runs_head, runs = read_table(os.path.join(d, "study.csv"))
    for out in plot_figures(d, summary_head, summary, runs):
        print(f"wrote {out}")
    for out in (stress_strain_overlay(d, runs_head, runs), failure_grid(d, runs_head, runs)):
        if out:
            print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
