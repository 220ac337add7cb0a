#!/usr/bin/python3
"""The table of README.md from the *_summary.json files beside this script: each figure over seeds
1-3 at 1 and 0.5 mm, mean +- sample s.d. and the change of the mean. Usage: /usr/bin/python3 table.py"""
import json,math
import os
d=os.path.dirname(os.path.abspath(__file__))+'/'
rows=[("peak stress (MPa)","peak_stress_MPa","{:.1f}"),("max ejected kinetic energy (J/m)","max_ejected_kinetic_energy_J_per_m","{:.1f}"),
("max flying kinetic energy (J/m)","max_flying_kinetic_energy_J_per_m","{:.0f}"),("ejected mass (kg/m)","ejected_mass_kg_per_m","{:.3f}"),
("ejected debris (pieces)","ejected_debris","{:.0f}"),("crater area (mm²)","crater_area_mm2","{:.0f}"),("tensile / shear cracks","tensile_shear_ratio","{:.2f}"),
("failure area fraction","failure_area_fraction","{:.2f}"),("energy balance error (%)","energy_balance_error","{:.2f}")]
S={(h,s):json.load(open(f"{d}sfut_{h}mm_seed{s}_summary.json")) for h in ("1.0","0.5") for s in (1,2,3)}
def ms(v):
    m=sum(v)/len(v); sd=math.sqrt(sum((x-m)**2 for x in v)/(len(v)-1)); return m,sd
print("| figure (seeds 1 / 2 / 3) | 1 mm (23,742 cells) | 0.5 mm (95,508 cells) | change of the mean |")
print("|---|---|---|---|")
for name,key,fmt in rows:
    sc=100 if key=="energy_balance_error" else 1
    a=[S[("1.0",s)]['figures'][key]*sc for s in (1,2,3)]; b=[S[("0.5",s)]['figures'][key]*sc for s in (1,2,3)]
    (ma,sa),(mb,sb)=ms(a),ms(b)
    ch=f"{100*(mb-ma)/ma:+.0f} %" if key!="energy_balance_error" else ""
    f=lambda v:" / ".join(fmt.format(x) for x in v)
    print(f"| {name} | {fmt.format(ma)} ± {fmt.format(sa)} ({f(a)}) | {fmt.format(mb)} ± {fmt.format(sb)} ({f(b)}) | {ch} |")
