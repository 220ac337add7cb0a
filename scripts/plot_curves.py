#!/usr/bin/python3
"""Draws a run's curves from its timeseries.csv: axial stress and broken bonds/angles against
axial strain (the paper's Fig. 5a style) with the run's events marked, the energy account
against time and, for a rock-burst run (columns ejected_kinetic_energy_J_per_m and
ejected_fragments), the kinetic energy of the ejected fragments against time with the release
(the first row of phase "unloading") marked.

Usage: scripts/plot_curves.py OUT_DIR   (writes OUT_DIR/curves.png)
Events come from OUT_DIR/snapshots.h5 (its non-interval snapshots) when it is there, else from
the curve itself (peak, release, end). Uses Debian's python3-matplotlib (and python3-h5py for
the events), seen by /usr/bin/python3.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EVENT_MARKERS = {"peak": "v", "post_peak": "s", "release": "D", "failure": "X", "end": "o", "interrupt": "P"}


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


def main(out_dir):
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
        ax.plot([100 * e], [s], linestyle="none", marker=EVENT_MARKERS.get(name, "*"), markersize=7,
                markerfacecolor="gold", markeredgecolor="k", label=f"{name} ({s:.1f} MPa)")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa)")
    ab = ax.twinx()
    ab.plot(strain, col("broken_bonds"), color="tab:red", label="broken bonds (ε_r)")
    ab.plot(strain, col("broken_angles"), color="tab:blue", label="broken angles (ε_θ)")
    ab.set_ylabel("broken bonds / angles (count)")
    lines = ax.get_lines() + ab.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], loc="upper left", fontsize=7)
    ax.set_title(out_dir.rstrip("/").split("/")[-1])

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
    fig.savefig(f"{out_dir}/curves.png", dpi=110)
    print(f"wrote {out_dir}/curves.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
