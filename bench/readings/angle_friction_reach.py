#!/usr/bin/env python3
"""Which angles the angle friction lets rupture in a homogeneous uniaxial compression (docs/model.md
"Angle confinement"). Plane strain, axial strain -e along y, lateral +nu' e along x (nu' = nu/(1 - nu),
nu the Poisson ratio): a bond at angle a from x has strain e(nu' cos^2 a - sin^2 a) and turns by
-(1 + nu') e sin(2a)/2, so an angle of opening o with its first bond at a changes by
(1 + nu') e |sin 2(a + o) - sin 2a| / 2 and its capacity grows by beta e <-(eps_1 + eps_2)/2>. Both
grow with e: the angle can rupture at some load only where the change outgrows the friction's gain.
Prints, per nu', the right angle's limit beta* = 2(1 + nu')/(1 - nu'), and at the given beta the share
of (orientation, opening) pairs over a in [-90, 90) deg and openings 20-120 deg that can still rupture,
and the largest such opening.
    /usr/bin/python3 bench/readings/angle_friction_reach.py [beta]   (default 9.92, the fifth calibration's)"""
import math
import sys

beta = float(sys.argv[1]) if len(sys.argv) > 1 else 9.92
for nu in (0.063, 0.084, 0.126):  # the fifth calibration's minerals' mu (quartz, feldspar, biotite)
    lat = nu / (1 - nu)
    can, total, widest = 0, 0, 0
    for a1 in range(-90, 90):
        for op in range(20, 121):
            a, b = math.radians(a1), math.radians(a1 + op)
            e1 = lat * math.cos(a) ** 2 - math.sin(a) ** 2
            e2 = lat * math.cos(b) ** 2 - math.sin(b) ** 2
            change = (1 + lat) / 2 * abs(math.sin(2 * b) - math.sin(2 * a))
            gain = beta * max(0.0, -(e1 + e2) / 2)
            total += 1
            if change > gain:
                can += 1
                widest = max(widest, op)
    print(f"mu {nu:.3f} (nu' {lat:.3f}): right-angle limit beta* {2 * (1 + lat) / (1 - lat):.2f}; at beta {beta:g} "
          f"{100 * can / total:.1f} % of orientations x openings 20-120 deg can rupture, openings up to {widest} deg")
