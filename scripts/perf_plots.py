#!/usr/bin/python3
"""Plots of the performance page from bench/results/: for each quantity of bench_accuracy a
Pareto plot of run time against error (left: every knob against the reference run, finest mesh
and slowest loading; right: the knobs at the case's default mesh against the slowest loading at
that mesh), case defaults marked; and the cost per cell of each kernel against the cell count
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
            ax.text(0.5, 0.5, "not measured", ha="center", transform=ax.transAxes, color="gray")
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
        out = os.path.join(a.images, f"perf_pareto_{q}.png")
        accuracy_plot(path, q, out)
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
