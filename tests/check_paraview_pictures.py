#!/usr/bin/python3
"""Checks the pictures scripts/paraview_open.py drew of a snapshot series: one per snapshot,
each not blank (a tenth of its pixels not background, more than a few colours) and, for
crack_class, every class present in the last snapshot shown in its category colour in the last
picture; the last picture not the first one again.

Usage: tests/check_paraview_pictures.py SNAPSHOTS.h5 DIR FIELD   (exit status 0: all held)
Uses Debian's python3-matplotlib, python3-h5py and python3-numpy (/usr/bin/python3).
"""
import glob
import os
import sys

import h5py
import matplotlib.image
import numpy as np

# scripts/paraview_open.py's crack_class colours, codes 1…4 (0 intact)
CRACK = {1: (0.89, 0.10, 0.11), 2: (1.00, 0.50, 0.00), 3: (0.10, 0.30, 0.95), 4: (0.75, 0.00, 0.75)}


def has_colour(img, rgb, tol=0.06, least=4):
    return int(np.sum(np.all(np.abs(img[:, :, :3] - np.array(rgb)) <= tol, axis=2))) >= least


def main(h5, folder, field):
    problems = []
    with h5py.File(h5, "r") as f:
        groups = sorted(f["snapshots"])
        classes = [set(np.unique(f["snapshots"][g]["cell_crack_class"][()]).tolist()) for g in groups]
    pngs = sorted(glob.glob(os.path.join(folder, f"{field}_*.png")))
    if len(pngs) != len(groups):
        problems.append(f"{len(pngs)} pictures for {len(groups)} snapshots")
    for p in pngs:
        img = matplotlib.image.imread(p)
        rgb = img[:, :, :3]
        drawn = float(np.mean(np.any(np.abs(rgb - 1.0) > 0.02, axis=2)))
        colours = len(np.unique((rgb[::3, ::3] * 255).astype(np.uint8).reshape(-1, 3), axis=0))
        if drawn < 0.1 or colours < 5:
            problems.append(f"{p}: blank ({100 * drawn:.1f} % drawn, {colours} colours)")
    if field == "crack_class" and pngs:
        last, first = matplotlib.image.imread(pngs[-1]), matplotlib.image.imread(pngs[0])
        for code, rgb in CRACK.items():
            if code in classes[-1] and not has_colour(last, rgb):
                problems.append(f"{pngs[-1]}: crack class {code} is in the snapshot but not in its colour {rgb}")
    if len(pngs) >= 2:  # the series moves: the last picture is not the first one again
        a, b = matplotlib.image.imread(pngs[0]), matplotlib.image.imread(pngs[-1])
        if a.shape == b.shape and np.array_equal(a, b):
            problems.append(f"{pngs[-1]} is the same picture as {pngs[0]}")
    for p in problems:
        print(f"FAILED: {p}", file=sys.stderr)
    print(f"{len(pngs)} pictures of {field} in {folder}: " + ("all held" if not problems else f"{len(problems)} problems"))
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
