"""The screen behind the seventh calibration (docs/paper-comparison.md, "Seventh calibration"): which
angle friction beta and grain-boundary friction angle phi give the experiments' m_i while the grains
stay breakable, from the rows of bench/readings/bounded_friction_probe*.plan in readings.tsv (40 x 20 mm,
1 mm, seed 1). Labels: q_<combo>_ucs and q_<combo>_s40 (lab specimens, 0.05 m/s), hv_<combo>_horizontal
and hv_<combo>_vertical (elongated grains, D_g 3 mm, aspect 2, 0.2 m/s)."""
import os

COMBOS = [  # (label, beta, phi in deg, eps_theta factor, cohesion c in MPa)
    ("b0", 0, 50.8, 1.0, 89.8), ("b0f60", 0, 60, 1.0, 89.8), ("b2", 2, 50.8, 1.0, 89.8), ("b1f60", 1, 60, 1.0, 89.8),
    ("b1f70", 1, 70, 1.0, 89.8), ("b15f60", 1.5, 60, 1.0, 89.8), ("b2f60", 2, 60, 1.0, 89.8),
    ("b2f60e6", 2, 60, 0.6, 89.8), ("b2f60e6c834", 2, 60, 0.6, 83.4)]
PLANS = ["bounded_friction_probe.plan", "bounded_friction_probe_b.plan", "bounded_friction_probe_c.plan",
         "bounded_friction_probe_d.plan"]


def bounded_screen(lines, root, readings_rows, hoek_brown):
    got = {}
    for plan in PLANS:
        path = os.path.join(root, "bench", "readings", plan)
        if os.path.exists(path):
            got.update({k: float(v["peak_stress_MPa"]) for k, v in readings_rows(path) if "peak_stress_MPa" in v})
    if not got:
        return
    lines += ["| β (all minerals) | boundary φ | ε_θ | boundary c (MPa) | UCS (MPa) | σ1 at σ3 40 MPa | m_i (two-point) | "
              "horizontal / vertical grains' UCS (MPa) |", "|---|---|---|---|---|---|---|---|"]
    for label, beta, phi, eps, c in COMBOS:
        u, s = got.get(f"q_{label}_ucs"), got.get(f"q_{label}_s40")
        fit = hoek_brown([0.0, 40.0], [u, s]) if u and s else None
        h, v = got.get(f"hv_{label}_horizontal"), got.get(f"hv_{label}_vertical")
        hv = f"{h:.0f} / {v:.0f} ({h / v:.2f}×)" if h and v else (f"{h:.0f} / –" if h else "–")
        lines.append(f"| {beta:g} | {phi:g}° | × {eps:g} | {c:g} | {u:.1f} | {s:.1f} | {fit[1]:.1f} | {hv} |" if fit else
                     f"| {beta:g} | {phi:g}° | × {eps:g} | {c:g} | – | – | – | {hv} |")
    lines += ["", "40 × 20 mm, 1 mm, seed 1, from the sixth calibration (`bench/readings/bounded_friction_probe*.plan`, "
              "rows in `bench/results/readings.tsv`, 2026-12-25, dev VM, one thread a run beside 1–2 others). "
              "m_i from σ3 0 and 40 MPa as `bench/readings/two_point_m_i.py` fits it.", ""]


def bounded_trends(lines, root, own_ucs_trends, studies_root):
    """The rock burst on the seventh calibration (cases/paper/calibrated_bounded/): its own-UCS trends."""
    if not os.path.exists(os.path.join(root, "cases", "paper", "calibrated_bounded", "sfut.toml")):
        return
    lines.append("## The rock burst on the seventh calibration: bounded angle friction (section 4)\n")
    lines.append("The SFUT of cases/paper/calibrated_bounded/sfut.toml (the sixth calibration with every mineral's angle "
                 "friction β 2, under its right-angle limit so the grains can still break, the boundary's friction angle "
                 "60°, ε_θ and the cohesion refitted to the UCS: m_i 13.6; \"Seventh calibration\" above), H 150 mm, "
                 "T 60 mm, 1 mm mesh, approached at 0.2 m/s up to 90 MPa, then loaded at 0.05 m/s to 80 % of each "
                 "specimen's own UCS, the right face unloaded by a wall retreating at 0.2 m/s. Verdicts: the difference "
                 "of the end values' means against its standard error. Tables from bench/results/paper_studies/<study>/.\n")
    own_ucs_trends(lines, "calibrated_bounded_", "seventh calibration", studies_root)


E1 = "β 2, φ 60°, ε_θ × 1, c 89.8"
NEXT = [  # (label, granite, specimen, platen m/s, confining stage, its UCS row) of bench/readings/bounded_eps1_probe.plan,
          # seed 1, sigma_3 40 MPa; the UCS row (100 x 50 mm, 0.05 m/s) gives the two-point m_i
    ("b2f60e1_s40_40x20_v0.02", E1, "40 × 20", 0.02, "lateral", None),
    ("b2f60e1_s40_60x30_v0.03", E1, "60 × 30", 0.03, "lateral", None),
    ("b2f60e1_s40_80x40_v0.04", E1, "80 × 40", 0.04, "lateral", None),
    ("b2f60e1_s40_seed1", E1, "100 × 50", 0.05, "lateral", "b2f60e1_ucs_seed1"),
    ("b2f60e1_s40_100x50_v0.125", E1, "100 × 50", 0.125, "lateral", None),
    ("b2f60e1_s40_hydrostatic_seed1", E1, "100 × 50", 0.05, "hydrostatic", "b2f60e1_ucs_seed1"),
    ("b2f60e1c732_s40_hydrostatic_seed1", "β 2, φ 60°, ε_θ × 1, c 73.2", "100 × 50", 0.05, "hydrostatic",
     "b2f60e1c732_ucs_seed1"),
    ("bounded_s40_hydrostatic_seed1", "the seventh (ε_θ × 0.6, c 83.4)", "100 × 50", 0.05, "hydrostatic", None)]


def bounded_next(lines, root, readings_rows, hoek_brown):
    """The trial after the seventh calibration: eps_theta x 1 on the lab specimen, the size and rate of the
    confined runs, the confining stage (bench/readings/bounded_eps1_probe.plan, seed 1, sigma_3 40 MPa)."""
    path = os.path.join(root, "bench", "readings", "bounded_eps1_probe.plan")
    if not os.path.exists(path):
        return
    got = {k: v for k, v in readings_rows(path)}
    if "b2f60e1_s40_seed1" not in got:
        return
    peak = (lambda k: float(got[k]["peak_stress_MPa"]) if k in got and "peak_stress_MPa" in got[k] else None)
    text = os.path.join(root, "bench", "results", "calibration_bounded", "after_the_seventh.md")
    if os.path.exists(text):
        with open(text) as f:
            lines.append(f.read().strip() + "\n")
    lines += ["| granite (seed 1) | specimen (mm) | platen (m/s) | strain rate (1/s) | confining stage | σ1 at σ3 40 MPa "
              "| its UCS (MPa) | two-point m_i | angle ruptures at the end | inter-granular shear cracks at the end |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for label, granite, size, v, stage, ucs_label in NEXT:
        r, s40, ucs = got.get(label), peak(label), peak(ucs_label) if ucs_label else None
        h = float(size.split()[0])
        fig = (lambda k: r[k] if r and k in r else "–")
        m_i = f"{hoek_brown([0.0, 40.0], [ucs, s40])[1]:.1f}" if ucs and s40 else "–"
        lines.append(f"| {granite} | {size} | {v:g} | {v / h * 1e3:.2f} | {stage} | "
                     f"{f'{s40:.1f}' if s40 else 'not run'} | {f'{ucs:.1f}' if ucs else '–'} | {m_i} | "
                     f"{fig('broken_angles')} | {fig('inter_granular_shear')} |")
    lines += ["", "Rows in `bench/results/readings.tsv` (`bench/readings/bounded_eps1_probe.plan`, 2026-12-25, dev VM, "
              "one thread a run beside 1–2 others); the seventh's lateral-stage σ1 at σ3 40 MPa of seed 1 is its "
              "calibration's run, 425.3 MPa (bench/results/calibration_bounded/).", ""]
