#!/usr/bin/python3
"""Plots of the performance page from bench/results/: for each quantity of bench_accuracy a
Pareto plot of run time against error (left: every knob against the reference run, finest mesh
and slowest loading; right: the knobs at the case's default mesh against the slowest loading at
that mesh), case defaults marked; the ensemble means over grain seeds against the mesh
(bench_ensemble); and the cost per cell of each kernel against the cell count
(bench_kernels). Writes docs/images/perf_*.png.

    /usr/bin/python3 scripts/perf_plots.py [--results bench/results] [--images docs/images]
"""
import argparse
import csv
import glob
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LABELS = {
    "UCS": "UCS (uniaxial compressive strength)",
    "E": "Young's modulus E (from the UCS runs)",
    "sigma_t": "direct tensile strength sigma_t",
    "sfut_peak": "SFUT peak stress",
    "sfut_ejected_ke": "SFUT ejected kinetic energy",
}
COLORS = {"mesh_mm": "tab:blue", "velocity_m_s": "tab:orange", "safety_factor": "tab:green",
          "precision": "tab:red", "damping": "tab:purple", "combo": "tab:brown"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def base_knob(knob):
    return knob.split("@")[0]


def pareto(points):
    """The points (t, e) not beaten in both time and error by another, by time."""
    front, best = [], math.inf
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def accuracy_plot(path, quantity, out):
    rows = [r for r in read_csv(path) if r["knob"] != "reference" and not r["knob"].startswith("reference@")]
    ref = [r for r in read_csv(path) if r["knob"] == "reference"]
    floor = 1e-3  # % : errors below this (exact repeats) are drawn at the floor of the log axis
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    panels = [("against the reference (finest mesh, slowest loading)", [r for r in rows if r["against"] == "reference"]),
              ("at the default mesh, against the slowest loading there",
               [r for r in rows if r["against"] != "reference"])]
    unit = rows[0]["unit"] if rows else ""
    for ax, (title, rs) in zip(axes, panels):
        pts = []
        seen = set()
        for r in rs:
            try:
                t, e = float(r["wall_time_s"]), abs(float(r["error_pct"]))
            except ValueError:
                continue
            if not (math.isfinite(t) and math.isfinite(e)):
                continue
            e = max(e, floor)
            knob = base_knob(r["knob"])
            label = knob if knob not in seen else None
            seen.add(knob)
            is_def = r["default"] == "1"
            ax.scatter(t, e, color=COLORS.get(knob, "gray"), s=60 if is_def else 30, label=label,
                       edgecolors="black" if is_def else "none", linewidths=1.5, zorder=3)
            ax.annotate(r["value"], (t, e), fontsize=7, xytext=(3, 3), textcoords="offset points")
            pts.append((t, e))
            if knob == "mesh_mm" and is_def:
                ax.scatter(t, e, marker="*", s=260, color="gold", edgecolors="black", zorder=4,
                           label="case defaults (every knob)")
        if pts:
            front = pareto(pts)
            ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=0.8, label="Pareto front")
        if ref and rs is panels[0][1]:
            ax.axvline(float(ref[0]["wall_time_s"]), color="gray", lw=0.8, ls=":", label="reference run")
        for lvl in (1, 5):
            ax.axhline(lvl, color="gray", lw=0.6)
            ax.text(0.01, lvl, f"{lvl} %", fontsize=7, va="bottom", color="gray", transform=ax.get_yaxis_transform())
        if not pts:
            ax.text(0.5, 0.5, "no finite errors to draw\n(not measured, or a reference of 0)", ha="center",
                    transform=ax.transAxes, color="gray")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s)")
        ax.set_title(title, fontsize=9)
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        if pts:
            ax.legend(fontsize=7, loc="best")
    axes[0].set_ylabel(f"|error| of {quantity} (%; {quantity} in {unit})")
    fig.suptitle(f"{LABELS.get(quantity, quantity)}: run time against error "
                 "(larger marker, black edge: the knob's default value)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def ensemble_plot(path, lattice_path, out):
    """Mean ± sample std over grain seeds against the mesh size, a line per platen velocity, one
    panel per quantity; the frontal-Delaunay lattice's means (bench/results/frontal_lattice/) in
    gray, where they were measured."""
    rows = read_csv(path)
    lattice = read_csv(lattice_path) if os.path.exists(lattice_path) else []
    panels = []
    for r in rows:
        k = (r["test"], r["quantity"], r["unit"])
        if k not in panels:
            panels.append(k)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 4.4), squeeze=False)
    for ax, (test, q, unit) in zip(axes[0], panels):
        for src, style, tag in ((lattice, ":", "frontal lattice, "), (rows, "-", "")):
            rs = [r for r in src if r["test"] == test and r["quantity"] == q]
            vels = sorted({float(r["velocity_m_s"]) for r in rs}, reverse=True)
            for v, color in zip(vels, ["tab:red", "tab:orange", "tab:blue", "tab:green"]):
                vr = sorted([r for r in rs if float(r["velocity_m_s"]) == v], key=lambda r: -float(r["mesh_mm"]))
                x = [float(r["mesh_mm"]) for r in vr]
                y = [float(r["mean"]) for r in vr]
                e = [float(r["std"]) if r["std"] not in ("", "nan") else 0.0 for r in vr]
                e = [0.0 if not math.isfinite(t) else t for t in e]
                ax.errorbar(x, y, yerr=e, fmt=style + "o", color="gray" if tag else color, capsize=3, ms=4,
                            alpha=0.7 if tag else 1.0,
                            label=f"{tag}v {v:g} m/s (n {'/'.join(sorted({r['n'] for r in vr}))})")
        ax.set_xscale("log")
        ticks = sorted({float(r["mesh_mm"]) for r in rows + lattice})
        ax.set_xticks(ticks)
        ax.set_xticklabels([f"{t:g}" for t in ticks])
        ax.minorticks_off()
        ax.invert_xaxis()
        ax.set_xlabel("mesh size (mm), finer to the right")
        ax.set_ylabel(f"{q} ({unit}): mean ± std over seeds")
        ax.set_title(f"{test}: {LABELS.get(q, q)}", fontsize=9)
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        ax.legend(fontsize=7)
    fig.suptitle("Mesh convergence over grain seeds, 40 x 20 mm granite (Delaunay mesh; gray: frontal lattice)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def kernels_plot(path, out):
    rows = read_csv(path)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    kernels = ["full step", "cell kernel", "node update", "sampled extra"]
    styles = {"1": "-", "2": "--"}
    for k, color in zip(kernels, ["black", "tab:blue", "tab:orange", "tab:green"]):
        for thr in sorted({r["threads"] for r in rows}):
            rs = sorted([r for r in rows if r["kernel"] == k and r["threads"] == thr], key=lambda r: float(r["cells"]))
            if not rs:
                continue
            ax.plot([float(r["cells"]) for r in rs], [float(r["ns_per_cell"]) for r in rs], styles.get(thr, ":"),
                    color=color, marker="o", label=f"{k}, {thr} thread{'s' if thr != '1' else ''}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cells")
    ax.set_ylabel("ns per cell per step (wall)")
    ax.set_title("cost per cell of each kernel, 150 x 60 mm at three mesh sizes", fontsize=9)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results", default=os.path.join(ROOT, "bench", "results"))
    ap.add_argument("--images", default=os.path.join(ROOT, "docs", "images"))
    a = ap.parse_args()
    os.makedirs(a.images, exist_ok=True)
    made = []
    for path in sorted(glob.glob(os.path.join(a.results, "accuracy_*.csv"))):
        q = os.path.basename(path)[len("accuracy_"):-len(".csv")]
        if q == "ensemble":
            continue
        out = os.path.join(a.images, f"perf_pareto_{q}.png")
        accuracy_plot(path, q, out)
        made.append(out)
    ep = os.path.join(a.results, "accuracy_ensemble.csv")
    if os.path.exists(ep):
        out = os.path.join(a.images, "perf_ensemble.png")
        ensemble_plot(ep, os.path.join(a.results, "frontal_lattice", "accuracy_ensemble.csv"), out)
        made.append(out)
    kp = os.path.join(a.results, "kernels.csv")
    if os.path.exists(kp):
        out = os.path.join(a.images, "perf_kernels.png")
        kernels_plot(kp, out)
        made.append(out)
    for m in made:
        print(m)


if __name__ == "__main__":
    main()
