#!/usr/bin/env python3
"""The crater's shape (host/analysis/crater.hpp) of finished SFUT runs, from their final_state.h5: an
independent computation in numpy of what gbdvib now writes as crater_height_mm, crater_cell_depth_mm,
crater_fill and crater_apex_fraction, for runs made before it wrote them. Free face x+ at the largest reference x, a node
past it when its x exceeds it by half the mean cell size, the crater the cells all of whose nodes are past.
Its area and depth are checked against the run's own summary.json (crater_area_mm2, crater_depth_mm).
    /usr/bin/python3 bench/readings/crater_shape.py RUN_DIR ...
cells: the depth of the crater's cells (depth: of any node past the face); fill: area / (cells x height), 1/2 a triangle, 1 a rectangle; apex: where along the face (0 bottom, 1 top)
the crater's deepest part (its nodes within one mean cell size of its deepest) lies, 1/2 for a V."""
import json
import os
import sys

import h5py
import numpy as np


def crater(run):
    with h5py.File(os.path.join(run, "final_state.h5"), "r") as f:
        x0, y0, x = f["x0"][:], f["y0"][:], f["x"][:]
        nodes, shape = f["cell_nodes"][:], f["cell_shape"][:]
    # cell areas by the shoelace formula over each cell's N nodes (3 or 4, in order)
    area = np.zeros(len(shape))
    for n in (3, 4):
        sel = shape == n
        nd = nodes[sel, :n]
        xs, ys = x0[nd], y0[nd]
        area[sel] = 0.5 * np.abs(np.sum(xs * np.roll(ys, -1, axis=1) - np.roll(xs, -1, axis=1) * ys, axis=1))
    cell = np.sqrt(area.sum() / len(area))
    face = x0.max()
    past = x > face + 0.5 * cell
    depth = float((face - x0[past]).max()) if past.any() else 0.0
    mask = np.zeros(len(shape), bool)
    for n in (3, 4):
        sel = np.where(shape == n)[0]
        mask[sel] = past[nodes[sel, :n]].all(axis=1)
    out = {"area_mm2": area[mask].sum() * 1e6, "depth_mm": depth * 1e3, "height_mm": 0.0, "cell_depth_mm": 0.0,
           "fill": 0.0, "apex": 0.0}
    if not mask.any():
        return out
    ids = np.unique(np.concatenate([nodes[mask & (shape == n), :n].ravel() for n in (3, 4)]))
    t, d = y0[ids], face - x0[ids]
    height, deepest = t.max() - t.min(), d.max()
    out["height_mm"] = height * 1e3
    out["cell_depth_mm"] = deepest * 1e3
    if height > 0 and deepest > 0:
        out["fill"] = area[mask].sum() / (deepest * height)
        out["apex"] = (t[d >= deepest - cell].mean() - t.min()) / height
    return out


print(f"{'run':60s} {'area mm2':>9s} {'depth mm':>8s} {'height mm':>9s} {'cells mm':>8s} {'fill':>5s} {'apex':>5s}  summary area / depth")
for run in sys.argv[1:]:
    c = crater(run)
    fr = json.load(open(os.path.join(run, "summary.json"))).get("fragments", {})
    print(f"{run[-60:]:60s} {c['area_mm2']:9.1f} {c['depth_mm']:8.2f} {c['height_mm']:9.2f} {c['cell_depth_mm']:8.2f} {c['fill']:5.2f} {c['apex']:5.2f}"
          f"  {fr.get('crater_area_mm2', float('nan')):.1f} / {fr.get('crater_depth_mm', float('nan')):.2f}")
