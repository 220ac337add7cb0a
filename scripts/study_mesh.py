"""Which mesh a study's runs used, for scripts/paper_comparison.py: from their summary.json where
the runs are at hand, else from whether any case or study under cases/paper/ sets mesh.algorithm."""
import glob
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def mesh_of(root, name):
    """The mesh algorithm a study's runs used, from their summary.json (runs from before the key
    existed were all on gmsh's frontal-Delaunay lattice)."""
    algs = set()
    ucs = set()
    for path in glob.glob(os.path.join(root, name, "runs", "*", "summary.json")):
        try:
            with open(path) as f:
                d = json.load(f)
        except (OSError, ValueError):
            continue
        algs.add(d.get("mesh_algorithm", "frontal"))
        v = (d.get("resolved_case") or {}).get("sfut", {}).get("reference_ucs_MPa")
        if isinstance(v, (int, float)):
            ucs.add(float(v))
    return algs, ucs


def cases_set_mesh_algorithm():
    """Whether a case or study file under cases/paper/ sets mesh.algorithm (else every run of them
    meshed with the default, Delaunay)."""
    for path in glob.glob(os.path.join(ROOT, "cases", "paper", "**", "*.toml"), recursive=True):
        with open(path) as f:
            for line in f:
                code = line.split("#", 1)[0]
                if "mesh.algorithm" in code or code.strip().startswith("algorithm"):
                    return True
    return False


def mesh_line(root, name):
    algs, _ = mesh_of(root, name)
    if not algs and not cases_set_mesh_algorithm():
        return ("Mesh: Delaunay, the default (these tables do not record it, and no case or study in cases/paper/ "
                "sets mesh.algorithm).")
    if not algs:
        return "Mesh: not in these tables (it is read from the runs' summary.json, not at hand here)."
    if algs == {"delaunay"}:
        return "Mesh: Delaunay (the default, no preferred bond direction)."
    return ("Mesh: **gmsh's frontal-Delaunay lattice** (these runs are from before the Delaunay default; on the "
            "lattice the strengths follow its orientation by up to a factor 2, docs/performance.md): rerun this "
            "study before reading its figures.")
