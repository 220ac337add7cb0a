"""Opens a run's snapshots in ParaView (pvpython), colours them by one field and saves a picture
per snapshot.

    xvfb-run -a pvpython scripts/paraview_open.py OUT_DIR [--field crack_class] [--magnify 1]
        [--width 1000] [--out OUT_DIR/paraview] [--list]

It reads OUT_DIR/snapshots_reference.xdmf (the grids on the reference positions) and warps them
by displacement_m × --magnify, so the shape is the deformed one (× M). Coded fields (crack_class,
mineral_index, bond_state_class, event_code, the flags) are coloured by category with a legend
naming each value, from the XDMF's legend:<field> Information. Other fields get one colour range
over all snapshots (ParaView's own default takes it from the first snapshot, all zeros before
the loading, and keeps it). Bond fields are drawn over the cells in grey; for bond_state_class
only the ruptured bonds. Writes OUT/<field>_NNNNN.png, one per snapshot, and prints a line each.
Exit status: 0 done; 1 an error (a message); 2 bad arguments.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager as sm
from paraview.simple import (ColorBy, CreateView, Delete, ExtractBlock, GetColorTransferFunction, GetScalarBar,
                             Hide, SaveScreenshot, Show, Text, Threshold, WarpByVector, Xdmf3ReaderT)

# Category colours (r, g, b in 0..1). The crack classes as `gbdvib pictures` draws them; the
# minerals a light palette, so that cracks over them stand out.
CRACK = [(0.85, 0.85, 0.85), (0.89, 0.10, 0.11), (1.00, 0.50, 0.00), (0.10, 0.30, 0.95), (0.75, 0.00, 0.75)]
PALETTE = [(0.90, 0.87, 0.80), (0.96, 0.72, 0.70), (0.25, 0.22, 0.20), (0.65, 0.80, 0.60), (0.70, 0.75, 0.90),
           (0.95, 0.90, 0.55), (0.80, 0.65, 0.85), (0.60, 0.85, 0.85)]
COLOURS = {"crack_class": CRACK, "bond_state_class": [CRACK[0], CRACK[1], CRACK[3], CRACK[4]]}
BOND_FIELDS = ("bond_state_class", "crack_face_shear_force_N_per_m", "interface_bond_flag")


def legends(xdmf):
    """legend:<field> Information of the XDMF's Domain: {field: [name of code 0, 1, …]}."""
    out = {}
    for info in ET.parse(xdmf).getroot().iter("Information"):
        name = info.get("Name", "")
        if name.startswith("legend:"):
            out[name[len("legend:"):]] = [kv.split("=", 1)[1] for kv in info.get("Value", "").split(";") if kv]
    return out


def field_range(source, association, field, times):
    """The range of a field over every snapshot (vectors: of the magnitude)."""
    lo, hi = float("inf"), float("-inf")
    for t in times:
        source.UpdatePipeline(t)
        arrays = source.CellData if association == "CELLS" else source.PointData
        a, b = arrays[field].GetRange(-1)
        lo, hi = min(lo, a), max(hi, b)
    return (lo, hi) if hi > lo else (lo, lo + 1.0)


def title_of(data, names):
    """The title of a snapshot from its field data: event, step, strain, stress."""
    it = data.NewIterator() if data.IsA("vtkCompositeDataSet") else None
    leaf = data
    if it is not None:
        it.InitTraversal()
        leaf = it.GetCurrentDataObject()
    fd = leaf.GetFieldData()
    value = {n: fd.GetArray(n).GetValue(0) for n in ("event_code", "step_index", "axial_strain", "axial_stress_MPa")
             if fd.GetArray(n) is not None}
    if len(value) < 4:
        return ""
    events = names.get("event_code", [])
    code = int(value["event_code"])
    event = events[code] if code < len(events) else str(code)
    return (f"{event}, step {int(value['step_index'])}, strain {100 * value['axial_strain']:.4f} %, "
            f"stress {value['axial_stress_MPa']:.2f} MPa")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("out_dir", help="a run's output folder (snapshots.h5, snapshots_reference.xdmf)")
    p.add_argument("--field", default="crack_class", help="the array to colour by (default crack_class)")
    p.add_argument("--magnify", type=float, default=1.0, help="displacements drawn × this (default 1)")
    p.add_argument("--width", type=int, default=1000, help="picture width in pixels (default 1000)")
    p.add_argument("--out", help="folder of the pictures (default OUT_DIR/paraview)")
    p.add_argument("--list", action="store_true", help="list the fields and their legends, draw nothing")
    a = p.parse_args(argv)
    xdmf = os.path.join(a.out_dir, "snapshots_reference.xdmf")
    if not os.path.exists(xdmf):
        print(f"paraview_open: {xdmf}: no such file (a run writes it beside snapshots.h5 when the case asks "
              f"for snapshots)", file=sys.stderr)
        return 1
    names = legends(xdmf)
    reader = Xdmf3ReaderT(FileName=[xdmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    if not times:
        print(f"paraview_open: {xdmf}: no snapshot yet", file=sys.stderr)
        return 1
    warp = WarpByVector(Input=reader, Vectors=["POINTS", "displacement_m"], ScaleFactor=a.magnify)
    cells = ExtractBlock(Input=warp, Selectors=["//cells"])
    bonds = ExtractBlock(Input=warp, Selectors=["//bonds"])
    cells.UpdatePipeline(times[0])
    bonds.UpdatePipeline(times[0])
    fields = {("CELLS", n, "cells") for n in cells.CellData.keys()}
    fields |= {("POINTS", n, "cells") for n in cells.PointData.keys()}
    fields |= {("CELLS", n, "bonds") for n in bonds.CellData.keys()}
    if a.list:
        for assoc, n, block in sorted(fields, key=lambda f: f[1]):
            print(f"{n}: {block}, {assoc.lower()}" + (f"; codes {dict(enumerate(names[n]))}" if n in names else ""))
        return 0
    pick = [f for f in fields if f[1] == a.field and (f[2] == "bonds") == (a.field in BOND_FIELDS)]
    if not pick:
        print(f"paraview_open: no field {a.field}; there are {', '.join(sorted({f[1] for f in fields}))}",
              file=sys.stderr)
        return 2
    assoc, field, block = pick[0]
    source = bonds if block == "bonds" else cells
    out = a.out or os.path.join(a.out_dir, "paraview")
    os.makedirs(out, exist_ok=True)

    view = CreateView("RenderView")
    view.ViewSize = [a.width, int(a.width * 0.75)]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    if block == "bonds":  # the cells underneath, grey
        under = Show(cells, view)
        ColorBy(under, None)
        under.AmbientColor = under.DiffuseColor = [0.85, 0.85, 0.85]
        if field == "bond_state_class":  # the intact bonds would hide everything
            source = Threshold(Input=bonds, Scalars=["CELLS", field], LowerThreshold=1, UpperThreshold=255)
    shown = Show(source, view)
    # unlit: the picture shows the category colours themselves, not shaded ones
    for d in [shown] + ([under] if block == "bonds" else []):
        d.Ambient, d.Diffuse = 1.0, 0.0
    if assoc == "POINTS":
        ColorBy(shown, ("POINTS", field, "Magnitude"))
    else:
        ColorBy(shown, ("CELLS", field))
    lut = GetColorTransferFunction(field)
    bar = GetScalarBar(lut, view)
    bar.Title = field
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    if field in names:  # categories, each value named
        lut.InterpretValuesAsCategories = 1
        lut.Annotations = [x for i, n in enumerate(names[field]) for x in (str(i), n)]
        colours = COLOURS.get(field, PALETTE)
        lut.IndexedColors = [c for i in range(len(names[field])) for c in colours[i % len(colours)]]
    else:
        lut.AutomaticRescaleRangeMode = "Never"
        lo, hi = field_range(source, assoc, field, times)
        lut.RescaleTransferFunction(lo, hi)
    shown.SetScalarBarVisibility(view, True)
    caption = Text()
    caption_display = Show(caption, view)
    caption_display.Color = [0, 0, 0]
    caption_display.WindowLocation = "Upper Center"
    caption_display.FontSize = 14

    # the camera on the last (most deformed) snapshot, the same for all: the pictures line up
    view.ViewTime = times[-1]
    view.ResetCamera()
    for i, t in enumerate(times):
        view.ViewTime = t
        reader.UpdatePipeline(t)
        caption.Text = f"{field}: " + title_of(sm.Fetch(reader), names)
        png = os.path.join(out, f"{field}_{i:05d}.png")
        SaveScreenshot(png, view, ImageResolution=view.ViewSize)
        print(f"  {png}: t {t * 1e3:.4g} ms, {caption.Text}")
    Hide(caption, view)
    # The view closed here, while its X display is still there: left to pvpython's exit, its
    # OpenGL context is torn down after Xvfb's and the process ends with GLXBadContext, status 1.
    Delete(view)
    del view
    print(f"paraview_open: {len(times)} pictures of {field} in {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
