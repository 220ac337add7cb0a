#!/usr/bin/python3
"""scripts/paper_comparison.py's trend verdict on made-up study summaries, against values worked
by hand: the difference of the end values' means over its standard error sqrt(s1²/n1 + s2²/n2),
reproduced only beyond 2 standard errors in the paper's direction; and scripts/page_sections.py's merge of a
page written anew with the page it replaces.

Usage: tests/test_paper_comparison.py SOURCE_DIR
"""
import importlib.util
import math
import os
import sys

spec = importlib.util.spec_from_file_location("pc", os.path.join(sys.argv[1], "scripts", "paper_comparison.py"))
pc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pc)


def row(value, mean, std, n, key="grains.mean_size_mm", fig="max_ejected_kinetic_energy_J_per_m"):
    return {key: str(value), "n": str(n), fig + "_mean": str(mean), fig + "_std": str(std)}


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)


fig = "max_ejected_kinetic_energy_J_per_m"
# 10 ± 3 (n 5) to 16 ± 4 (n 5): se = sqrt(9/5 + 16/5) = sqrt(5) = 2.236, z = 6/2.236 = +2.7
v = pc.verdict([row(2.0, 10, 3, 5), row(3.0, 13, 2, 5), row(3.5, 16, 4, 5)], "grains.mean_size_mm", fig, +1)
check("difference 6 ± 2.2" in v and "+2.7 of it" in v and v.endswith("— the paper's direction: reproduced"), v)
# the same against the paper's direction
v = pc.verdict([row(2.0, 10, 3, 5), row(3.5, 16, 4, 5)], "grains.mean_size_mm", fig, -1)
check(v.endswith("the opposite of the paper's direction: not reproduced"), v)
# 10 ± 3 to 14 ± 4: z = 4/2.236 = 1.8, inside 2 standard errors whatever the direction
v = pc.verdict([row(2.0, 10, 3, 5), row(3.5, 14, 4, 5)], "grains.mean_size_mm", fig, +1)
check("+1.8 of it" in v and v.endswith("within 2 standard errors: not reproduced"), v)
# not monotone in between
v = pc.verdict([row(2.0, 10, 3, 5), row(3.0, 30, 2, 5), row(3.5, 16, 4, 5)], "grains.mean_size_mm", fig, +1)
check(v.endswith("end to end, but not monotone: reproduced"), v)
# the grain direction: vertical against horizontal, text values
k = "grains.direction"
v = pc.verdict([row("vertical", 58.8, 9.9, 5, k), row("horizontal", 98.3, 26, 5, k)], k, fig, +1)
se = math.sqrt(9.9 ** 2 / 5 + 26 ** 2 / 5)
check(f"difference -39.5 ± {se:.2g}" in v and v.endswith("the opposite of the paper's direction: not reproduced"), v)
# one run at an end value: no standard error
v = pc.verdict([row(2.0, 10, float("nan"), 1), row(3.5, 16, 4, 5)], "grains.mean_size_mm", fig, +1)
check("no standard error, no verdict" in v, v)
# the failure band's table: signed angles from the horizontal, the sample standard deviation
check(pc.band_angle(170.0) == -10.0 and pc.band_angle(90.0) == 90.0 and pc.band_angle(3.0) == 3.0, "band_angle")
check(pc.band_inclination(125.0) == 55.0 and pc.band_inclination(62.0) == 62.0, "band_inclination")
m, sd = pc.mean_sd([1.0, 2.0, 3.0])
check(m == 2.0 and sd == 1.0 and math.isnan(pc.mean_sd([4.0])[1]), "mean_sd")
# the burst per joule stored: a ratio per run from study.csv (completed runs), then mean ± SD per
# combination; runs 2/4 and 6/2 give 0.5 and 3 (mean 1.75, SD 1.768), not the ratio of means 8/6
import tempfile
with tempfile.TemporaryDirectory() as d:
    os.makedirs(os.path.join(d, "s"))
    with open(os.path.join(d, "s", "study.csv"), "w") as f:
        f.write("label,grains.direction,seed,status,a,b\n"
                "vertical_seed=1,vertical,1,completed,2,4\nvertical_seed=2,vertical,2,completed,6,2\n"
                "vertical_seed=3,vertical,3,failed,,\nvertical_seed=4,vertical,4,completed,3,0\n"
                "horizontal_seed=1,horizontal,1,completed,1,0\n")
    rows = [{"combination": "vertical", "n": "3"}, {"combination": "horizontal", "n": "1"}]
    pc.add_per_run_ratio(d, "s", rows, "r", "a", "b")
    check(float(rows[0]["r_mean"]) == 1.75 and abs(float(rows[0]["r_std"]) - 2.5 / math.sqrt(2)) < 1e-12, rows[0])
    check("r_mean" not in rows[1], rows[1])  # no stored energy: no ratio
    # its mean is over the 2 runs it has, not the combination's 3 completed ones
    check(rows[0]["r_n"] == "2" and pc.pm(rows[0], "r").endswith("(n = 2)"), pc.pm(rows[0], "r"))
print("paper_comparison verdicts: 12 checks passed")
# a page written anew keeps the old page's section where the new one has no outputs (the script's
# "Not run yet" sentence), matched by its heading under the same "## " part, its subsections with
# it, and nothing else
ps = pc.page_sections
nr = "Not run yet: `build/gbdvib study x.toml`"
old = ["# P", "", "## A", "", "### x", "", "Ours: 1", "", "### y", "", "Ours: 2", "",
       "## B", "", "### x", "", "Ours: 3", "", "### z", "", nr + " old", "",
       "## C", "", "Ours: 7", "", "### w", "", "Ours: 8"]
new = ["# P", "", "## A", "", "### x", "", nr, "", "### y", "", "Ours: 5", "",
       "## B", "", "### x", "", "Ours: 6", "Not run yet, said in a reading", "", "### z", "", nr, "",
       "## C", "", nr, "", "### w", "", nr]
merged, kept = ps.keep_from(old, new)
check(merged == ["# P", "", "## A", "", "### x", "", "Ours: 1", "", "### y", "", "Ours: 5", "",
                 "## B", "", "### x", "", "Ours: 6", "Not run yet, said in a reading", "", "### z", "", nr, "",
                 "## C", "", "Ours: 7", "", "### w", "", "Ours: 8"], str(merged))
check(kept == [("A", "x"), ("C", "C")] and ps.kept_text(kept) == "“A”: x; “C”: C", str(kept))
print("paper_comparison page sections: 2 checks passed")
