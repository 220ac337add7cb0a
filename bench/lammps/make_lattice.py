#!/usr/bin/env python3
"""The LAMMPS baseline of bench_step: the same kind of lattice as gbdvib's bond cells, for LAMMPS's
bond_style harmonic + angle_style harmonic on the same cores (bench/lammps/run.sh).

A 2-D triangular lattice over the SFUT specimen, 60 x 150 mm, with about as many triangles as
bench_step's Delaunay mesh at the same size (0.25 mm: 380,660 triangles). Like a gbdvib bond cell,
every triangle carries its own 3 bonds and its own 3 angles (an interior edge has two bonds, one per
triangle), so LAMMPS evaluates per triangle what the cell kernel evaluates per cell; cell-steps/s =
triangles x steps / LAMMPS's loop time. The bottom and top rows are held (velocity 0), the rest
integrated with fix nve, the lattice given a small random velocity so that every bond and angle
works. Units si, 2-D; the numbers (stiffness, mass) only need a stable time step.

  make_lattice.py --size-mm 0.25 --out DIR     # writes DIR/lattice.data and DIR/in.lattice
"""
import argparse
import math
import os
import random


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size-mm", type=float, default=0.25, help="gbdvib's mesh size whose triangle count to match")
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    W, H = 0.060, 0.150
    # bench_step's Delaunay mesh has about 2 W H / (0.866 h^2) x 1.0 triangles; match its count
    # at 0.25 mm (380,660) by a lattice spacing s with 2 W H / (0.866 s^2) triangles.
    target = 380660 * (0.25 / a.size_mm) ** 2
    s = math.sqrt(2 * W * H / (math.sqrt(3) / 2) / target)
    dy = s * math.sqrt(3) / 2
    nx, ny = int(round(W / s)) + 1, int(round(H / dy)) + 1
    ids = {}
    atoms = []
    for j in range(ny):
        for i in range(nx):
            x = i * s + (0.5 * s if j % 2 else 0.0)
            ids[(i, j)] = len(atoms) + 1
            atoms.append((x, j * dy, 1 if j in (0, ny - 1) else 2))
    tris = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a0, a1 = ids[(i, j)], ids[(i + 1, j)]
            b0, b1 = ids[(i, j + 1)], ids[(i + 1, j + 1)]
            if j % 2 == 0:  # row j+1 shifted right
                tris += [(a0, a1, b0), (a1, b1, b0)]
            else:
                tris += [(a0, a1, b1), (a0, b1, b0)]
    os.makedirs(a.out, exist_ok=True)
    rnd = random.Random(1)
    m = 2650.0 * s * s * math.sqrt(3) / 2  # kg per m: the lattice's area per node x rho
    with open(os.path.join(a.out, "lattice.data"), "w") as f:
        f.write("gbdvib bench_step baseline: triangular lattice, 3 bonds and 3 angles per triangle\n\n")
        f.write(f"{len(atoms)} atoms\n{3 * len(tris)} bonds\n{3 * len(tris)} angles\n")
        f.write("2 atom types\n1 bond types\n1 angle types\n\n")
        f.write(f"{-s} {W + 2 * s} xlo xhi\n{-s} {H + s} ylo yhi\n-0.5 0.5 zlo zhi\n\n")
        f.write(f"Masses\n\n1 {m}\n2 {m}\n\n")
        f.write("Atoms # angle\n\n")
        for k, (x, y, t) in enumerate(atoms, 1):
            f.write(f"{k} 1 {t} {x:.9e} {y:.9e} 0\n")
        f.write("\nVelocities\n\n")
        for k, (_, _, t) in enumerate(atoms, 1):
            v = (0.0, 0.0) if t == 1 else (rnd.uniform(-0.01, 0.01), rnd.uniform(-0.01, 0.01))
            f.write(f"{k} {v[0]:.6e} {v[1]:.6e} 0\n")
        f.write("\nBonds\n\n")
        n = 0
        for (p, q, r) in tris:
            for (i, j) in ((p, q), (q, r), (r, p)):
                n += 1
                f.write(f"{n} 1 {i} {j}\n")
        f.write("\nAngles\n\n")
        n = 0
        for (p, q, r) in tris:
            for (i, j, k) in ((q, p, r), (p, q, r), (p, r, q)):  # the angle at the middle atom
                n += 1
                f.write(f"{n} 1 {i} {j} {k}\n")
    k_bond = 0.5 * 20e9 * s / s  # N/m per m of thickness over length: only a stable dt matters
    k_angle = 0.5 * 1e9 * s * s
    dt = 0.2 * math.sqrt(m / (2 * k_bond)) / 3
    with open(os.path.join(a.out, "in.lattice"), "w") as f:
        f.write(f"""# gbdvib bench_step baseline (bench/lammps/make_lattice.py): {len(tris)} triangles, {len(atoms)} atoms
units si
dimension 2
boundary f f p
atom_style angle
atom_modify map array
read_data lattice.data
pair_style zero {0.5 * s}
pair_coeff * *
bond_style harmonic
bond_coeff 1 {k_bond} {s}
angle_style harmonic
angle_coeff 1 {k_angle} 60.0
special_bonds lj/coul 1 1 1
neighbor {0.1 * s} bin
neigh_modify every 1000 delay 1000 check yes
comm_modify cutoff {2.5 * s}
group held type 1
group free type 2
fix integrate free nve
fix hold held setforce 0.0 0.0 0.0
fix plane all enforce2d
timestep {dt}
thermo {a.steps}
run 20
run {a.steps}
""")
    print(f"lattice: spacing {s * 1e3:.4f} mm, {len(atoms)} atoms, {len(tris)} triangles, "
          f"{3 * len(tris)} bonds, {3 * len(tris)} angles -> {a.out}")


if __name__ == "__main__":
    main()
