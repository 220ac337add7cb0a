#!/usr/bin/python3
"""Writes docs/performance.md from the benches' tables in bench/results/ (CSV and *_meta.json),
after drawing its images (scripts/perf_plots.py): run time against error, stability, kernel
throughput against the bandwidth bound, what each skip buys. Every figure on the page comes
from those files; rerun the benches (the page lists the commands), then this script.

    /usr/bin/python3 scripts/perf_page.py [--results bench/results] [--page docs/performance.md]
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import perf_plots  # noqa: E402

SUMMARY = []  # one line per key finding, gathered by the sections, printed at the top

QUANTITIES = [("UCS", "UCS", "MPa"), ("E", "Young's modulus E", "GPa"), ("sigma_t", "tensile strength σ_t", "MPa"),
              ("sfut_peak", "SFUT peak stress", "MPa"), ("sfut_ejected_ke", "SFUT ejected kinetic energy", "J/m")]


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def fnum(v, fmt="{:.3g}"):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v)
    if not math.isfinite(x):
        return "n/a"
    return fmt.format(x)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def lscpu():
    try:
        text = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return {}
    info = {}
    for line in text.splitlines():
        if ":" in line:
            k, v = line.split(":", 1)
            info[k.strip()] = v.strip()
    return info


def machine_section(results):
    info = lscpu()
    lines = ["## Machine, dates, load, commands", ""]
    lines.append(f"Every figure on this page was measured on the development VM: **{info.get('Model name', 'unknown')}**, "
                 f"{info.get('CPU(s)', '?')} logical CPUs ({info.get('Core(s) per socket', '?')} cores per socket, "
                 f"{info.get('Thread(s) per core', '?')} thread(s) per core, {info.get('Socket(s)', '?')} socket(s)), "
                 "a virtual machine shared with other work. The VM is not always on the same host: its triad "
                 "bandwidth read 17–25 GB/s (1–2 threads) up to 2026-12-17 and 38–40 GB/s (1 thread), 77 GB/s "
                 "(2 threads) on 2026-12-24, and its speed moves with it, so compare figures only within one "
                 "bench's run (each bench prints its triad; bench_step and bench_kernels compare the tiled and "
                 "the two-kernel step in the same process). Load averages (1, 5, 15 min) were read at the start and "
                 "the end of each bench; above about 0.7 on these 2 cores, wall times are inflated by other "
                 "processes, so the tables say the load next to them. Cell-steps (cells × steps) are the "
                 "load-independent measure of the work done.")
    lines.append("")
    rows = []
    for name in ["accuracy_ensemble", "accuracy_ucs", "accuracy_tension", "accuracy_sfut", "stability", "kernels",
                 "skips"]:
        m = read_json(os.path.join(results, f"{name}_meta.json"))
        if m:
            rows.append([f"`{m.get('command', '')}`", m.get("date", ""), m.get("threads", ""),
                         m.get("load_average_start", ""), m.get("load_average_end", "")])
        else:
            rows.append([f"bench_{name}", "not run", "", "", ""])
    lines.append(table(["bench (as run)", "date", "threads", "load at start", "load at end"], rows))
    lines += ["", "To regenerate everything (hours on this machine, most of it the 0.25 mm UCS runs; "
              "bench_accuracy and bench_ensemble keep every run in bench/results/accuracy_runs.tsv, keyed by a digest "
              "of the resolved case, and reuse it: delete that file after changing the code, or an interrupted sweep "
              "resumes):",
              "", "```sh",
              "cd /work/main   # the checkout",
              "cmake -S . -B build-perf -G Ninja -DCMAKE_BUILD_TYPE=Release -DKokkos_ROOT=$PWD/.deps/kokkos",
              "cmake --build build-perf",
              "export OMP_PROC_BIND=spread OMP_PLACES=threads",
              "# the ensemble over seeds (accuracy_ensemble.csv), two processes on the two cores (K = 0 and 1):",
              "B=build-perf/bench/bench_ensemble; export OMP_NUM_THREADS=1",
              "$B --tests ucs --meshes 0.25 --velocities 0.2,0.1 --seeds 1,2,3 --shard K/2",
              "$B --tests ucs,tension --meshes 2,1,0.5 --velocities 0.2,0.1,0.05 --shard K/2",
              "$B --tests tension --meshes 0.25 --velocities 0.2,0.1,0.05 --shard K/2",
              "$B --tables-only --meshes 2,1,0.5,0.25 --velocities 0.2,0.1,0.05",
              "# one knob at a time, seed 1 (accuracy_{UCS,E,sigma_t,sfut_peak,sfut_ejected_ke}.csv):",
              "build-perf/bench/bench_accuracy --tests ucs --ref-mesh 0.5 --ref-velocity 0.025",
              "build-perf/bench/bench_accuracy --tests tension --ref-mesh 0.5 --ref-velocity 0.025",
              "build-perf/bench/bench_accuracy --tests sfut --knobs mesh,velocity,at_default_mesh --sfut-ref-mesh 0.5 --sfut-ref-velocity 0.05",
              "OMP_NUM_THREADS=1 build-perf/bench/bench_stability                   # stability.csv",
              "build-perf/bench/bench_kernels                                       # kernels.csv (1 and 2 threads)",
              "OMP_NUM_THREADS=1 build-perf/bench/bench_skips --size-mm 1 --repeats 5   # skips.csv",
              "# nonlocal_screen.csv (by hand): gbdvib run cases/paper/calibrated_intact/tension.toml --set grains.seed=1 "
              "--set mesh.size_mm=0.5, and ucs.toml --set stop.steps=40000, each with this build and with the build "
              "before the screen (569f16f^), side by side, one thread each",
              "(build-perf/bench/bench_step --size-mm 0.25; bench/lammps/run.sh 0.25 400) > bench/results/bench_step.txt"
              "   # two kernels against the tiled step, then LAMMPS (apt-get install lammps)",
              "/usr/bin/python3 scripts/perf_page.py                                       # docs/images/perf_*.png and this page",
              "```", ""]
    return lines


def short_stop(reason):
    for start, short in [("stress fell below", "post-peak drop"), ("failure, then", "failure, then flight"),
                         ("the specimen failed before the release", "failed before the release"),
                         ("strain limit", "strain limit"), ("time limit", "time limit"), ("step limit", "step limit")]:
        if reason.startswith(start):
            return short
    return reason


def base_knob_name(knob):
    return knob.split("@")[0]


def best_within(rows, limit):
    """The row of least work (cell-steps: wall times were taken under different loads) within limit %."""
    ok = []
    for r in rows:
        try:
            e, w = abs(float(r["error_pct"])), float(r["cell_steps"])
        except ValueError:
            continue
        if math.isfinite(e) and e <= limit:
            ok.append((w, r))
    return min(ok, key=lambda x: x[0])[1] if ok else None


def scatter(rows):
    """Spread from perturbations that should not matter: at the reference mesh, the largest
    |q/q_default - 1| over the safety-factor and precision rows against the knob defaults."""
    d = [r for r in rows if r["knob"] == "velocity_m_s" and r["default"] == "1"]
    if not d:
        return None
    q0 = float(d[0]["quantity"])
    out = []
    for r in rows:
        if r["knob"] in ("safety_factor", "precision") and r["default"] != "1":
            try:
                out.append((abs(float(r["quantity"]) / q0 - 1) * 100, describe(r)))
            except (ValueError, ZeroDivisionError):
                pass
    return max(out) if out else None


def describe(r):
    return f"{r['knob'].split('@')[0]} = {r['value']}"


def sfut_notes(q, rows, meta):
    """What the SFUT rows can and cannot say: runs that failed at the release, runs with nothing ejected."""
    notes = []
    ucs = None
    for tok in meta.get("overrides", "").split():
        if tok.startswith("sfut.reference_ucs_MPa="):
            ucs = float(tok.split("=")[1])
    if q == "sfut_peak" and ucs:
        release = 0.8 * ucs
        def mesh_of(r):
            if "@" in r["knob"]:
                return r["knob"].split("@")[1].replace("mm", "")
            if r["knob"] == "mesh_mm":
                return r["value"]
            return fnum(meta.get("reference_mesh_mm"))
        at = [r for r in rows if abs(float(r["quantity"]) / release - 1) < 0.005]
        if at:
            meshes = sorted({mesh_of(r) for r in at}, key=float)
            notes.append(f"{len(at)} of {len(rows)} runs peak at the release stress itself ({release:g} MPa = 80 % of "
                         f"the given reference UCS {ucs:g} MPa): they fail at the release, and their peak says nothing "
                         f"about the knob (the runs at mesh {', '.join(meshes)} mm)")
    if q == "sfut_ejected_ke":
        zero = [r for r in rows if float(r["quantity"]) == 0.0]
        pos = [float(r["quantity"]) for r in rows if float(r["quantity"]) > 0]
        if zero:
            notes.append(f"{len(zero)} of {len(rows)} runs eject nothing (no fragment faster than the ejection speed)")
        if len(pos) > 1:
            notes.append(f"where something is ejected, the kinetic energy ranges from {min(pos):.3g} to {max(pos):.3g} J/m "
                         f"(a factor {max(pos) / min(pos):.0f}) over the settings measured: "
                         "a single run's ejected kinetic energy is not a usable figure at any setting measured here; "
                         "it needs many seeds")
    return notes


def test_claims():
    """The bounds tests/run/test_defaults_accuracy.cpp holds the defaults to (%), by quantity."""
    path = os.path.join(ROOT, "tests", "run", "test_defaults_accuracy.cpp")
    out = {}
    if os.path.exists(path):
        for line in open(path):
            for q, name in (("UCS", "kClaimedUcsErrorPct"), ("E", "kClaimedModulusErrorPct")):
                if line.strip().startswith("constexpr double " + name + " ="):
                    try:
                        out[q] = float(line.split("=")[1].split(";")[0])
                    except ValueError:
                        pass
    return out


def paired_loading_errors(rs, mesh, fast, slow):
    """Per seed, the error of the run at `fast` m/s against the same seed at `slow` m/s (%), at one
    mesh; the per-seed values of the ensemble table are in seed order."""
    def vals(v):
        g = [r for r in rs if r["mesh_mm"] == mesh and abs(float(r["velocity_m_s"]) - v) < 1e-12]
        return [float(x) for x in g[0]["values"].split(";")] if g and g[0]["values"] else []
    a, b = vals(fast), vals(slow)
    if not a or len(a) != len(b):
        return []
    return [100 * (x / y - 1) for x, y in zip(a, b)]


def lattice_runs_025(results):
    """The frontal lattice's UCS at 0.25 mm, 0.2 m/s, per seed, from its runs file (seed 1 is the
    case's own seed and has no grains.seed override)."""
    path = os.path.join(results, "frontal_lattice", "accuracy_runs.tsv")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            if r["test"] != "ucs":
                continue
            o = r["overrides"].split()
            if "mesh.size_mm=0.25" not in o:
                continue
            rest = [t for t in o if t != "mesh.size_mm=0.25"]
            seed = "1"
            if rest and rest[0] == "loading.platen_velocity_m_s=0.2" and len(rest) == 2 and rest[1].startswith("grains.seed="):
                seed = rest[1].split("=")[1]
            elif rest:
                continue
            out[seed] = float(r["peak_stress_MPa"])
    return out


def ensemble_section(results):
    rows = read_csv(os.path.join(results, "accuracy_ensemble.csv"))
    meta = read_json(os.path.join(results, "accuracy_ensemble_meta.json")) or {}
    lattice = read_csv(os.path.join(results, "frontal_lattice", "accuracy_ensemble.csv"))
    lines = ["## Mesh convergence over grain seeds", ""]
    lines.append(
        "One granite specimen's strength depends on where its grains fall as much as on the mesh: on the "
        "40 × 20 mm UCS specimen, four grain seeds at one setting spread the UCS by 10–15 %. A single run per "
        "setting (the one-knob tables below) cannot tell a mesh error from that spread, so `bench_ensemble` runs "
        "the same case over several seeds (`grains.seed`) at each mesh size and platen velocity and compares the "
        "ensemble means. The error of a mean is against the reference mean (finest mesh, slowest velocity measured "
        "there); its ± is the standard error of the difference of the two means. Cost is in cell-steps (cells × "
        "steps, the load-independent measure of work) and the mean wall time of a run on one thread at the load "
        "given. The loading error goes with the strain rate v/H: the case files' 0.2 m/s on this 40 mm specimen is "
        "5 /s, 2.5× the rate of cases/paper/ucs.toml on its own 100 mm (2 /s, nearest to the 0.1 m/s rows here), so "
        "the rows marked 'case defaults' overstate the paper cases' loading error.")
    lines.append("")
    if meta:
        lines.append(f"Runs: `{meta.get('command', 'bench_ensemble')}` and the calls listed in the commands above; "
                     f"specimen overrides `{meta.get('overrides', '')}`; last table written {meta.get('date', '')}, "
                     f"load average {meta.get('load_average_start', '')} → {meta.get('load_average_end', '')}.")
        lines.append("")
    # The lattice: why the default mesh is Delaunay.
    lat = [r for r in lattice if r["quantity"] == "UCS"]
    if lat:
        lines.append("### The frontal-Delaunay lattice (the mesh before this page's runs)")
        lines.append("")
        l025 = lattice_runs_025(results)
        extra = ""
        if l025:
            extra = (" At 0.25 mm and 0.2 m/s its single runs gave " + ", ".join(
                f"{v:.1f} MPa (seed {k})" for k, v in sorted(l025.items())) + ".")
        lines.append(
            "gmsh's frontal-Delaunay algorithm (6), which the code used before, meshes a rectangle as a near-perfect "
            "equilateral lattice, and the lattice's rows turn with the mesh size. On the 20 × 40 mm specimen its "
            "bond-orientation order |⟨e^{6iθ}⟩| is 0.26, 0.82, 0.79 and 0.95 at 2, 1, 0.5 and 0.25 mm, with one bond "
            "family vertical (along the load) at 1 and 0.25 mm and horizontal (across it) at 0.5 mm (measured with "
            "host/mesh/mesh.hpp's orientation_order). Cracks follow cell edges, so the UCS followed the lattice, not the "
            "mesh size:" + extra)
        lines.append("")
        lines.append(table(["mesh (mm)", "v (m/s)", "n seeds", "UCS mean (MPa)", "std (MPa)"],
                           [[r["mesh_mm"], r["velocity_m_s"], r["n"], fnum(r["mean"], "{:.1f}"),
                             fnum(r["std"], "{:.1f}")] for r in lat]))
        lines.append("")
        lines.append(
            "A factor of two in strength from the lattice's orientation is larger than any other knob on this page. "
            "The default is now gmsh's Delaunay algorithm (`mesh.algorithm = \"delaunay\"`; `\"frontal\"` keeps "
            "the lattice): orientation order below 0.05 at every size (tests/mesh/test_mesh.cpp), angles above 30°, about "
            "14 % more cells and an 18–23 % smaller stable step at the same size. `summary.json` gives the "
            "`mesh_orientation_order` of each run. Every table below is on the Delaunay mesh; the lattice's tables "
            "are kept in `bench/results/frontal_lattice/`.")
        lines.append("")
        SUMMARY.append(
            "**Mesh artefact found and removed**: gmsh's frontal-Delaunay lattice (the old mesh) put the UCS at "
            + ", ".join(f"{fnum(r['mean'], '{:.0f}')} MPa at {r['mesh_mm']} mm" for r in lat
                        if r["velocity_m_s"] == lat[-1]["velocity_m_s"])
            + f" (v {lat[-1]['velocity_m_s']} m/s, 4 seeds), following the lattice's orientation; the default mesh "
            "is now Delaunay, without a preferred direction.")
    if not rows:
        return lines + ["`bench_ensemble` has not been run on the current mesh.", ""]
    quantities = []
    for r in rows:
        k = (r["test"], r["quantity"], r["unit"])
        if k not in quantities:
            quantities.append(k)
    for test, q, unit in quantities:
        rs = [r for r in rows if r["test"] == test and r["quantity"] == q]
        ref = [r for r in rs if r["is_reference"] == "1"]
        name = dict((a, b) for a, b, _ in QUANTITIES).get(q, q)
        lines.append(f"### {name} ({unit}), {test}, over seeds")
        lines.append("")
        if ref:
            lines.append(f"Reference: mesh {ref[0]['mesh_mm']} mm, v {ref[0]['velocity_m_s']} m/s, mean "
                         f"**{fnum(ref[0]['mean'], '{:.4g}')} {unit}** ± {fnum(ref[0]['sem'], '{:.2g}')} (standard error, "
                         f"n {ref[0]['n']}).")
            lines.append("")
        trs = []
        for r in rs:
            tag = " (case defaults)" if r["is_default"] == "1" else (" (reference)" if r["is_reference"] == "1" else "")
            trs.append([r["mesh_mm"] + tag, r["velocity_m_s"], r["n"], fnum(r["mean"], "{:.4g}"), fnum(r["std"], "{:.2g}"),
                        fnum(r["error_pct"], "{:+.1f}") + " ± " + fnum(r["error_sem_pct"], "{:.1f}"),
                        fnum(r["cell_steps_mean"], "{:.3g}"), fnum(r["wall_mean_s"], "{:.1f}"),
                        fnum(r["load_max"], "{:.1f}"), ", ".join(fnum(x, "{:.4g}") for x in r["values"].split(";") if x)])
        lines.append(table(["mesh (mm)", "v (m/s)", "n", f"mean ({unit})", f"std ({unit})", "error of the mean (%)",
                            "cell-steps per run", "wall per run (s)", "load (max)", f"per seed ({unit})"], trs))
        lines.append("")
        facts = []
        # Candidates: the reference mesh at any loading, or any mesh loaded no faster than the
        # reference. A coarser mesh loaded faster can land near the reference only because the
        # loading error (+) offsets the mesh error (-): not a setting to trust.
        vref = float(ref[0]["velocity_m_s"]) if ref else math.inf
        mref = ref[0]["mesh_mm"] if ref else ""
        cands = [r for r in rs if r["is_reference"] != "1" and r["error_pct"] not in ("", "nan")
                 and (r["mesh_mm"] == mref or float(r["velocity_m_s"]) <= vref * (1 + 1e-12))]
        for limit in (5, 1):
            ok = [r for r in cands if abs(float(r["error_pct"])) <= limit]
            if ok:
                b = min(ok, key=lambda r: float(r["cell_steps_mean"]))
                facts.append(f"the least work with the mean within {limit} % of the reference (at the reference mesh, or "
                             f"loaded no faster than the reference): mesh {b['mesh_mm']} mm at "
                             f"{b['velocity_m_s']} m/s ({fnum(b['error_pct'], '{:+.1f}')} ± "
                             f"{fnum(b['error_sem_pct'], '{:.1f}')} %, {fnum(b['cell_steps_mean'], '{:.2g}')} cell-steps, "
                             f"{fnum(b['wall_mean_s'], '{:.0f}')} s a run)")
            else:
                facts.append(f"no setting measured has its mean within {limit} % of the reference (at the reference mesh, "
                             "or loaded no faster than it; a coarser mesh loaded faster can land near it only by "
                             "the two errors' cancelling)")
        d = [r for r in rs if r["is_default"] == "1"]
        if d:
            facts.append(f"the case defaults (mesh {d[0]['mesh_mm']} mm, {d[0]['velocity_m_s']} m/s): "
                         f"{fnum(d[0]['error_pct'], '{:+.1f}')} ± {fnum(d[0]['error_sem_pct'], '{:.1f}')} %; one run's "
                         f"spread over seeds there is {fnum(100 * float(d[0]['std']) / float(d[0]['mean']), '{:.1f}')} % "
                         "(std / mean)")
        claims = test_claims()
        if d and q in claims:
            m = d[0]["mesh_mm"]
            for fast, slow in ((0.2, 0.05), (0.1, 0.025)):
                pe = paired_loading_errors(rs, m, fast, slow)
                if not pe:
                    continue
                worst = max(abs(x) for x in pe)
                line = (f"loading error of one run at the default mesh, {fast:g} m/s ({fast / 0.04:g} /s) against the "
                        f"same seed at {slow:g} m/s: " + ", ".join(f"{x:+.1f}" for x in pe) + f" % over the seeds, at "
                        f"most {worst:.1f} %")
                if fast == 0.1:
                    line += (f"; `tests/run/test_defaults_accuracy.cpp` holds seed 1 on this pair to {claims[q]:g} % and "
                             "refuses a case file that loads faster than 2.5 /s"
                             + (" (**below the measured worst: the claim is too tight**)" if claims[q] < worst else ""))
                facts.append(line)
        lines += ["- " + f for f in facts] + [""]
        if d and ref:
            SUMMARY.append(f"**{name}** ({test}, mean over seeds): the case defaults (mesh {d[0]['mesh_mm']} mm, "
                           f"{d[0]['velocity_m_s']} m/s) are {fnum(d[0]['error_pct'], '{:+.1f}')} ± "
                           f"{fnum(d[0]['error_sem_pct'], '{:.1f}')} % off the reference (mesh {ref[0]['mesh_mm']} mm, "
                           f"{ref[0]['velocity_m_s']} m/s); " + "; ".join(facts[:2]) + ".")
    lines += ["![Mesh convergence over grain seeds](images/perf_ensemble.png)", ""]
    lines += defaults_section(results, rows)
    return lines


def defaults_section(results, rows):
    """What the ensemble says about the defaults: the mesh trend and why, the loading error at the
    case files' rate, and the settings for 5 % and 1 %."""
    ucs = [r for r in rows if r["quantity"] == "UCS" and r["test"] == "ucs"]
    if not ucs:
        return []
    lines = ["### The defaults, from these tables", ""]
    ref = [r for r in ucs if r["is_reference"] == "1"]
    vref = ref[0]["velocity_m_s"] if ref else ""
    at_ref_v = [r for r in ucs if r["velocity_m_s"] == vref]
    trend = ", ".join(f"{fnum(r['mean'], '{:.1f}')} MPa at {r['mesh_mm']} mm" for r in at_ref_v)
    fr = read_csv(os.path.join(results, "interface_fraction.csv"))
    frac = ", ".join(f"{fnum(r['interface_fraction_pct'], '{:.0f}')} % at {r['mesh_mm']} mm" for r in fr)
    lines.append(
        f"- **The mesh.** At {vref} m/s the mean UCS is {trend}: it rises at every halving and is not converged at "
        "the paper's 0.25 mm. The weak phase is the interface cells (every cell a grain boundary cuts: its bonds "
        "follow the grain-boundary law), and their share of the specimen goes with the mesh size over the grain "
        f"size (D_g 2.23 mm): {frac} (`gbdvib grains`, bench/results/interface_fraction.csv). The paper calibrated "
        "its granite at 0.25 mm, so the reference here is the paper's model at the paper's mesh, not a mesh-free "
        "limit; a grain boundary of fixed width (not one cell) would be needed for mesh-independent strengths.")
    def row(m, v):
        g = [r for r in ucs if r["mesh_mm"] == m and abs(float(r["velocity_m_s"]) - v) < 1e-12]
        return g[0] if g else None
    q = row("1", 0.1)
    if q:
        e = [r for r in rows if r["quantity"] == "E" and r["mesh_mm"] == "1" and abs(float(r["velocity_m_s"]) - 0.1) < 1e-12]
        lines.append(
            f"- **The quick defaults** (1 mm; the case files load at 0.2 m/s: 2 /s on the 100 mm UCS and tension "
            f"specimens, 1.3 /s on the 150 mm SFUT, nearest the 0.1 m/s rows here): UCS {fnum(q['error_pct'], '{:+.1f}')} "
            f"± {fnum(q['error_sem_pct'], '{:.1f}')} % from the reference"
            + (f", E {fnum(e[0]['error_pct'], '{:+.1f}')} %" if e else "")
            + ", almost all of it the mesh. They stay: a UCS run of the paper's 100 × 50 mm specimen takes minutes on "
            "one core, which is what trying a case, a test or a trend over seeds needs; every case file says that "
            "its strengths are the quick mesh's. The loading rate is not what limits them: at 1 mm, 2.5 /s reads "
            "the same seed 4× slower within the bound that tests/run/test_defaults_accuracy.cpp holds (below).")
    r25 = row("0.25", 0.2)
    lines.append(
        "- **Within 5 % on UCS**: no coarser mesh than the paper's; at 0.25 mm the loading must be at most about "
        "2.5 /s (0.1 m/s on this 40 mm specimen, 0.25 m/s on the paper's 100 mm)"
        + (f": 5 /s reads {fnum(r25['error_pct'], '{:+.1f}')} ± {fnum(r25['error_sem_pct'], '{:.1f}')} %" if r25 else "")
        + ". The reference itself is at 2.5 /s; at 0.5 mm, 2.5 /s reads about 4 % above 0.6 /s (the one-knob table "
        "below), so the reference carries a loading error of that size.")
    lines.append(
        "- **Within 1 %**: 0.25 mm and at most about 0.6 /s (0.025 m/s here; on the 0.5 mm mesh 0.05 m/s and 0.025 "
        "m/s agree within 0.2 %, one seed). Not run at 0.25 mm over seeds here: each run is about 25 minutes on one "
        "core of this machine; it is a GPU's or a long bench's job.")
    lines.append("")
    SUMMARY.append("**Defaults**: the quick 1 mm mesh reads the UCS "
                   + (f"{fnum(q['error_pct'], '{:+.0f}')} %" if q else "well below")
                   + " from the paper's 0.25 mm (the interface cells are the weak phase and their share goes with the "
                   "mesh size); 5 % on UCS needs the paper's mesh at ≤ 2.5 /s, 1 % the same at ≤ 0.6 /s. The case files "
                   "keep 1 mm for trying things and say so.")
    return lines


def accuracy_section(results):
    studies = {}
    for test in ["ucs", "tension", "sfut"]:
        m = read_json(os.path.join(results, f"accuracy_{test}_meta.json"))
        if m:
            studies[test] = m
    lines = ["## Run time against error", ""]
    lines.append(
        "`bench_accuracy` runs the paper's granite (cases/granite.toml) through the paper's cases "
        "(cases/paper/ucs.toml, tension.toml, sfut.toml) on **smaller specimens than the paper's** — a 2-core "
        "machine cannot sweep 100 × 50 mm at 0.25 mm many times: **40 × 20 mm** (H × T) for UCS, E and "
        "direct tension, **60 × 30 mm** for the SFUT, whose release at 80 % of a reference UCS uses the value "
        "given below. Everything else is the case file's, changed by `--set` overrides one knob at a time. "
        "Each quantity's error is against a reference run (the finest mesh and slowest loading); a second set "
        "of rows varies the same knobs at the case's default mesh (1 mm) against the slowest loading at that "
        "mesh, which separates the loading and time-step errors from the mesh's. Wall time is the whole run "
        "(meshing, grains, model, time loop) on the thread count in the table above. These are single runs of "
        "the case's grain seed (1): differences below the seed spread of the ensemble above are not resolved, and "
        "the mesh's own error is the ensemble's to say. The reference here is 0.5 mm (0.25 mm for the UCS is in "
        "the ensemble). Read the case defaults' marker with care: on the UCS it lands a few % from the reference "
        "only because its loading error (faster, +) offsets its mesh error (coarser, −); each alone is 12–15 %.")
    lines.append("")
    srows = []
    for test, s in studies.items():
        srows.append([test, s.get("case", ""), f"`{s.get('overrides', '').strip()}`",
                      f"{fnum(s.get('default_mesh_mm'))} mm, {fnum(s.get('default_velocity_m_s'))} m/s, "
                      f"s {fnum(s.get('default_safety_factor'))}, {s.get('default_precision', '')}, "
                      f"α {fnum(s.get('default_damping'))}",
                      fnum(s.get("reference_mesh_mm")), fnum(s.get("reference_velocity_m_s")),
                      fnum(s.get("reference_cells"), "{:.0f}"), fnum(s.get("reference_wall_s"), "{:.1f}")])
    if srows:
        lines.append(table(["test", "case", "overrides", "case defaults (mesh, platen velocity, safety factor, "
                            "precision, damping)", "reference mesh (mm)", "reference platen velocity (m/s)",
                            "reference cells", "reference wall time (s)"], srows))
        lines.append("")
        lines.append("The rows 'at the default mesh' (knob@1mm) are against that mesh's slowest loading, half the "
                     "reference velocity.")
        lines.append("")
    for q, name, unit in QUANTITIES:
        rows = read_csv(os.path.join(results, f"accuracy_{q}.csv"))
        lines.append(f"### {name} ({unit})")
        lines.append("")
        if not rows:
            lines += ["Not measured in this run of the bench.", ""]
            continue
        ref = [r for r in rows if r["knob"] == "reference"]
        if ref:
            lines.append(f"Reference ({ref[0]['value']}): **{fnum(ref[0]['quantity'], '{:.4g}')} {unit}**, "
                         f"{fnum(ref[0]['wall_time_s'], '{:.1f}')} s.")
            lines.append("")
        vs_ref = [r for r in rows if r["against"] == "reference" and r["knob"] != "reference"]
        at_def = [r for r in rows if r["against"] != "reference" and not r["knob"].startswith("reference")]
        defaults = [r for r in vs_ref if r["knob"] == "mesh_mm" and r["default"] == "1"]
        facts = []
        if defaults:
            d = defaults[0]
            facts.append(f"the case defaults (mesh {d['value']} mm, every other knob at its default) are "
                         f"{fnum(d['error_pct'], '{:+.1f}')} % off the reference, in {fnum(d['wall_time_s'], '{:.1f}')} s")
        meshes = [r for r in vs_ref if r["knob"] == "mesh_mm"]
        if meshes:
            facts.append("the mesh alone (every other knob at its default): " + ", ".join(
                f"{r['value']} mm {fnum(r['error_pct'], '{:+.1f}')} %" for r in meshes))

        def cost(b):
            return (f"{describe(b)} ({fnum(b['error_pct'], '{:+.2f}')} %, {fnum(b['cell_steps'], '{:.2g}')} "
                    f"cell-steps, {fnum(b['wall_time_s'], '{:.1f}')} s)")
        for limit in (5, 1):
            b = best_within(vs_ref, limit)
            facts.append(f"the least work within {limit} % of the reference: " + (cost(b) if b else
                                                                                  "none of those measured"))
        for limit in (5, 1):
            b = best_within(at_def, limit)
            if at_def:
                facts.append(f"at the default mesh, the least work within {limit} % of its slowest loading: "
                             + (cost(b) if b else "none of those measured"))
        if q.startswith("sfut"):
            facts += sfut_notes(q, rows, studies.get("sfut", {}))
        sc = scatter(rows)
        if sc:
            facts.append(f"scatter: runs that differ from the defaults at the reference mesh only by a perturbation "
                         f"that should not matter (another safety factor, float) move {name} by up to {sc[0]:.1f} % "
                         f"({sc[1]}): fracture is chaotic, and a single run resolves no difference below that")
        if ref and vs_ref:
            # Which knobs matter, one at a time at the reference mesh (single runs, seed 1). The
            # defaults' own error against this reference is not quoted here: at the default mesh
            # the loading error (+) and the mesh error (-) can cancel, which says nothing of either.
            worst = {}
            base = [r for r in vs_ref if r["default"] == "1" and base_knob_name(r["knob"]) not in ("mesh_mm", "combo")]
            q0 = float(base[0]["quantity"]) if base else math.nan
            for r in vs_ref:
                k = base_knob_name(r["knob"])
                if k in ("mesh_mm", "combo") or r["default"] == "1":
                    continue
                e = 100 * (float(r["quantity"]) / q0 - 1)
                if math.isfinite(e) and (k not in worst or abs(e) > abs(worst[k][0])):
                    worst[k] = (e, r["value"])
            if worst:
                SUMMARY.append(f"**{name}, one knob at a time** (seed 1, mesh {ref[0]['value'].split(',')[0].replace('mesh ', '')}, "
                               "change from the run at the case defaults): "
                               + ", ".join(f"{k} {v} {e:+.1f} %" for k, (e, v) in
                                           sorted(worst.items(), key=lambda kv: -abs(kv[1][0])))
                               + " (the largest change per knob; every knob's other values are in its table).")
        lines += ["- " + f for f in facts]
        lines.append("")
        trs = []
        for r in rows:
            trs.append([r["knob"], r["value"] + (" (default)" if r["default"] == "1" else ""),
                        fnum(r["wall_time_s"], "{:.2f}"), fnum(r["quantity"], "{:.4g}"), fnum(r["error_pct"], "{:+.2f}"),
                        "reference" if r["against"] == "reference" else "slowest here",
                        fnum(r["cell_steps"], "{:.3g}"), fnum(r["load_1min"], "{:.2f}"), short_stop(r["stop_reason"])])
        lines.append(table(["knob", "value", "wall time (s)", f"{q} ({unit})", "error (%)", "against",
                            "cell-steps", "load (1 min)", "stopped by"], trs))
        lines += ["", f"![{name}: run time against error](images/perf_pareto_{q}.png)", ""]
    return lines


def section_start(results, table_name, title, bench):
    """A section's rows from bench/results/<table_name>.csv and its opening lines (a note when the
    bench has not been run)."""
    rows = read_csv(os.path.join(results, table_name + ".csv"))
    lines = [f"## {title}", ""]
    if not rows:
        lines += [f"`{bench}` has not been run.", ""]
    return rows, lines


def stability_section(results):
    rows, lines = section_start(results, "stability", "Numerical stability under stress", "bench_stability")
    if not rows:
        return lines
    lines.append(
        "`bench_stability`: (a) the largest stable time-step safety factor s_max (dt = s · 2/ω_Gershgorin), by "
        "bisection on `solver.safety_factor` to 0.002 (stable: no blow-up over 4000 steps of UCS loading, 20 × "
        "10 mm at 0.5 mm), for each mineral alone and the granite with its grain boundaries, with the case's "
        "damping α = 0.7 and undamped; the undamped free-body theory is ω_Gershgorin/ω_max (ω_max from power "
        "iteration); (b) 10^6 undamped steps of free vibration from a pre-strain; (c) meshes read from .msh "
        "files; (d) a free body rotated, spinning and flying. Equivalent strain: √(2U/(E·area)) of the strain "
        "energy U.")
    lines.append("")
    trs = [[r["part"], r["case"], r["measured"], r["unit"], r["expected"], r["verdict"], r["note"]] for r in rows]
    lines.append(table(["part", "case", "measured", "unit", "expected", "verdict", "note"], trs))
    lines.append("")
    damped, pairs = [], []
    by_case = {}
    for r in rows:
        if r["part"] in ("a", "c") and r["unit"] == "s_max":
            base, _, alpha = r["case"].rpartition(", damping ")
            try:
                by_case.setdefault(base, {})[alpha] = float(r["measured"])
            except ValueError:
                pass
    for base, v in by_case.items():
        damped += [(x, f"{base}, damping {a}") for a, x in v.items() if a != "0"]
        for a, x in v.items():
            if a != "0" and "0" in v:
                pairs.append((v["0"] / x, float(a)))
    und = []
    for base, v in by_case.items():
        if "0" in v:
            for r in rows:
                if r["case"] == f"{base}, damping 0" and "omega_Gershgorin/omega_max = " in r["note"]:
                    und.append(100 * (v["0"] / float(r["note"].split("= ")[1]) - 1))
    if und:
        lines.append(f"- The undamped limits lie {min(und):+.0f} to {max(und):+.0f} % from ω_Gershgorin/ω_max of the "
                     "free body: the runs hold their platen nodes, ω_max is taken without them.")
    fails = [r for r in rows if r["verdict"] != "ok"]
    SUMMARY.append(f"**Stability**: {len(rows) - len(fails)} of {len(rows)} checks as expected"
                   + (" (not: " + "; ".join(r["case"] for r in fails) + ")" if fails else "") + ".")
    if damped:
        lo = min(damped)
        SUMMARY.append(f"**Time step**: the lowest stable safety factor measured with damping 0.7 is {lo[0]:.3f} "
                       f"({lo[1]}); the default 0.9 is {100 * (lo[0] - 0.9) / lo[0]:.1f} % below it.")
        lines.append(f"- The lowest measured limit with damping is s_max = {lo[0]:.3f} ({lo[1]}): the default 0.9 "
                     f"sits {100 * (lo[0] - 0.9) / lo[0]:.1f} % below it.")
    if pairs:
        rs = [p[0] for p in pairs]
        alpha = pairs[0][1]
        lines.append(f"- Undamped over damped limits: {min(rs):.3f} to {max(rs):.3f}, against √(1 + α) = "
                     f"{math.sqrt(1 + alpha):.3f} for α = {alpha:g}. Local damping F_d = −α|F| sign(v) adds to the "
                     "force in the mode that goes unstable first (neighbouring nodes in antiphase, where sign(F) = "
                     "−sign(v) at every step): the effective stiffness is (1 + α) K there, and the stable step "
                     "shrinks by √(1 + α). The Gershgorin bound knows nothing of damping, so with α = 0.7 the "
                     "default 0.9 keeps a margin of a few per cent to 10 %, not the margin the bound suggests.")
    lines.append("")
    return lines


def summary_lammps(text):
    """bench_step's tiled double rows against the LAMMPS baseline run beside them (bench/lammps/run.sh)."""
    ours = dict(re.findall(r"^(\d)\s+double-tiled\s+(\S+)", text, re.M))
    lammps = dict(re.findall(r"^(\d)\s+\S+\s+(\S+)\s+\S+\s*$", text.split("LAMMPS", 1)[-1], re.M)) if "LAMMPS" in text else {}
    pairs = [(t, float(ours[t]), float(lammps[t])) for t in sorted(ours) if t in lammps]
    if pairs:
        SUMMARY.append("**Against LAMMPS** (bench_step's tiled step, double, 380,660 cells, against LAMMPS's harmonic "
                       "bond + angle lattice of as many triangles, bench/lammps/run.sh, same machine, same session): " +
                       ", ".join(f"{t} thread(s) / rank(s): {o:.3g} against {l:.3g} cell-steps/s ({o / l:.2f}×)"
                                 for t, o, l in pairs) + ".")


def kernels_section(results):
    rows, lines = section_start(results, "kernels", "Kernels against their bound", "bench_kernels")
    if not rows:
        return lines
    lines.append(
        "`bench_kernels`: the SFUT specimen 150 × 60 mm of feldspar (triangles, double, rough platens, damping "
        "0.7), at three mesh sizes, one child process per thread count. Kernels: the cell "
        "kernel (`Engine::compute_forces`), the node update (`advance`), 'full step' the two one after the other, "
        "'tiled step' the two in one pass over tiles of 2,048 cells (`Engine::step`, kernels/fused_step.hpp: "
        "each tile's cells, then the nodes no later cell reads, while the tile is in cache; the same bits), and "
        "the extra cost of a sampled step "
        "(`advance_sampled` − `advance`: the cell kernel in energy mode and every reduction); 'step, sample every "
        "200' is what a run takes: 199 tiled steps and one sampled step (cell kernel and `advance_sampled`) in "
        "200. Bytes per cell are the "
        "compulsory traffic counted from kernels/cell_forces.hpp and kernels/node_update.hpp (each array "
        "element once per step; node data once per node, so scaled by nodes/cells; write-allocate not counted); "
        "flops are counted from the same code, a square root and a division as one each. The cell kernel, per "
        "triangle: 3 node ids, the rupture mask, per bond l0, A, e0 (x, y) and its material byte, per angle λ "
        "and its material byte, 6 force slots written (198 B + 16 B per node); 168 flops. The node update, per "
        "free node: its id, CSR pointer, per slot (~6) the slot id and 2 forces, mass, x, y, vx, vy and the "
        "damping account read and written (~220 B); ~38 flops.")
    lines.append("")
    step = os.path.join(results, "bench_step.txt")
    if os.path.exists(step):
        lines.append("`bench_step` (the full step as a run takes it, double and float, 1 and 2 threads; "
                     "bench/results/bench_step.txt, quiet machine):")
        lines += ["", "```"] + [l.rstrip() for l in open(step) if l.strip() and "Kokkos" not in l
                                and not l.startswith("  ")] + ["```", ""]
    if any(r["cells"] == "332640" for r in rows):
        lines.append("These kernel figures were measured on gmsh's frontal-Delaunay lattice (332,640 triangles at "
                     "0.25 mm), before the Delaunay mesh became the default (about 380,000 triangles at the same "
                     "size, 14 % more cells). A kernel's cost per cell does not depend on the mesh's orientation; the "
                     "cost of a run per simulated time does (more cells, and an 18–23 % smaller stable step).")
        lines.append("")
    trs = []
    for r in rows:
        trs.append([r["threads"], fnum(r["mesh_mm"]), fnum(r["cells"], "{:.0f}"), r["kernel"],
                    fnum(r["cell_steps_per_s"], "{:.3g}"), fnum(r["ns_per_cell"], "{:.1f}"),
                    fnum(r["bytes_per_cell"], "{:.0f}"), fnum(r["flops_per_cell"], "{:.0f}"),
                    fnum(r["GB_per_s"], "{:.2f}"), fnum(r["pct_of_triad"], "{:.1f}"), fnum(r["GFLOP_per_s"], "{:.2f}")])
    lines.append(table(["threads", "mesh (mm)", "cells", "kernel", "cell-steps/s", "ns per cell", "bytes per cell",
                        "flops per cell", "GB/s", "% of triad", "GFLOP/s"], trs))
    lines.append("")
    seen = {}
    for r in rows:
        seen.setdefault(r["threads"], r)
    for thr, r in sorted(seen.items()):
        lines.append(f"- {thr} thread(s): triad bandwidth **{fnum(r['triad_GB_per_s'], '{:.1f}')} GB/s**; FMA "
                     f"throughput {fnum(r['fma_1chain_GFLOP_per_s'], '{:.2f}')} GFLOP/s with one dependent chain per "
                     f"work item, {fnum(r['fma_64chains_GFLOP_per_s'], '{:.2f}')} GFLOP/s with 64 independent chains "
                     "(compiled to scalar FMAs: the scalar peak; the packed cell kernel, in SIMD lanes, is not bound by it); "
                     f"load at start {r['load_start']}, at end {r['load_end']}.")
    # flatness of cost per cell over the sizes
    for thr in sorted({r["threads"] for r in rows}):
        for k in ["full step", "tiled step", "cell kernel", "node update"]:
            v = [float(r["ns_per_cell"]) for r in rows if r["threads"] == thr and r["kernel"] == k]
            c = [float(r["cells"]) for r in rows if r["threads"] == thr and r["kernel"] == k]
            if len(v) > 1:
                lines.append(f"- {k}, {thr} thread(s): {min(v):.1f} to {max(v):.1f} ns per cell over "
                             f"{min(c):.0f} to {max(c):.0f} cells (max/min {max(v) / min(v):.2f}).")
    big = max(float(r["cells"]) for r in rows)
    # bench_step's mesh (0.25 mm, where the targets are set) and the largest
    for size in sorted({float(r["cells"]) for r in rows if abs(float(r["mesh_mm"]) - 0.25) < 1e-3} | {big}):
        full = {r["threads"]: float(r["cell_steps_per_s"]) for r in rows
                if r["kernel"] == "step, sample every 200" and float(r["cells"]) == size}
        if full:
            SUMMARY.append("**Throughput** (as a run steps: tiled, sampled every 200) at " + f"{size:.0f} cells: " +
                           ", ".join(f"{v:.3g} cell-steps/s on {t} thread(s)" for t, v in sorted(full.items())) + ".")
    if os.path.exists(step):
        summary_lammps(open(step).read())
    for thr in sorted({r["threads"] for r in rows}):
        for k in ["cell kernel", "node update"]:
            rr = [r for r in rows if r["threads"] == thr and r["kernel"] == k and float(r["cells"]) == big]
            if not rr:
                continue
            r = rr[0]
            pct, gfl = float(r["pct_of_triad"]), float(r["GFLOP_per_s"])
            f1, f8 = float(r["fma_1chain_GFLOP_per_s"]), float(r["fma_64chains_GFLOP_per_s"])
            why = {"cell kernel": "its loads and the lanes' gathers (on a host 8 cells per work item in SIMD lanes, "
                                  "kernels/cell_pack.hpp: 3 square roots, 3 divisions and a rotation polynomial per "
                                  "triangle in ymm registers; a cell that ruptures or rotates far one by one)",
                   "node update": "the latency of its indirect gather (about 6 force slots per node through the "
                                  "CSR; at large sizes the slots, written a whole cell pass earlier, are out of "
                                  "cache), not bandwidth"}[k]
            where = ("near the bandwidth bound: memory-bound" if pct > 60 else
                     f"well below the bandwidth bound: limited by {why}" if pct < 35 else "between the two bounds")
            lines.append(f"- Where it stands, {k}, {thr} thread(s), {big:.0f} cells: {pct:.0f} % of the triad "
                         f"bandwidth and {gfl:.2f} GFLOP/s, {100 * gfl / f8:.0f} % of the scalar FMA peak: {where}.")
    lines += ["", "![cost per cell of each kernel](images/perf_kernels.png)", ""]
    return lines


def skips_section(results):
    rows = read_csv(os.path.join(results, "skips.csv"))
    lines = ["## What each skip buys", ""]
    if rows:
        lines.append(
            "`bench_skips`: each run with the skip on and off, interleaved, the best time of each kept; "
            "'identical' compares the final state digests and, for the sampling skip, every field of the rows "
            "both runs write (a run with every sample has every row). The sampling comparison ends both runs "
            "by a step count, since end criteria are checked at samples only. The held-node comparison runs "
            "the Engine directly: the platens' constraints as built against every node listed as held (the "
            "free ones with an empty mask), which moves all nodes through the held-node kernel and its branch.")
        lines.append("")
        trs = [[r["scene"], r["skipped"], r["cells"], r["steps"], fnum(r["on_s"], "{:.3f}"),
                fnum(r["off_s"], "{:.3f}"), fnum(r["gain"], "{:.2f}") + "×", r["identical"], r["note"]] for r in rows]
        lines.append(table(["scene", "skipped", "cells", "steps", "on (s)", "off (s)", "gain", "identical", "note"],
                           trs))
        lines.append("")
        same = {}
        for r in rows:
            if r["skipped"].startswith("contact criterion") or r["skipped"].startswith("crack faces"):
                same.setdefault(r["scene"], []).append(float(r["on_s"]))
        spread = [100 * (max(v) / min(v) - 1) for v in same.values() if len(v) > 1]
        if spread:
            floor = max(spread)
            lines.append(f"Noise floor: the contact and crack-face rows of one scene run the same case with every "
                         f"skip on; their best times differ by up to {floor:.1f} %, so gains within that are "
                         "not resolved.")
            small = [r for r in rows if abs(float(r["gain"]) - 1) * 100 <= floor]
            if small:
                lines.append("Within the noise floor: " + "; ".join(f"{r['skipped']} ({r['scene']})" for r in small)
                             + ". What these skips leave out is a test per cell or per bond on a mask word that is "
                             "zero in those scenes (no interface bit in a grain cell, no rupture bit before the "
                             "first rupture), or a per-node mask branch: exact, and too cheap to measure here.")
            lines.append("")
        SUMMARY.append("**Skips** (gain, identical bits): " + "; ".join(
            f"{r['skipped']} in {r['scene']}: {fnum(r['gain'], '{:.2f}')}×, {r['identical']}" for r in rows) + ".")
        lines.append(f"Load average {rows[0]['load_start']} at the start, {rows[0]['load_end']} at the end; "
                     f"best of {rows[0]['repeats']}.")
        lines.append("")
    else:
        lines += ["`bench_skips` has not been run.", ""]
    lines += nonlocal_screen_lines(results)
    lines += [
        "- **Not switchable, not measured:** no damping arithmetic in the free-node kernel when α = 0 (a template "
        "parameter chosen per step from α; there is no option to run the damped instance at α = 0).",
        "- **Not built:** compacted broken-bond lists (DESIGN.md's 'broken bonds compacted out of the active "
        "lists'). Broken bonds stay in their cells and are skipped by their bit in the cell's rupture mask; the "
        "engine has no compaction, so there is nothing to measure.",
        "- `tests/run/test_skips_bitwise.cpp` checks in CTest that every skip on gives the same bits as every skip "
        "off (state digest and every time-series field) on a granite UCS, a granite SFUT and a homogeneous case "
        "with every λ = 0, and the nonlocal screen on against off on the fifth calibration's granite in tension "
        "(double and float) and compression.", ""]
    return lines


def nonlocal_screen_lines(results):
    """The nonlocal screen on the full specimens (bench/results/nonlocal_screen.csv: runs of the CLI with the
    screen and without it, side by side)."""
    rows = read_csv(os.path.join(results, "nonlocal_screen.csv"))
    if not rows:
        return []
    lines = ["The nonlocal screen (kernels/nonlocal_screen.hpp) on the full specimens of the fifth calibration's "
             "cases (100 × 50 mm), the CLI's time loop with it and without it (the build before it), its "
             "bits the same (state digests):", ""]
    trs = [[r["scene"], r["cells"], r["steps"], fnum(r["off_loop_s"], "{:.1f}"), fnum(r["on_loop_s"], "{:.1f}"),
            fnum(r["gain"], "{:.2f}") + "×", r["identical"], r["averages_taken_pct"] + " %", r["how"]] for r in rows]
    lines.append(table(["run", "cells", "steps", "without (s)", "with (s)", "gain", "identical",
                        "averages taken", "how"], trs))
    lines.append("")
    lines.append("The average's share of a step grows with its neighbour lists (ℓ = 2 mm holds about 4× the cells "
                 "at 0.5 mm as at 1 mm), so the screen buys most on the finer meshes; at 1 mm what is left is "
                 "the virial pass over the interface cells and the screen's own two bin passes.")
    lines.append("")
    SUMMARY.append("**Nonlocal screen** (same bits): " + "; ".join(
        f"{r['scene']}: {fnum(r['gain'], '{:.2f}')}×" for r in rows) + ".")
    return lines


def approach_section(results):
    """The fast approach (loading.approach_velocity_m_s) against loading at 0.05 m/s throughout
    (bench/results/approach.csv, written by bench/readings/approach_table.py from readings.tsv)."""
    rows = read_csv(os.path.join(results, "approach.csv"))
    if not rows:
        return []
    lines = ["## What the fast approach buys", "",
             "`loading.approach_velocity_m_s` / `approach_stress_MPa` (ours, docs/model.md \"Loading\"): the elastic "
             "stage at 0.2 m/s up to a stress below the first crack, then the loading speed. Not the same bits "
             "(the state at the first crack differs by about 1e-8); the figures against the same seed at 0.05 m/s "
             "throughout, the fifth calibration at 1 mm (steps: the whole run, which ends at a post-peak stress, so "
             "their ratio also carries the post-peak's length):", ""]
    trs = [[r["run"], r["test"], r["seed"], r["loading"], r["steps"], r["steps_ratio"] and r["steps_ratio"] + "×",
            r["peak_stress_MPa"], r["peak_diff_pct"] and r["peak_diff_pct"] + " %", r["first_crack_MPa"],
            r["first_crack_diff_pct"] and r["first_crack_diff_pct"] + " %", r["youngs_modulus_GPa"]] for r in rows]
    lines.append(table(["run", "test", "seed", "loading", "steps", "fewer steps", "peak (MPa)", "peak against 0.05 m/s",
                        "first crack (MPa)", "first crack against 0.05 m/s", "E (GPa)"], trs))
    lines.append("")
    lines.append("Runs on the 2-core dev VM, one thread each, beside other runs (no wall times here: the steps are "
                 "the cost). The controls change the start's ramp only: what a perturbation that changes no physics "
                 "does to the UCS of one specimen once it cracks.")
    lines.append("")
    approach = [r for r in rows if r["steps_ratio"] and "control" not in r["loading"]]
    SUMMARY.append("**Fast approach** (0.2 m/s to 90 MPa, then 0.05 m/s): " + "; ".join(
        f"{r['test']} seed {r['seed']} {r['steps_ratio']}× fewer steps, peak {r['peak_diff_pct']} %"
        for r in approach if "90 MPa" in r["loading"]) + ".")
    return lines


def gpu_section():
    return [
        "## GPU", "",
        "**Not run.** No GPU was available in the session that produced this page, so there are no GPU figures. "
        "The CUDA build is compiled, not run, in CI (`scripts/cuda_compile`, called by `.ci/run`): "
        "`scripts/setup --cuda` builds Kokkos 3.4.01 with Serial + OpenMP + CUDA for sm_80 (Ampere; a Hopper GPU "
        "runs its PTX) from the same source, patched for CUDA 13 (and Kokkos' compiler launcher) by `scripts/kokkos-patches/`, and the preset "
        "`cuda-kernels` builds the kernels library and the kernel tests through nvcc. On the 2-core development "
        "machine (shared, nice 10), CUDA 13.0: the CUDA Kokkos in 500 s at one job (once per machine; its stamp "
        "names the patch set), the kernels and kernel tests in 292 s at two jobs.", "",
        "To measure on a machine with a CUDA GPU (the whole program: the preset `cuda` sends only the kernels "
        "through nvcc, the host files go to the host compiler):", "",
        "```sh",
        "scripts/setup --cuda",
        "cmake --preset cuda && cmake --build build-cuda",
        "(cd build-cuda && ctest -R kernels)                                 # the laws and the cell kernel on every backend, CUDA included",
        "build-cuda/bench/bench_kernels --threads 1 --out bench/results/gpu   # kernels and triad on the device",
        "build-cuda/bench/bench_step --threads 1                              # full step, double and float",
        "build-cuda/bench/bench_skips --out bench/results/gpu",
        "build-cuda/bench/bench_accuracy --tests ucs --knobs mesh,precision --out bench/results/gpu",
        "```", "",
        "(`--threads 1` only sets OMP_NUM_THREADS for the host side; the kernels run on the GPU.)", ""]


STALE = ("**Stale accuracy figures.** The accuracy tables (ensemble, one knob at a time, the defaults' error) were measured with the readings before 2026-12-16: the boundary contact area, E_gb over whole interface bonds, no platen ramp. The defaults are now the tributary contact area, the boundary layer and a 0.2 ms ramp in every lab case (docs/model.md); tests/run/test_defaults_accuracy.cpp pins the old readings until `build/bench/bench_ensemble` and `build/bench/bench_accuracy` are rerun. The stability, kernel and skip figures do not depend on these readings.")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results", default=os.path.join(ROOT, "bench", "results"))
    ap.add_argument("--page", default=os.path.join(ROOT, "docs", "performance.md"))
    ap.add_argument("--images", default=os.path.join(ROOT, "docs", "images"))
    a = ap.parse_args()
    sys.argv = [sys.argv[0], "--results", a.results, "--images", a.images]
    perf_plots.main()
    lines = ["# Performance: run time against error, stability, kernels, skips", "",
             "Written by `scripts/perf_page.py` from the benches' outputs in `bench/results/` (do not edit by hand: "
             "rerun the benches and the script).", "",
             STALE, ""]
    body = machine_section(a.results) + ensemble_section(a.results) + accuracy_section(a.results)
    body += stability_section(a.results)
    body += kernels_section(a.results) + skips_section(a.results) + approach_section(a.results) + gpu_section()
    lines += ["## Summary", ""] + ["- " + x for x in SUMMARY]
    lines += ["- **GPU**: not run (no GPU in this session); the CUDA build is compiled in CI (kernels and kernel tests through nvcc); the commands are at the end.", ""]
    lines += body
    with open(a.page, "w") as f:
        f.write("\n".join(lines))
    print(a.page)


if __name__ == "__main__":
    main()
