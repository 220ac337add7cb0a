#!/usr/bin/python3
"""Draws a run's curves from its timeseries.csv: axial stress and the cracks of the four classes
(intra-/inter-granular, tensile/shear) against axial strain (the paper's Figs. 5a and 6a), the
case and mesh in the title (from summary.json), the peak and the release marked apart (each
its own marker, colour and line, so that an SFUT whose release is its peak shows both); the
energy account against time and, for a rock-burst run (columns ejected_kinetic_energy_J_per_m
and ejected_fragments), the kinetic energy of the ejected fragments against time with the
release (the first row of phase "unloading") marked.

Usage: scripts/plot_curves.py OUT_DIR   (writes OUT_DIR/curves.png)
Events come from OUT_DIR/snapshots.h5 (its non-interval snapshots) when it is there, else from
the curve itself (peak, release, end). Uses Debian's python3-matplotlib (and python3-h5py for
the events), seen by /usr/bin/python3.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EVENT_MARKERS = {"peak": "v", "post_peak": "s", "release": "D", "failure": "X", "end": "o", "interrupt": "P"}
# peak and release stand apart: their own colour, a vertical line each, the release's marker
# hollow and larger, so that it rings the peak's where the two coincide
EVENT_STYLE = {"peak": dict(color="tab:red", markersize=8, markerfacecolor="tab:red", linestyle=":"),
               "release": dict(color="tab:blue", markersize=12, markerfacecolor="none", linestyle="--")}
# the four crack classes, in the colours of `gbdvib pictures` (host/pictures/failure_picture.cpp)
CRACK_CLASSES = [("intra_tensile", "intra-granular tensile", (0.89, 0.10, 0.11)),
                 ("intra_shear", "intra-granular shear", (1.00, 0.50, 0.00)),
                 ("inter_tensile", "inter-granular tensile", (0.10, 0.30, 0.95)),
                 ("inter_shear", "inter-granular shear", (0.75, 0.00, 0.75))]


def title_of(out_dir):
    """"case: mesh" from the run's summary.json (its resolved case and cell counts), else the
    folder's name."""
    name = out_dir.rstrip("/").split("/")[-1]
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return name
    case = s.get("resolved_case", {}) or {}
    name = (case.get("case", {}) or {}).get("name") or case.get("name") or name
    mesh = case.get("mesh", {}) or {}
    parts = []
    if mesh.get("file"):
        parts.append(f"mesh {os.path.basename(str(mesh['file']))}")
    elif "size_mm" in mesh:
        parts.append(f"mesh {mesh['size_mm']:g} mm")
    if "cells" in s:
        parts.append(f"{s['cells']} cells")
    if s.get("mesh_algorithm") and not mesh.get("file"):
        parts.append(str(s["mesh_algorithm"]))
    return f"{name}: " + ", ".join(parts) if parts else name


def release_time(rows):
    """Time (s) of the first row of phase "unloading", or None."""
    for r in rows:
        if r.get("phase") == "unloading":
            return float(r["time_s"])
    return None


def events_of(out_dir, rows, col):
    """[(name, strain (1), stress (MPa))]: the snapshot file's events, and the curve's own peak,
    release and end where the file has none of that name (the peak is known only afterwards)."""
    ev = []
    path = os.path.join(out_dir, "snapshots.h5")
    if os.path.exists(path):
        try:
            import h5py
            with h5py.File(path, "r") as f:
                for name in sorted(f.get("snapshots", {})):
                    a = f["snapshots"][name].attrs
                    event = a["event"].decode() if isinstance(a["event"], bytes) else str(a["event"])
                    if event != "interval":
                        ev.append((event, float(a["strain"]), float(a["stress_MPa"])))
        except (ImportError, OSError, KeyError) as e:
            print(f"plot_curves: events not read from {path}: {e}", file=sys.stderr)
    names = {e[0] for e in ev}
    stress, strain = col("axial_stress_MPa"), col("axial_strain")
    k = max(range(len(stress)), key=stress.__getitem__)
    if "peak" not in names:
        ev.append(("peak", strain[k], stress[k]))
    if "release" not in names:
        for i, r in enumerate(rows):
            if r.get("phase") == "unloading":
                ev.append(("release", strain[i], stress[i]))
                break
    if "end" not in names:
        ev.append(("end", strain[-1], stress[-1]))
    return sorted(ev, key=lambda e: e[1])


def curves_figure(out_dir):
    """The figure of curves.png (the tests look into its axes)."""
    with open(f"{out_dir}/timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{out_dir}/timeseries.csv has no rows")
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    # the ejection panel for a rock-burst run: the columns, and a release or an ejection (other
    # tests write the columns as zeros)
    burst = ("ejected_kinetic_energy_J_per_m" in rows[0] and "ejected_fragments" in rows[0] and
             any(r.get("phase") == "unloading" or float(r["ejected_fragments"] or 0) > 0 for r in rows))
    strain = [100 * e for e in col("axial_strain")]
    t_ms = [1e3 * t for t in col("time_s")]
    t_release = release_time(rows)
    panels = 3 if burst else 2
    fig, axes = plt.subplots(1, panels, figsize=(5.5 * panels, 4.2))
    ax, ae = axes[0], axes[1]

    ax.plot(strain, col("axial_stress_MPa"), color="k", label="axial stress")
    for name, e, s in events_of(out_dir, rows, col):
        style = EVENT_STYLE.get(name, dict(color="0.3", markersize=7, markerfacecolor="gold", linestyle=None))
        ax.plot([100 * e], [s], linestyle="none", marker=EVENT_MARKERS.get(name, "*"), markersize=style["markersize"],
                markerfacecolor=style["markerfacecolor"], markeredgecolor=style["color"] if name in EVENT_STYLE else "k",
                markeredgewidth=1.5, label=f"{name} ({100 * e:.3g} %, {s:.1f} MPa)")
        if style["linestyle"]:
            ax.axvline(100 * e, color=style["color"], linestyle=style["linestyle"], linewidth=1)
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa)")
    ab = ax.twinx()
    if all(k in rows[0] for k, _, _ in CRACK_CLASSES):
        for key, label, colour in CRACK_CLASSES:
            ab.plot(strain, col(key), color=colour, label=label)
        ab.set_ylabel("cracks (count)")
    else:  # a time series from before the classes were written
        ab.plot(strain, col("broken_bonds"), color="tab:red", label="broken bonds (ε_r)")
        ab.plot(strain, col("broken_angles"), color="tab:blue", label="broken angles (ε_θ)")
        ab.set_ylabel("broken bonds / angles (count)")
    # the stress, its markers and the legend above the crack counts (a twin axis draws on top)
    ax.set_zorder(ab.get_zorder() + 1)
    ax.patch.set_visible(False)
    lines = [l for l in ax.get_lines() if not l.get_label().startswith("_")] + ab.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], loc="best", fontsize=7, framealpha=0.9)
    ax.set_title(title_of(out_dir), fontsize=10)

    for key, label in [("external_work_J_per_m", "external work"), ("strain_energy_J_per_m", "strain"),
                       ("kinetic_energy_J_per_m", "kinetic"), ("damping_dissipation_J_per_m", "damping"),
                       ("rupture_energy_J_per_m", "rupture")]:
        ae.plot(t_ms, col(key), label=label)
    if t_release is not None:
        ae.axvline(1e3 * t_release, color="0.4", linestyle="--", linewidth=1, label="release")
    ae.set_xlabel("time (ms)")
    ae.set_ylabel("energy (J per m of thickness)")
    ae.legend(fontsize=8)
    ae.set_title("energy account")

    if burst:
        ak = axes[2]
        ak.plot(t_ms, col("ejected_kinetic_energy_J_per_m"), color="tab:purple",
                label="kinetic energy of ejected fragments")
        ak.set_xlabel("time (ms)")
        ak.set_ylabel("kinetic energy of ejected fragments (J per m)")
        af = ak.twinx()
        af.step(t_ms, col("ejected_fragments"), where="post", color="tab:green", label="ejected fragments")
        af.set_ylabel("ejected fragments (count)")
        if t_release is not None:
            ak.axvline(1e3 * t_release, color="0.4", linestyle="--", linewidth=1,
                       label=f"release ({1e3 * t_release:.3g} ms)")
        lines = ak.get_lines() + af.get_lines()
        ak.legend(lines, [l.get_label() for l in lines], loc="upper left", fontsize=8)
        ak.set_title("kinetic energy of ejected fragments against time")

    fig.tight_layout()
    return fig


def main(out_dir):
    curves_figure(out_dir).savefig(f"{out_dir}/curves.png", dpi=110)
    print(f"wrote {out_dir}/curves.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
