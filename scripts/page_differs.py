"""The closing section of docs/paper-comparison.md, "Where ours differs, and what we think causes
it": our reading, written by hand in bench/results/paper_studies/where_ours_differs.md, with the
lines scripts/paper_comparison.py computes put in for its RESOLUTION_BULLET, MESH_BULLET and
LEVERS_TABLE lines."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

DIFFERS = os.path.join(ROOT, "bench", "results", "paper_studies", "where_ours_differs.md")


def differs(at, lattice_studies, levers_table):
    """The closing section: where ours differs from the paper and the measured causes, our reading
    written by hand in bench/results/paper_studies/where_ours_differs.md, with the lines computed
    here put in for its RESOLUTION_BULLET, MESH_BULLET and LEVERS_TABLE lines."""
    res = ""
    if "1" in at and "0.25" in at:
        res = (f" On the 40 × 20 mm specimen the mean UCS at 0.2 m/s is {at['1']:.0f} MPa at 1 mm and {at['0.25']:.0f} "
               f"MPa at the paper's 0.25 mm ({100 * (at['1'] / at['0.25'] - 1):+.0f} %), rising with every halving of "
               "the mesh: the interface cells (every cell a grain boundary cuts) are the weak phase, and their share "
               "of the specimen goes with the mesh size over the grain size.")
    computed = {
        "RESOLUTION_BULLET": ["- **Resolution.** Every study above runs at the quick 1 mm mesh and 0.2 m/s." + res +
                              " The quick figures are not the model's answer at the paper's 0.25 mm; compare "
                              "strengths with that in mind."],
        "MESH_BULLET": ["- **Mesh.** " + ("Studies marked 'frontal-Delaunay lattice' ran on the old mesh, whose "
                                          "orientation alone moved the UCS by a factor of two between mesh sizes (the "
                                          "table above); they are to be rerun on the Delaunay mesh." if lattice_studies
                                          else "Every study above ran on the Delaunay mesh. The old frontal-Delaunay "
                                          "lattice, whose orientation alone moved the UCS by a factor of two between "
                                          "mesh sizes (the table above), gave stronger specimens and the ejections "
                                          "reported before this page was regenerated.")],
        "LEVERS_TABLE": list(levers_table),
    }
    while computed["LEVERS_TABLE"] and computed["LEVERS_TABLE"][-1] == "":
        computed["LEVERS_TABLE"].pop()
    with open(DIFFERS) as f:
        text = f.read()
    text = text[text.index("-->") + 3:].strip("\n") if text.startswith("<!--") else text.strip("\n")
    body = text.split("\n")
    for token in computed:
        if body.count(token) != 1:
            sys.exit(f"paper_comparison: {DIFFERS}: the line {token} must stand alone once (found {body.count(token)} "
                     "times); it is where the computed lines go")
    lines = ["## Where ours differs, and what we think causes it", ""]
    for line in body:
        lines += computed.get(line, [line])
    return lines + [""]
