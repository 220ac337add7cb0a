#!/usr/bin/python3
"""Writes docs/paper-comparison.md: the paper's figures beside ours, from the study outputs of
cases/paper/studies/ (out/study/<name>/study_summary.csv, hoek_brown.json).

Usage: scripts/paper_comparison.py [STUDY_ROOT] [OUTPUT_MD]
       (defaults: out/study and docs/paper-comparison.md)
The calibrated granites' studies are read from the tables kept in bench/results/paper_studies/, the
closing section from its where_ours_differs.md. Where OUTPUT_MD exists, a study whose outputs are
not at hand keeps the section that page had (scripts/page_sections.py), and the header names them;
so `scripts/paper_comparison.py bench/results/paper_studies` regenerates the page from the repository.
A study that has not been run is listed with the command that runs it. Nothing here is tuned:
the numbers are what the runs computed.
"""
import csv
import glob
import json
import math
import os
import platform
import subprocess
import sys
from datetime import date

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_bounded  # noqa: E402  (beside this script)
import page_differs  # noqa: E402
import page_sections  # noqa: E402
from study_mesh import mesh_line, mesh_of  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_summary(root, name):
    path = os.path.join(root, name, "study_summary.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


def num(row, key):
    v = row.get(key, "")
    try:
        return float(v)
    except ValueError:
        return math.nan


def n_of(row, fig):
    """The runs a figure's mean is over: its own count where it has one (a per-run ratio leaves out
    the runs it cannot be taken of), else the combination's completed runs."""
    return num(row, fig + "_n") if fig + "_n" in row else num(row, "n")


def pm(row, fig, scale=1.0, digits=3):
    m, s, n = num(row, fig + "_mean") * scale, num(row, fig + "_std") * scale, n_of(row, fig)
    if math.isnan(m):
        return "–"
    if math.isnan(s):
        return f"{m:.{digits}g} (n = {int(n)})"
    return f"{m:.{digits}g} ± {s:.2g} (n = {int(n)})"


def command(study):
    return f"`build/gbdvib study cases/paper/studies/{study}.toml`"


def not_run(lines, study):
    lines.append(f"Not run yet on this machine: {command(study)}, then `scripts/paper_comparison.py`.\n")


def machine():
    model = ""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return f"{model or platform.processor()}, {os.cpu_count()} cores"


def lab_tests(root, lines):
    lines.append("## Direct tension and uniaxial compression (sections 3.2–3.3)\n")
    rows = load_summary(root, "paper_lab_tests")
    if rows is None:
        return not_run(lines, "lab_tests")
    by = {r["combination"].split("_")[0]: r for r in rows}
    t, u = by.get("tension"), by.get("ucs")
    lines.append(f"Ours: {command('lab_tests')} (H 100 mm, T 50 mm, 1 mm mesh, platen 0.2 m/s, seeds 1–3; mean ± sample standard deviation over the seeds). {mesh_line(root, 'paper_lab_tests')}\n")
    lines.append("| quantity | paper (simulated) | experiment | ours |")
    lines.append("|---|---|---|---|")
    if t:
        lines.append(f"| tensile strength σ_t (MPa) | 10.51 | 10.1 | {pm(t, 'peak_stress_MPa')} |")
        lines.append(f"| Young's modulus E, tension (GPa) | 33.75 | 35.5 | {pm(t, 'youngs_modulus_GPa')} |")
    if u:
        lines.append(f"| UCS (MPa) | 189.03 | 184.70 | {pm(u, 'peak_stress_MPa')} |")
        lines.append(f"| Young's modulus E, compression (GPa) | – | – | {pm(u, 'youngs_modulus_GPa')} |")
        lines.append(f"| UCS / σ_t | 18.0 | 18.3 | {num(u, 'peak_stress_MPa_mean') / num(t, 'peak_stress_MPa_mean'):.3g} |" if t else "")
    lines.append("")
    lines.append("E is the least-squares slope between 10 % and 50 % of the peak (summary.json names the method).\n")


def confined(root, lines):
    lines.append("## Confined compression and Hoek–Brown (section 3.4)\n")
    rows = load_summary(root, "paper_confined_series")
    if rows is None:
        return not_run(lines, "confined_series")
    lines.append(f"Ours: {command('confined_series')} (plane strain, σ3 on the lateral faces ramped over 1 ms and held 0.5 ms before the platen moves; seeds 1–2). {mesh_line(root, 'paper_confined_series')}\n")
    lines.append("| σ3 (MPa) | peak σ1, ours (MPa) | E (GPa) |")
    lines.append("|---|---|---|")
    for r in sorted(rows, key=lambda r: num(r, "loading.confining_pressure_MPa")):
        lines.append(f"| {num(r, 'loading.confining_pressure_MPa'):g} | {pm(r, 'peak_stress_MPa')} | {pm(r, 'youngs_modulus_GPa')} |")
    lines.append("")
    hb_path = os.path.join(root, "paper_confined_series", "hoek_brown.json")
    if os.path.exists(hb_path):
        with open(hb_path) as f:
            fit = json.load(f)["fits"][0]
        lines.append("| Hoek–Brown fit | paper (fit of the experiments) | ours (fit of the mean peaks) |")
        lines.append("|---|---|---|")
        lines.append(f"| σc (MPa) | 184.7 | {fit['sigma_c_MPa']:.4g} |")
        lines.append(f"| m_i | 23.2 | {fit['m_i']:.3g} |")
        lines.append(f"| RMS residual in σ1 (MPa) | – | {fit['rms_residual_MPa']:.3g} |")
        lines.append("")


TRENDS = [
    ("sfut_height_ratio", "paper_sfut_height_ratio", "geometry.height_mm", "H (mm) at T 30 mm",
     "lower H/T (5 → 2) turns tensile splitting into shear failure: the tensile/shear crack ratio should fall as H falls",
     "tensile_shear_ratio", +1),
    ("sfut_grain_size", "paper_sfut_grain_size", "grains.mean_size_mm", "D_g (mm)",
     "coarser grains (2.0 → 3.5 mm) make the burst more violent: the ejected mass and kinetic energy should rise with D_g",
     "max_ejected_kinetic_energy_J_per_m", +1),
    ("sfut_heterogeneity", "paper_sfut_heterogeneity", "grains.heterogeneity", "heterogeneity",
     "stronger heterogeneity makes the burst more violent and the failure area larger",
     "max_ejected_kinetic_energy_J_per_m", +1),
    ("sfut_grain_direction", "paper_sfut_grain_direction", "grains.direction", "grain direction",
     "vertically elongated grains make the burst stronger than horizontal ones",
     "max_ejected_kinetic_energy_J_per_m", +1),
]

FIGS = [("ejected_fragments", "ejected fragments", 1), ("ejected_mass_kg_per_m", "ejected mass (kg/m)", 1),
        ("ejected_kinetic_energy_J_per_m", "ejected KE (J/m)", 1),
        ("max_ejected_kinetic_energy_J_per_m", "max ejected KE over time (J/m)", 1),
        ("ejected_kinetic_energy_ratio", "ejected KE / strain energy at release", 1),
        ("tensile_shear_ratio", "tensile/shear cracks", 1), ("failure_area_fraction", "failure area fraction", 1),
        ("peak_stress_MPa", "peak stress (MPa)", 1)]


def verdict(rows, key, fig, expect):
    """expect: +1 when the paper's trend has `fig` rising with the parameter (for the grain
    direction: vertical above horizontal). The call is the difference of the end values' means
    against its standard error, sqrt(s1²/n1 + s2²/n2): reproduced where the paper's direction
    holds by more than 2 standard errors end to end (issue 12's criterion)."""
    pts = []
    for r in rows:
        if n_of(r, fig) > 0:
            pts.append((r.get(key, "").strip('"'), num(r, fig + "_mean"), num(r, fig + "_std"), n_of(r, fig)))
    if len(pts) < 2 or any(math.isnan(p[1]) for p in pts):
        return f"too few finished runs to say ({len(pts)} values)"
    try:
        pts.sort(key=lambda p: float(p[0]))
        lo, hi = pts[0], pts[-1]
        what = f"{fig} goes from {lo[1]:.3g} at {key} = {lo[0]} to {hi[1]:.3g} at {hi[0]}"
    except ValueError:  # the grain direction: vertical against horizontal
        d = {p[0]: p for p in pts}
        if "vertical" not in d or "horizontal" not in d:
            return "too few finished runs to say"
        lo, hi = d["horizontal"], d["vertical"]
        what = f"{fig} is {hi[1]:.3g} with vertical grains against {lo[1]:.3g} with horizontal ones"
    if lo[3] < 2 or hi[3] < 2 or math.isnan(lo[2]) or math.isnan(hi[2]):
        return what + " — fewer than two runs at an end value: no standard error, no verdict"
    ys = [p[1] for p in pts]
    monotone = all(b >= a for a, b in zip(ys, ys[1:])) or all(b <= a for a, b in zip(ys, ys[1:]))
    diff = hi[1] - lo[1]
    se = math.sqrt(hi[2] ** 2 / hi[3] + lo[2] ** 2 / lo[3])
    z = diff / se if se > 0 else (math.inf if diff > 0 else -math.inf if diff < 0 else 0.0)
    if abs(z) <= 2:
        call = "within 2 standard errors: not reproduced"
    elif (1 if diff > 0 else -1) == expect:
        call = "the paper's direction" + ("" if monotone else " end to end, but not monotone") + ": reproduced"
    else:
        call = "the opposite of the paper's direction: not reproduced"
    n = " ".join(f"{int(p)}" for p in (num(r, "n") for r in rows))
    return f"{what}: difference {diff:.3g} ± {se:.2g} (standard error, {z:+.1f} of it; runs per value: {n}) — {call}"


def trend_table(lines, rows, key, label, fig, expect, figs=None):
    """A trend study's figures per value, then the verdict on the paper's direction."""
    figs = FIGS if figs is None else figs
    lines.append("| " + label + " | " + " | ".join(h for _, h, _ in figs) + " |")
    lines.append("|---|" + "---|" * len(figs))
    for r in rows:
        lines.append(f"| {r.get(key, '').strip(chr(34))} | " + " | ".join(pm(r, f) for f, _, _ in figs) + " |")
    lines.append("")
    lines.append("Verdict: " + verdict(rows, key, fig, expect) + ".\n")


# The same trends on the calibrated granites (cases/paper/calibrated_cell/, calibrated_mc/), five
# seeds a value; their tables are kept in the repository (bench/results/paper_studies/).
CELL_STUDIES = os.path.join(ROOT, "bench", "results", "paper_studies")


def reading(lines, folder, name="reading.md"):
    """Our reading of a study, written by hand beside its tables (reading.md), kept with them."""
    path = os.path.join(folder, name)
    if os.path.exists(path):
        with open(path) as f:
            lines.append(f.read().strip() + "\n")


def friction_calibration(lines):
    """The granite calibrated with friction: the calibration's targets, and our reading."""
    folder = os.path.join(ROOT, "bench", "results", "calibration_cell_mc")
    lines.append("## The granite calibrated with friction (ours)\n")
    if not os.path.exists(os.path.join(folder, "calibration.csv")):
        lines.append("Not run yet: `build/gbdvib calibrate cases/paper/calibration/calibrate_granite_cell_mc.toml --jobs 2`.\n")
        return
    reading(lines, folder)
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_mc_platens"))
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_nonlocal"))
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_quasistatic"))
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_intact"))
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_paper_angles"))
    reading(lines, os.path.join(ROOT, "bench", "results", "calibration_bounded"))
    page_bounded.bounded_screen(lines, ROOT, readings_rows, hoek_brown)
    page_bounded.bounded_next(lines, ROOT, readings_rows, hoek_brown)
    failure_bands(lines)


BANDS = os.path.join(ROOT, "bench", "readings", "failure_band.plan")


def readings_rows(plan):
    """The rows of bench/results/readings.tsv whose labels a plan lists: {label: {figure: text}};
    the last row of a label wins (a rerun)."""
    wanted = []
    with open(plan) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                wanted.append(line.split()[0])
    got = {}
    with open(os.path.join(ROOT, "bench", "results", "readings.tsv")) as f:
        for line in f:
            cols = line.rstrip("\n").split("\t")
            if cols[0] in wanted:
                got[cols[0]] = dict(c.split("=", 1) for c in cols[3:] if "=" in c)
    return [(w, got[w]) for w in wanted if w in got]


def mean_sd(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return m, sd


def band_angle(deg):
    """A band's direction as a signed angle from the horizontal, in (−90, 90]: 170° is −10°."""
    return deg - 180.0 if deg > 90.0 else deg


def band_inclination(deg):
    """A band's inclination from the horizontal, in [0, 90]: a band and its mirror image alike
    (the two conjugate directions of a shear band), so that seeds average."""
    return abs(band_angle(deg))


def failure_bands(lines):
    """The failure band (host/analysis/failure_band.hpp) of the calibrations' tension and UCS
    runs: bench/readings/failure_band.plan's rows of readings.tsv, labels band_<granite>_<test>_<mesh>_seed<k>,
    tabulated where bench/results/failure_band/reading.md has its line "<!-- table -->"."""
    path = os.path.join(ROOT, "bench", "results", "failure_band", "reading.md")
    if not os.path.exists(BANDS) or not os.path.exists(path):
        return
    with open(path) as f:
        before, _, after = f.read().partition("<!-- table -->\n")
    lines.append(before.strip() + "\n")
    failure_band_table(lines)
    if after.strip():
        lines.append(after.strip() + "\n")


def failure_band_table(lines):
    """The table of failure_bands: one row per granite and test, mean ± s.d. over the seeds (per seed in brackets)."""
    groups = {}
    for label, f in readings_rows(BANDS):
        _, granite, test, mesh, seed = label.split("_")
        groups.setdefault((granite, test, mesh), []).append((seed[4:], f))
    if not groups:
        return
    names = {"mc2": "second calibration (cell reading)", "nl": "third calibration (tensile criterion over 2 mm)",
             "intact": "fifth calibration (over the intact cells, 0.05 m/s)"}
    lines += ["| granite, test (1 mm) | seeds | band inclination from the horizontal (°) | cracks in the band | its area | concentration "
              "(cracks / area) | coverage of its length | height of its midpoint / H | failure area fraction |",
              "|---|---|---|---|---|---|---|---|---|"]
    for (granite, test, mesh), runs in groups.items():
        def col(key, fmt, tr=float):
            vals = [tr(float(f[key])) for _, f in runs]
            m, sd = mean_sd(vals)
            per = " / ".join(fmt.format(v) for v in vals)
            return f"{fmt.format(m)} ± {fmt.format(sd)} ({per})" if len(vals) > 1 else per
        conc = [float(f["failure_band_share"]) / float(f["failure_band_area_fraction"]) for _, f in runs]
        cm, csd = mean_sd(conc)
        lines.append(f"| {names.get(granite, granite)}, {test} | {', '.join(s for s, _ in runs)} | "
                     f"{col('failure_band_angle_deg', '{:.0f}', band_inclination)} | {col('failure_band_share', '{:.2f}')} | "
                     f"{col('failure_band_area_fraction', '{:.3f}')} | {cm:.1f} ± {csd:.1f} | "
                     f"{col('failure_band_coverage', '{:.2f}')} | {col('failure_band_height_fraction', '{:.2f}')} | "
                     f"{col('failure_area_fraction', '{:.2f}')} |")
    lines.append("")


def calibrated_trends(lines, prefix, tag, root=CELL_STUDIES):
    """The four trends of a calibrated granite, from the tables kept in bench/results/paper_studies/."""
    for study, name, key, label, paper, fig, expect in [(prefix + t[0], prefix + t[0]) + t[2:] for t in TRENDS]:
        lines.append(f"### {label} ({tag})\n")
        lines.append(f"The paper: {paper}.\n")
        rows = load_summary(root, name)
        if rows is None:
            lines.append(f"Not run yet: {command(study)} (`--shard 1/2` and `2/2` beside it), then copy its "
                         f"study.csv and study_summary.csv to bench/results/paper_studies/{name}/.\n")
            continue
        lines.append(f"Ours: {command(study)} (release at " + pm(rows[0], "release_stress_MPa") + " MPa).\n")
        trend_table(lines, rows, key, label, fig, expect)
        reading(lines, os.path.join(root, name))


def cell_trends(lines, root=CELL_STUDIES):
    lines.append("## The rock burst on the cell-calibrated granite (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_cell/sfut.toml (grain_boundary.contact_stress = \"cell\"; "
                 "nearly intact at the release: 32 ruptured bonds at seed 1), H 150 mm, T 60 mm (T 30 mm in the H/T "
                 "study), 1 mm mesh, release of the right face at 80 % of its calibrated UCS (182.3 MPa), five "
                 "microstructures (seeds 1–5) per value. Tables from bench/results/paper_studies/<study>/.\n")
    calibrated_trends(lines, "calibrated_cell_", "cell-calibrated", root)
    lines.append("### The release: sudden, or a retreating wall (ours)\n")
    reading(lines, os.path.join(ROOT, "bench", "results", "sfut_release_wall"))


def mc_trends(lines, root=CELL_STUDIES):
    lines.append("## The rock burst on the granite calibrated with friction (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_mc/sfut.toml (E, σ_t, the UCS and m_i 19.7 reached at seed 1, "
                 "1 mm), H 150 mm, T 60 mm (T 30 mm in the H/T study), 1 mm mesh, loaded at 0.2 m/s to 80 % of its "
                 "UCS (186.4 MPa at seed 1), then the right face unloaded by a wall retreating at 0.2 m/s "
                 "(`sfut.release_speed_m_s`, ours: the sudden release makes this granite crack through at the "
                 "release stress; see the release section above), five microstructures (seeds 1–5) per value. "
                 "Verdicts: the difference of the end values' means against its standard error. Tables from "
                 "bench/results/paper_studies/<study>/.\n")
    calibrated_trends(lines, "calibrated_mc_", "calibrated with friction", root)


def mc2_trends(lines, root=CELL_STUDIES):
    lines.append("## The rock burst on the granite calibrated with friction, second calibration (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_mc2/sfut.toml (E, σ_t, the UCS and m_i 21.1 met over seeds 1–3 "
                 "at 1 mm; the local damping against the platens' stretch), H 150 mm, T 60 mm (T 30 mm in the H/T "
                 "study), 1 mm mesh, loaded at 0.2 m/s to 80 % of its UCS (185.5 MPa, the mean of seeds 1–3), then "
                 "the right face unloaded by a wall retreating at 0.2 m/s, five microstructures (seeds 1–5) per value. "
                 "Verdicts: the difference of the end values' means against its standard error. Tables from "
                 "bench/results/paper_studies/<study>/.\n")
    calibrated_trends(lines, "calibrated_mc2_", "second calibration", root)
    lines.append("### Against the mesh: seeds 1–3 at 1 and 0.5 mm (second calibration)\n")
    reading(lines, os.path.join(ROOT, "bench", "results", "calibrated_mc2_sfut_mesh"), "README.md")


OWN_UCS_FIGS = [("reference_ucs_MPa", "own UCS (MPa)", 1), ("release_stress_MPa", "release stress (MPa)", 1)]
# Released at their own UCS, specimens of different strength store different energies: the burst
# per joule stored (ours) is the largest ejected kinetic energy over the strain energy at the release.
PER_JOULE = ("max_ejected_per_release_energy", "max ejected KE / strain energy at release", 1)


def add_per_run_ratio(root, name, rows, fig, num_fig, den_fig):
    """Puts fig_mean and fig_std (over the completed runs of each combination, from study.csv) of
    num_fig / den_fig into the summary rows: a ratio per run, not a ratio of the means."""
    path = os.path.join(root, name, "study.csv")
    if not os.path.exists(path):
        return
    per = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            a, b = num(r, num_fig), num(r, den_fig)
            if r.get("status") == "completed" and not math.isnan(a) and b > 0:
                per.setdefault(r["label"].split("_seed=")[0], []).append(a / b)
    for row in rows:
        v = per.get(row.get("combination", ""), [])
        row[fig + "_n"] = str(len(v))
        if v:
            m, sd = mean_sd(v)
            row[fig + "_mean"], row[fig + "_std"] = str(m), str(sd)


def own_ucs_trends(lines, prefix, tag, root=CELL_STUDIES):
    """The trends with each specimen released at 80 % of its own UCS (`sfut_reference = "own_ucs"`)."""
    for study, name, key, label, paper, fig, expect in [(prefix + t[0] + "_own_ucs", prefix + t[0] + "_own_ucs") + t[2:]
                                                         for t in TRENDS]:
        if not os.path.exists(os.path.join(ROOT, "cases", "paper", "studies", study + ".toml")):
            continue
        lines.append(f"### {label}, each specimen released at 80 % of its own UCS ({tag})\n")
        rows = load_summary(root, name)
        if rows is None:
            lines.append(f"Not run yet: {command(study)} (`--shard 1/2` and `2/2` beside it), then copy its "
                         f"study.csv, study_summary.csv, reference_ucs.csv and reference_ucs_summary.csv to "
                         f"bench/results/paper_studies/{name}/.\n")
            continue
        lines.append(f"Ours: {command(study)}: before each SFUT its own specimen loaded uniaxially "
                     "(`sfut_reference = \"own_ucs\"`), the SFUT released at 80 % of that run's peak.\n")
        add_per_run_ratio(root, name, rows, PER_JOULE[0], "max_ejected_kinetic_energy_J_per_m",
                          "release_strain_energy_J_per_m")
        trend_table(lines, rows, key, label, fig, expect, OWN_UCS_FIGS + FIGS + [PER_JOULE])
        lines.append("Per joule stored: " + verdict(rows, key, PER_JOULE[0], expect) + ".\n")
        reading(lines, os.path.join(root, name))


def intact_trends(lines, root=CELL_STUDIES):
    lines.append("## The rock burst on the fifth calibration (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_intact/sfut.toml (E, σ_t, the UCS, the two-point Hoek–Brown and "
                 "all three crack onsets met over seeds 1–3 at 1 mm; the boundary tension averaged over the intact "
                 "cells within 2 mm), H 150 mm, T 60 mm (T 30 mm in the H/T study), 1 mm mesh, loaded at 0.05 m/s to "
                 "80 % of its UCS (185.2 MPa, the mean of seeds 1–3), then the right face unloaded by a wall "
                 "retreating at 0.2 m/s, five microstructures (seeds 1–5) per value. The studies after the H/T one "
                 "approach at 0.2 m/s up to 90 MPa before loading at 0.05 m/s (`loading.approach_velocity_m_s`, "
                 "ours; docs/model.md, \"Loading\"). Verdicts: the difference of the end values' means against its "
                 "standard error. Tables from bench/results/paper_studies/<study>/.\n")
    calibrated_trends(lines, "calibrated_intact_", "fifth calibration", root)
    own_ucs_trends(lines, "calibrated_intact_", "fifth calibration", root)


def paper_angles_trends(lines, root=CELL_STUDIES):
    """The rock burst on the sixth calibration: the fifth with the paper's angle law (β 0)."""
    if not os.path.exists(os.path.join(ROOT, "cases", "paper", "calibrated_paper_angles", "sfut.toml")):
        return
    lines.append("## The rock burst on the sixth calibration: the paper's angle law (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_paper_angles/sfut.toml (the fifth calibration with every "
                 "mineral's angle friction at 0, the boundary's cohesion and the angles' ε_θ refitted to the UCS: grains "
                 "that do not strengthen with the load they carry; \"Sixth calibration\" above), H 150 mm, T 60 mm, 1 mm mesh, "
                 "approached at 0.2 m/s up to 90 MPa, then loaded at 0.05 m/s to 80 % of each specimen's own UCS, "
                 "the right face unloaded by a wall retreating at 0.2 m/s. Verdicts: the difference of the end "
                 "values' means against its standard error. Tables from bench/results/paper_studies/<study>/.\n")
    own_ucs_trends(lines, "calibrated_paper_angles_", "sixth calibration", root)


def trends(root, lines):
    lines.append("## The rock burst: SFUT trends (section 4)\n")
    lines.append("The SFUT of cases/paper/sfut.toml: H 150 mm, T 60 mm (T 30 mm in the H/T study), 1 mm mesh, "
                 "platen 0.2 m/s, release of the right face at 80 % of our quick UCS (cases/paper/ucs.toml at 1 mm, seed 1; "
                 "the value each study ran with is given with it), damping 0.7 "
                 "before and 0.05 after the release, 2 ms of flight after failure; a fragment is ejected when it is "
                 "detached from the main body and its centre of mass moves out of the free face faster than 1 m/s. "
                 "Two microstructures (seeds 1–2) per value.\n")
    for study, name, key, label, paper, fig, expect in TRENDS:
        lines.append(f"### {label}\n")
        lines.append(f"The paper: {paper}.\n")
        rows = load_summary(root, name)
        if rows is None:
            not_run(lines, study)
            continue
        ucs = sorted(mesh_of(root, name)[1])
        lines.append(f"Ours: {command(study)} (release at 80 % of " + (", ".join(f"{u:g}" for u in ucs) or "?")
                     + f" MPa). {mesh_line(root, name)}\n")
        trend_table(lines, rows, key, label, fig, expect)


def ensemble_rows(path, quantity="UCS"):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r.get("quantity") == quantity]


def mesh_dependence(lines):
    """The UCS against the mesh over grain seeds, from bench_ensemble (bench/results)."""
    rows = ensemble_rows(os.path.join(ROOT, "bench", "results", "accuracy_ensemble.csv"))
    lattice = ensemble_rows(os.path.join(ROOT, "bench", "results", "frontal_lattice", "accuracy_ensemble.csv"))
    if not rows and not lattice:
        return None
    lines.append("## The UCS against the mesh (granite, 40 × 20 mm, over grain seeds)\n")
    lines.append("From `build/bench/bench_ensemble` (bench/results/accuracy_ensemble.csv; cases/paper/ucs.toml on a "
                 "40 × 20 mm specimen; mean ± sample standard deviation over the seeds; docs/performance.md has the "
                 "rest):\n")
    lines.append("| mesh | mesh size (mm) | platen velocity (m/s) | seeds | UCS (MPa) |")
    lines.append("|---|---|---|---|---|")
    for tag, rs in (("Delaunay (default)", rows), ("frontal lattice (old)", lattice)):
        for r in rs:
            lines.append(f"| {tag} | {r['mesh_mm']} | {r['velocity_m_s']} | {r['n']} | "
                         f"{float(r['mean']):.1f} ± {float(r['std']):.1f} |")
    lines.append("")
    at = {r["mesh_mm"]: float(r["mean"]) for r in rows if abs(float(r["velocity_m_s"]) - 0.2) < 1e-12}
    return at


CALIBRATION = os.path.join(ROOT, "bench", "results", "calibration")
PRINTED = [  # the paper's section 3.1, as printed: (key, value, unit)
    ("minerals.quartz.E_GPa", 20.26, "GPa"), ("minerals.feldspar.E_GPa", 8.45, "GPa"),
    ("minerals.biotite.E_GPa", 7.11, "GPa"), ("grain_boundary.E_GPa", 7.11, "GPa"),
    ("minerals.quartz.mu", 0.15, ""), ("minerals.feldspar.mu", 0.2, ""), ("minerals.biotite.mu", 0.3, ""),
    ("minerals.quartz.eps_r", 2.4e-3, ""), ("minerals.feldspar.eps_r", 3.6e-3, ""), ("minerals.biotite.eps_r", 4.1e-3, ""),
    ("minerals.quartz.eps_theta", 1.92e-3, "rad"), ("minerals.feldspar.eps_theta", 3.06e-3, "rad"),
    ("minerals.biotite.eps_theta", 3.28e-3, "rad"), ("grain_boundary.tensile_strength_MPa", 39.75, "MPa"),
    ("grain_boundary.cohesion_MPa", 45.0, "MPa"), ("grain_boundary.friction_deg", 28.0, "deg"),
]


def calibrated_values(path):
    """The calibrated keys of granite_calibrated.toml (its [[minerals]] by name, [grain_boundary])."""
    import tomllib  # noqa: F401  (Python 3.11)
    with open(path, "rb") as f:
        t = tomllib.load(f)
    v = {}
    for m in t.get("minerals", []):
        for k, x in m.items():
            if k != "name":
                v[f"minerals.{m['name']}.{k}"] = x
    for k, x in t.get("grain_boundary", {}).items():
        v[f"grain_boundary.{k}"] = x
    return v


def calibration(lines):
    """The calibration of the granite (bench/results/calibration/, from gbdvib calibrate)."""
    lines.append("## The calibrated granite (section 3.1)\n")
    cal_md = os.path.join(CALIBRATION, "calibration.md")
    toml_path = os.path.join(CALIBRATION, "granite_calibrated.toml")
    if not (os.path.exists(cal_md) and os.path.exists(toml_path)):
        lines += ["Not run yet: `build/gbdvib calibrate cases/paper/calibration/calibrate_granite.toml --jobs 2`, then "
                  "copy its calibration.csv, calibration.md and granite_calibrated.toml to bench/results/calibration/.", ""]
        return
    lines += ["`build/gbdvib calibrate cases/paper/calibration/calibrate_granite.toml --jobs 2` (100 × 50 mm, 1 mm, "
              "3 seeds per evaluation; the continuum elasticity, tributary contact area and boundary layer of "
              "docs/model.md). The paper's parameters as printed beside the calibrated ones:", "",
              "| parameter | printed | calibrated |", "|---|---|---|"]
    cal = calibrated_values(toml_path)
    for key, printed, unit in PRINTED:
        c = cal.get(key)
        lines.append(f"| `{key}` | {printed:g} {unit} | {'as printed' if c is None else f'{c:.4g} {unit}'} |")
    lines += ["", "What the calibration reached (its own report, `bench/results/calibration/calibration.md`):", ""]
    with open(cal_md) as f:
        body = f.read().split("\n")
    lines += ["> " + l if l else ">" for l in body if not l.startswith("# ")]
    lines.append("")
    mesh_check(lines)
    lines += [
        "Failure patterns of the calibrated granite (seed 1, 1 mm; `build/gbdvib run cases/paper/calibrated/tension.toml`, "
        "`.../ucs.toml`). Tension at the case's 0.05 m/s (left) and 4 × slower (`--set loading.platen_velocity_m_s=0.0125`, "
        "middle): one horizontal inter-granular macrocrack, but in the upper part of the specimen, nearer the moving "
        "platen (at 0.05 m/s within the top 15 %, at 0.0125 m/s at about 22 % of H from the top, σ_t 10.31 against 10.54 "
        "MPa): the loading is not yet quasi-static enough for the crack to find the middle, as the paper's does. UCS "
        "(right): damage spread through the specimen, mostly inter-granular tensile cracks (5,870 of 8,683), with a "
        "denser band from the upper left downwards, but no single through-going shear crack like the paper's Fig. 6b.", "",
        '<img src="images/calibrated_tension_failure.png" width="32%"> '
        '<img src="images/calibrated_tension_failure_slow.png" width="32%"> '
        '<img src="images/calibrated_ucs_failure.png" width="32%">', ""]
    sfut = os.path.join(CALIBRATION, "sfut_seed1_summary.json")
    if os.path.exists(sfut):
        f = json.load(open(sfut))["figures"]
        lines += [
            "The SFUT of the calibrated granite (`build/gbdvib run cases/paper/calibrated/sfut.toml`, 150 × 60 mm, "
            "1 mm, seed 1; `bench/results/calibration/sfut_seed1_summary.json`): released at "
            f"{f['release_stress_MPa']:.1f} MPa (0.8 × the calibrated UCS), peak {f['peak_stress_MPa']:.1f} MPa after the "
            f"release; {f['ejected_fragments']:.0f} fragments ejected ({1e3 * f['ejected_mass_kg_per_m']:.0f} g/m, up to "
            f"{f['max_ejection_speed_m_s']:.1f} m/s), the kinetic energy of what flies out of the face peaking at "
            f"{f['max_flying_kinetic_energy_J_per_m']:.0f} J/m ({f['max_ejected_kinetic_energy_J_per_m']:.0f} J/m in "
            f"detached fragments), {f['debris_count']:.0f} pieces of debris, a crater of {f['crater_area_mm2']:.0f} mm² "
            f"reaching {f['crater_depth_mm']:.1f} mm into the specimen. Unlike the paper's loading stage, bonds break "
            "before the release (1,796 at 150 MPa, the early inter-granular tensile cracks above), and the damage "
            f"spreads through {100 * f['failure_area_fraction']:.0f} % of the specimen rather than a V-shaped crater.", "",
            '<img src="images/calibrated_sfut_end.png" width="48%">', ""]


def mesh_check(lines):
    """The calibrated granite at the next finer mesh (cases/paper/studies/calibrated_mesh_*.toml)."""
    rows = []
    for test in ("tension", "ucs"):
        path = os.path.join(CALIBRATION, "mesh_check", f"calibrated_mesh_{test}_summary.csv")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for r in csv.DictReader(f):
                rows.append((test, r))
    if not rows:
        lines += ["The next finer mesh: not run yet (`gbdvib study cases/paper/studies/calibrated_mesh_tension.toml`, "
                  "`..._ucs.toml`; copy their study_summary.csv to bench/results/calibration/mesh_check/).", ""]
        return
    lines += ["At the next finer mesh (`gbdvib study cases/paper/studies/calibrated_mesh_tension.toml`, `..._ucs.toml`; "
              "seeds 1–3, mean ± sample std):", "", "| test | mesh | n | E (GPa) | peak stress (MPa) |", "|---|---|---|---|---|"]
    by = {}
    for test, r in rows:
        E = f"{num(r, 'youngs_modulus_GPa_mean'):.2f} ± {num(r, 'youngs_modulus_GPa_std'):.2f}"
        P = f"{num(r, 'peak_stress_MPa_mean'):.2f} ± {num(r, 'peak_stress_MPa_std'):.2f}"
        lines.append(f"| {test} | {r['combination']} | {r['n']} | {E} | {P} |")
        by[(test, r["combination"])] = r
    lines.append("")
    for test in ("tension", "ucs"):
        a, b = by.get((test, "1mm")), by.get((test, "0.5mm"))
        if a and b:
            for fig, name in (("youngs_modulus_GPa", "E"), ("peak_stress_MPa", "peak stress")):
                d = 100 * (num(b, fig + "_mean") / num(a, fig + "_mean") - 1)
                lines.append(f"- {test}: {name} at 0.5 mm {d:+.1f} % from 1 mm ({'within' if abs(d) <= 5 else 'outside'} 5 %)")
    lines.append("")


def hoek_brown(s3, s1):
    """(sigma_c, m_i) of (s1 - s3)^2 = m_i sigma_c s3 + sigma_c^2 by linear least squares, as
    host/analysis/hoek_brown.cpp fits it; None without 2 distinct s3 or a real sigma_c."""
    if len(set(s3)) < 2:
        return None
    ys = [(b - a) ** 2 for a, b in zip(s3, s1)]
    n, sx, sy = len(s3), sum(s3), sum(ys)
    sxx, sxy = sum(a * a for a in s3), sum(a * y for a, y in zip(s3, ys))
    slope = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    icpt = (sy - slope * sx) / n
    if icpt <= 0:
        return None
    sc = math.sqrt(icpt)
    return sc, slope / sc


LEVERS = os.path.join(ROOT, "bench", "readings", "m_i_levers.plan")


def m_i_levers(lines):
    """What moves m_i: the runs of bench/readings/m_i_levers.plan (rows in readings.tsv), one
    lever at a time from the calibrated granite, seed 1, 1 mm; sigma_1 per sigma_3 and the fit."""
    got = dict(readings_rows(LEVERS))
    groups = {}
    for label in got:
        base, _, tail = label.rpartition("_")
        if tail == "tension":
            groups.setdefault(base, {})["tension"] = got[label]
        elif tail.startswith("s") and tail[1:].isdigit():
            groups.setdefault(base, {}).setdefault("s", {})[int(tail[1:])] = float(got[label]["peak_stress_MPa"])
    if not groups:
        return
    lines += ["| lever (from the calibrated granite; seed 1, 1 mm) | σ1 at σ3 = 0 / 10 / 20 / 40 MPa | Hoek–Brown σc (MPa) | m_i | σ_t (MPa) |",
              "|---|---|---|---|---|"]
    for base, g in groups.items():
        s = g.get("s", {})
        s1 = " / ".join(f"{s[k]:.1f}" if k in s else "–" for k in (0, 10, 20, 40))
        fit = hoek_brown(sorted(s), [s[k] for k in sorted(s)]) if s else None
        fc, fm = (f"{fit[0]:.1f}", f"{fit[1]:.1f}") if fit else ("–", "–")
        t = g.get("tension")
        st = f"{float(t['peak_stress_MPa']):.2f}" if t else "–"
        lines.append(f"| `{base}` | {s1} | {fc} | {fm} | {st} |")
    lines += ["", "Levers as in the plan's header: `unbreak` every ε_θ = 0.5 rad; `er05` ε_r × 0.5; `mu1` the "
              "paper's Poisson ratios (× 1 where the calibration has × 0.42), `mu08` × 0.8; `ks1e4` / `ks1e7` "
              "crack-face k_s 10 MPa/mm / 10 GPa/mm (calibrated 1 kPa/mm). The calibrated granite itself: "
              "σ1 190 / 218 / 248 / 295 MPa (seeds 1–3), m_i 3.8.", ""]


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "study")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "docs", "paper-comparison.md")
    shown_root = os.path.relpath(os.path.abspath(root), ROOT)
    lines = ["# The paper's figures beside ours", "",
             f"Written by `scripts/paper_comparison.py` from the study outputs in `{shown_root}/`"
             + ("" if shown_root == os.path.relpath(CELL_STUDIES, ROOT) else " and `bench/results/paper_studies/`")
             + f" ({date.today().isoformat()}, {machine()}). Each of our figures names the command that produced it; "
             "the spread is the sample standard deviation over the seeds. Where ours disagrees with the paper, "
             "the table shows it: no parameter was tuned toward the paper's figures.", ""]
    calibration(lines)
    lab_tests(root, lines)
    confined(root, lines)
    friction_calibration(lines)
    trends(root, lines)
    intact_trends(lines)
    paper_angles_trends(lines)
    page_bounded.bounded_trends(lines, ROOT, own_ucs_trends, CELL_STUDIES)
    cell_trends(lines)
    mc_trends(lines)
    mc2_trends(lines)
    at = mesh_dependence(lines) or {}
    names = ["paper_lab_tests", "paper_confined_series"] + [t[1] for t in TRENDS]
    lattice_studies = [n for n in names if mesh_of(root, n)[0] and mesh_of(root, n)[0] != {"delaunay"}]
    levers = []
    m_i_levers(levers)
    lines += page_differs.differs(at, lattice_studies, levers)
    if os.path.exists(out):
        with open(out) as f:
            lines, kept = page_sections.keep_from(f.read().split("\n"), "\n".join(lines).split("\n"))
        if kept:
            lines[2] += (" The sections of studies whose outputs were not at hand keep the text the page had, "
                         "written from them before: " + page_sections.kept_text(kept) + ".")
            print(f"paper_comparison: kept {len(kept)} sections from the page as it was: "
                  + page_sections.kept_text(kept))
    while lines and lines[-1] == "":
        lines.pop()
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"paper_comparison: wrote {out}")


if __name__ == "__main__":
    main()
