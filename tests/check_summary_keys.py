#!/usr/bin/env python3
"""summary.json's keys: a tiny uniaxial run and a tiny SFUT write every key that
docs/architecture.md lists for summary.json, and no key it does not list.

Usage: check_summary_keys.py GBDVIB_EXE SOURCE_DIR
"""
import json
import os
import re
import subprocess
import sys
import tempfile

exe, src = sys.argv[1], sys.argv[2]

# The top-level keys every run writes, those only some runs write, and the words of the
# documentation's row that are values, not keys.
ALWAYS = [
    "status", "test", "gbdvib_version", "source_commit", "stop_reason", "peak_stress_MPa", "strain_at_peak",
    "youngs_modulus_GPa", "youngs_modulus_method", "broken_bonds", "broken_angles", "cracks", "fragments",
    "figures", "cells", "triangles", "quads", "nodes", "mesh_algorithm", "mesh_orientation_order", "steps",
    "simulated_time_s", "dt_s", "dt_bound_s", "angle_kernel", "energy_J_per_m", "energy_balance_relative_error",
    "wall_time_s", "time_loop_wall_s", "cell_steps_per_s", "threads", "state_digest", "resolved_case",
]
SFUT_ONLY = ["release"]
CONDITIONAL = ["restarted_from", "diagnosis", "approach"]  # after --restart; after a blow-up; a fast approach
VALUES = {"completed", "interrupted", "blow-up", "-dirty", "unknown", "--restart", "run_figures",
          "delaunay", "frontal", "file"}
# The nested records, as write_summary (host/run/run_output.cpp) gives them.
CRACKS = ["intra_granular_tensile", "intra_granular_shear", "inter_granular_tensile", "inter_granular_shear"]
APPROACH = ["velocity_m_s", "until_stress_MPa", "ended", "step", "time_s", "stress_MPa", "strain", "broken_bonds"]
RELEASE = ["released", "step", "time_s", "stress_MPa", "strain", "strain_energy_J_per_m", "target_stress_MPa"]
FRAGMENTS = ["count", "main_body_mass_kg_per_m", "detached", "ejected", "ejected_mass_kg_per_m",
             "max_ejection_speed_m_s", "mean_ejection_speed_m_s", "ejected_kinetic_energy_J_per_m",
             "ejection_speed_threshold_m_s", "failure_area_mm2", "failure_area_fraction", "tensile_cracks",
             "shear_cracks", "tensile_shear_ratio", "components", "debris", "debris_mass_kg_per_m",
             "flying_mass_kg_per_m", "flying_kinetic_energy_J_per_m", "crater_area_mm2", "crater_depth_mm",
             "crater_height_mm", "crater_cell_depth_mm", "crater_fill", "crater_apex_fraction"]
ENERGY = ["external_work", "strain", "kinetic", "damping", "rupture"]

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def documented_keys():
    with open(os.path.join(src, "docs", "architecture.md"), encoding="utf-8") as f:
        row = next(line for line in f if line.startswith("| `summary.json` |"))
    return set(re.findall(r"`([^`]+)`", row.split("|")[2]))


def run(out, case, sets):
    cmd = [exe, "run", case, "--out", out] + [a for s in sets for a in ("--set", s)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True)
    if p.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout}")
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)  # also: the file is valid JSON


def same_keys(got, want, what):
    check(list(got) == want, f"{what}: keys {list(got)}, want {want}")


doc = documented_keys()
check(doc - VALUES == set(ALWAYS + SFUT_ONLY + CONDITIONAL),
      f"docs/architecture.md lists {sorted(doc - VALUES)}; this test knows {sorted(ALWAYS + SFUT_ONLY + CONDITIONAL)}")

with tempfile.TemporaryDirectory() as work:
    ucs = run(os.path.join(work, "ucs"), os.path.join(src, "cases", "ucs_homogeneous.toml"),
              ["geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1", "stop.strain=0.004",
               "output.progress=false"])
    sfut = run(os.path.join(work, "sfut"), os.path.join(src, "cases", "paper", "sfut.toml"),
               ["geometry.height_mm=60", "geometry.thickness_mm=30", "sfut.reference_ucs_MPa=40",
                "sfut.after_failure_time_s=2e-4", "output.progress=false", "output.sample_every=100",
                "output.pictures=false", "output.snapshot_events=false"])
    fast = run(os.path.join(work, "approach"), os.path.join(src, "cases", "ucs_homogeneous.toml"),
               ["geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1", "stop.strain=0.004",
                "output.progress=false", "loading.approach_velocity_m_s=0.2", "loading.approach_stress_MPa=5"])
    for name, s, want in (("uniaxial", ucs, ALWAYS), ("sfut", sfut, ALWAYS + SFUT_ONLY),
                          ("approach", fast, ALWAYS + ["approach"])):
        check(set(s) == set(want), f"{name}: missing {sorted(set(want) - set(s))}, "
                                   f"undocumented {sorted(set(s) - set(want))}")
        check(s.get("status") == "completed", f"{name}: status {s.get('status')}")
        same_keys(s["cracks"], CRACKS, f"{name}: cracks")
        same_keys(s["fragments"], FRAGMENTS, f"{name}: fragments")
        same_keys(s["energy_J_per_m"], ENERGY, f"{name}: energy_J_per_m")
        check(len(s["figures"]) > 0 and all(isinstance(v, (int, float)) for v in s["figures"].values()),
              f"{name}: figures {s['figures']}")
        check(isinstance(s["resolved_case"], dict) and s["resolved_case"], f"{name}: resolved_case is empty")
        check(re.fullmatch(r"[0-9a-f]{16}", s["state_digest"]) is not None, f"{name}: state_digest {s['state_digest']}")
    same_keys(sfut["release"], RELEASE, "sfut: release")
    same_keys(fast["approach"], APPROACH, "approach: approach")
    check(fast["approach"]["ended"] is True, "approach: it never ended")
    check(sfut["release"]["released"] is True, "sfut: not released")
    check("flying_pieces" in sfut["figures"], "sfut: no account of what flies among the figures")

for f in failures:
    print("FAILED:", f)
print(f"summary.json keys: {len(failures)} failed")
sys.exit(1 if failures else 0)
