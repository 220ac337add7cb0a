#!/usr/bin/python3
"""Draws a run's curves from its timeseries.csv: axial stress and broken bonds/angles against
axial strain (the paper's Fig. 5a style), and the energy account against time.

Usage: scripts/plot_curves.py OUT_DIR   (writes OUT_DIR/curves.png)
Uses Debian's python3-matplotlib, seen by /usr/bin/python3.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out_dir):
    with open(f"{out_dir}/timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{out_dir}/timeseries.csv has no rows")
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    strain = [100 * e for e in col("axial_strain")]
    t_ms = [1e3 * t for t in col("time_s")]
    fig, (ax, ae) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax.plot(strain, col("axial_stress_MPa"), color="k", label="axial stress")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa)")
    ab = ax.twinx()
    ab.plot(strain, col("broken_bonds"), color="tab:red", label="broken bonds (ε_r)")
    ab.plot(strain, col("broken_angles"), color="tab:blue", label="broken angles (ε_θ)")
    ab.set_ylabel("broken bonds / angles (count)")
    lines = ax.get_lines() + ab.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], loc="upper left", fontsize=8)
    ax.set_title(out_dir.rstrip("/").split("/")[-1])
    for key, label in [("external_work_J_per_m", "external work"), ("strain_energy_J_per_m", "strain"),
                       ("kinetic_energy_J_per_m", "kinetic"), ("damping_dissipation_J_per_m", "damping"),
                       ("rupture_energy_J_per_m", "rupture")]:
        ae.plot(t_ms, col(key), label=label)
    ae.set_xlabel("time (ms)")
    ae.set_ylabel("energy (J per m of thickness)")
    ae.legend(fontsize=8)
    ae.set_title("energy account")
    fig.tight_layout()
    fig.savefig(f"{out_dir}/curves.png", dpi=110)
    print(f"wrote {out_dir}/curves.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
