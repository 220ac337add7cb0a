"""Reads a snapshot series with ParaView's own readers and filters (run by pvpython): with the
legacy XDMF reader and Xdmf3ReaderS/T, at every step, Warp By Vector over displacement_m and
Glyph over velocity_m_s give output; ExtractBlock with the selectors //cells and //bonds finds
the same cells and bonds at every step (legacy and Xdmf3ReaderT; Xdmf3ReaderS merges the blocks
into pieces); the per-snapshot numbers
are field data; the times are distinct. The reference geometry warped by displacement_m lands
on the current geometry.

Usage: xvfb-run -a pvpython tests/check_paraview.py DIR   (DIR holds snapshots.xdmf and
snapshots_reference.xdmf; exit status 0: all held, 1: the failures are printed)
"""
import sys

from paraview import servermanager as sm
from paraview.simple import (Delete, ExtractBlock, Glyph, WarpByVector, XDMFReader, Xdmf3ReaderS,
                             Xdmf3ReaderT)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
    return ok


def open_reader(kind, path):
    if kind == "legacy":
        return XDMFReader(FileNames=[path])
    return (Xdmf3ReaderS if kind == "Xdmf3ReaderS" else Xdmf3ReaderT)(FileName=[path])


def leaves(d):
    """The data sets of a composite data set (or the data set itself)."""
    if not d.IsA("vtkCompositeDataSet"):
        return [d]
    out = []
    it = d.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def points_of(d):
    return sum(x.GetNumberOfPoints() for x in leaves(d))


def main(folder):
    counts = {}  # block → its element count, the same at every step and with every reader
    for name in ("snapshots.xdmf", "snapshots_reference.xdmf"):
        path = f"{folder}/{name}"
        for kind in ("legacy", "Xdmf3ReaderS", "Xdmf3ReaderT"):
            where = f"{name} ({kind})"
            r = open_reader(kind, path)
            r.UpdatePipelineInformation()
            times = list(r.TimestepValues)
            check(len(times) >= 2 and len(set(times)) == len(times), f"{where}: times {times}")
            point_arrays = {a.Name: a.GetNumberOfComponents() for a in r.PointData}
            check(point_arrays.get("displacement_m") == 3 and point_arrays.get("velocity_m_s") == 3,
                  f"{where}: point arrays {point_arrays}")
            warp = WarpByVector(Input=r, Vectors=["POINTS", "displacement_m"])
            glyph = Glyph(Input=r, GlyphType="Arrow", OrientationArray=["POINTS", "velocity_m_s"],
                          ScaleArray=["POINTS", "No scale array"])
            blocks = ({b: ExtractBlock(Input=r, Selectors=[f"//{b}"]) for b in ("cells", "bonds")}
                      if kind != "Xdmf3ReaderS" else None)
            for t in times:
                warp.UpdatePipeline(t)
                check(points_of(sm.Fetch(warp)) > 0, f"{where}: Warp By Vector gives nothing at t = {t}")
                glyph.UpdatePipeline(t)
                check(points_of(sm.Fetch(glyph)) > 0, f"{where}: Glyph gives nothing at t = {t}")
                r.UpdatePipeline(t)
                fd = leaves(sm.Fetch(r))[0].GetFieldData()
                fields = {fd.GetArrayName(i) for i in range(fd.GetNumberOfArrays())}
                check({"time_s", "step_index", "axial_strain", "axial_stress_MPa", "event_code"} <= fields,
                      f"{where}: field data at t = {t}: {sorted(fields)}")
                for b, e in (blocks or {}).items():
                    e.UpdatePipeline(t)
                    n = sum(x.GetNumberOfCells() for x in leaves(sm.Fetch(e)))
                    counts.setdefault(b, n)
                    check(n > 0 and n == counts[b], f"{where}: ExtractBlock //{b} finds {n} elements at t = {t}")
            print(f"{where}: {len(times)} steps, Warp By Vector, Glyph, field data"
                  + (", ExtractBlock " + ", ".join(f"//{b} ({counts[b]})" for b in blocks) if blocks else "") + " at each")
            for p in list((blocks or {}).values()) + [glyph, warp]:
                Delete(p)
            Delete(r)
    # the reference geometry warped by displacement_m is the current geometry
    cur = open_reader("Xdmf3ReaderT", f"{folder}/snapshots.xdmf")
    ref = open_reader("Xdmf3ReaderT", f"{folder}/snapshots_reference.xdmf")
    warp = WarpByVector(Input=ref, Vectors=["POINTS", "displacement_m"])
    t = list(cur.TimestepValues)[-1]
    cur.UpdatePipeline(t)
    warp.UpdatePipeline(t)
    a, b = leaves(sm.Fetch(cur))[0].GetBounds(), leaves(sm.Fetch(warp))[0].GetBounds()
    check(max(abs(x - y) for x, y in zip(a, b)) < 1e-12, f"warped reference bounds {b}, current {a}")
    print(f"the reference warped by displacement_m at t = {t:.4g} s: bounds {b} (current {a})")
    for f in failures:
        print(f"FAILED: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
