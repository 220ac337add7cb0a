#!/usr/bin/env python3
"""Interpenetration at the end of a run, from its final_state.h5: the nodes that now lie inside an intact cell
(no bond of it ruptured) that is not theirs. The model has contact only between the two nodes of a ruptured bond
(docs/model.md, "Crack faces"): a piece that has come free does not touch any other, so in a violent burst debris
can fly through the body. A sound state has none (up to nodes on a cell's edge: a margin of 1e-6 of the cell's
size). Also the nodes past the free face (x+, by half the mean cell size, as the crater reads it) that started
more than 20 mm inside it, which can only have got there through the body. An independent computation in numpy.
    /usr/bin/python3 bench/readings/interpenetration.py RUN_DIR ...
"""
import os
import sys

import h5py
import numpy as np


def triangles(cells, shape):
    """Every cell as one or two triangles (node triples) with the cell's index."""
    tri, owner = [], []
    for c, (nodes, s) in enumerate(zip(cells, shape)):
        if s == 3 or nodes[3] < 0:
            tri.append(nodes[:3]); owner.append(c)
        else:
            tri += [nodes[[0, 1, 2]], nodes[[0, 2, 3]]]; owner += [c, c]
    return np.array(tri), np.array(owner)


def inside(run):
    with h5py.File(os.path.join(run, "final_state.h5"), "r") as f:
        x, y, x0 = f["x"][:], f["y"][:], f["x0"][:]
        cells, shape, broken = f["cell_nodes"][:], f["cell_shape"][:], f["broken"][:]
    tri, owner = triangles(cells, shape)
    keep = broken[owner] == 0
    tri, owner = tri[keep], owner[keep]
    ax, ay = x[tri[:, 0]], y[tri[:, 0]]
    bx, by = x[tri[:, 1]], y[tri[:, 1]]
    cx, cy = x[tri[:, 2]], y[tri[:, 2]]
    lo_x, hi_x = np.minimum(np.minimum(ax, bx), cx), np.maximum(np.maximum(ax, bx), cx)
    lo_y, hi_y = np.minimum(np.minimum(ay, by), cy), np.maximum(np.maximum(ay, by), cy)
    h = np.median(hi_x - lo_x)
    # A bucket grid of the triangles' boxes; each node tested against the triangles of its bucket.
    gx0, gy0 = x.min(), y.min()
    buckets = {}
    for t in range(len(tri)):
        for i in range(int((lo_x[t] - gx0) // h), int((hi_x[t] - gx0) // h) + 1):
            for j in range(int((lo_y[t] - gy0) // h), int((hi_y[t] - gy0) // h) + 1):
                buckets.setdefault((i, j), []).append(t)
    det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
    eps = 1e-6
    hits = []
    for n in range(len(x)):
        cand = buckets.get((int((x[n] - gx0) // h), int((y[n] - gy0) // h)))
        if not cand:
            continue
        cand = np.array(cand)
        cand = cand[(tri[cand] != n).all(axis=1)]
        if not len(cand):
            continue
        d = det[cand]
        l1 = ((by[cand] - cy[cand]) * (x[n] - cx[cand]) + (cx[cand] - bx[cand]) * (y[n] - cy[cand])) / d
        l2 = ((cy[cand] - ay[cand]) * (x[n] - cx[cand]) + (ax[cand] - cx[cand]) * (y[n] - cy[cand])) / d
        l3 = 1 - l1 - l2
        if ((l1 > eps) & (l2 > eps) & (l3 > eps)).any():
            hits.append(n)
    face = x0.max()
    past = x > face + 0.5 * h
    deep = past & (x0 < face - 0.02)
    return len(hits), len(x), int(past.sum()), int(deep.sum()), h


if __name__ == "__main__":
    print("run | nodes inside an intact cell not theirs | nodes | nodes past the free face | of them from > 20 mm inside")
    for run in [r for r in sys.argv[1:] if os.path.exists(os.path.join(r, "final_state.h5"))]:
        k, n, p, d, h = inside(run)
        print(f"{os.path.basename(run.rstrip('/'))} | {k} | {n} | {p} | {d}")
