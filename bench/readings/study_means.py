#!/usr/bin/python3
"""A study's figures per value, for a reading: mean ± sample SD and every run's value, from DIR/study.csv
and DIR/reference_ucs.csv (completed runs), and the first value's mean minus the last's against its
standard error sqrt(s1²/n1 + s2²/n2). per_joule: max ejected kinetic energy over the strain energy at
the release, per run. Usage: bench/readings/study_means.py DIR KEY  (KEY: the study's parameter)"""
import csv, math, sys, os
d, key = sys.argv[1], sys.argv[2]
def load(name):
    p = os.path.join(d, name)
    return [r for r in csv.DictReader(open(p))] if os.path.exists(p) else []
figs_sfut = ["peak_stress_MPa", "release_stress_MPa", "release_strain_energy_J_per_m", "max_ejected_kinetic_energy_J_per_m",
             "ejected_kinetic_energy_J_per_m", "max_flying_kinetic_energy_J_per_m", "ejected_fragments", "ejected_mass_kg_per_m",
             "max_ejection_speed_m_s", "debris_count", "tensile_shear_ratio", "failure_area_fraction", "failure_band_share",
             "failure_band_angle_deg", "crater_area_mm2", "approach_broken_bonds", "broken_bonds", "intra_granular_tensile",
             "intra_granular_shear", "inter_granular_tensile", "inter_granular_shear", "flying_pieces_unexplained",
             "energy_balance_error", "wall_time_s", "steps"]
figs_ucs = ["peak_stress_MPa", "strain_at_peak", "youngs_modulus_GPa", "onset_first_crack_fraction", "onset_inter_granular_fraction",
            "onset_intra_granular_fraction", "intra_granular_tensile", "intra_granular_shear", "inter_granular_tensile",
            "inter_granular_shear", "approach_broken_bonds", "failure_area_fraction", "energy_balance_error", "wall_time_s"]
def f(r, k):
    try: return float(r[k])
    except (KeyError, ValueError): return math.nan
def ms(v):
    v = [x for x in v if not math.isnan(x)]
    if not v: return math.nan, math.nan, 0
    m = sum(v) / len(v)
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else math.nan
    return m, s, len(v)
for name, figs in [("reference_ucs.csv", figs_ucs), ("study.csv", figs_sfut)]:
    rows = [r for r in load(name) if r.get("status") == "completed"]
    if not rows: continue
    vals = list(dict.fromkeys(r[key] for r in rows))
    print(f"== {name}: " + ", ".join(f"{v}: seeds {' '.join(r['seed'] for r in rows if r[key]==v)}" for v in vals))
    for k in figs + (["per_joule"] if name == "study.csv" else []):
        out = []
        stats = []
        for v in vals:
            sel = [r for r in rows if r[key] == v]
            if k == "per_joule":
                xs = [f(r, "max_ejected_kinetic_energy_J_per_m") / f(r, "release_strain_energy_J_per_m") for r in sel]
            else:
                xs = [f(r, k) for r in sel]
            m, s, n = ms(xs); stats.append((m, s, n))
            out.append(f"{v} {m:.4g} ± {s:.2g} [{' '.join(f'{x:.4g}' for x in xs)}]")
        (m1, s1, n1), (m2, s2, n2) = stats[0], stats[-1]
        z = ""
        if n1 > 1 and n2 > 1:
            se = math.sqrt(s1**2/n1 + s2**2/n2)
            z = f"  ({vals[0]}-{vals[-1]}: {m1-m2:+.4g} ± {se:.2g}, {(m1-m2)/se:+.1f} SE)" if se > 0 else ""
        print(f"  {k}: " + " | ".join(out) + z)
