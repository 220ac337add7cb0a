#!/usr/bin/python3
"""Checks an XDMF file against the HDF5 file it names: every HDF DataItem's dataset exists with
the shape and number type the XDMF says, topologies and attributes agree with the grid's sizes,
attribute names carry their unit, geometry and vectors have three components with z = 0, every
coded array has a legend naming each of its values; a snapshot series (one Temporal collection
per block) lists every snapshot group in each block, at times that strictly increase, under the
same block name at every step.

Usage: tests/check_xdmf.py FILE.xdmf   (exit status 0: valid; 1: the problems are printed)
Uses Debian's python3-h5py and python3-numpy, seen by /usr/bin/python3.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

# XDMF NumberType + Precision → numpy dtype
DTYPES = {("Float", "8"): np.float64, ("Float", "4"): np.float32, ("Int", "4"): np.int32,
          ("Int", "8"): np.int64, ("UInt", "4"): np.uint32, ("UChar", "1"): np.uint8,
          ("Char", "1"): np.int8}
# attribute names end in their unit; dimensionless ones in what they are
SUFFIXES = ("_m", "_m_s", "_N_per_m", "_MPa", "_s", "_fraction", "_index", "_flag", "_bits", "_class",
            "_strain", "_code")
# arrays of codes, each of which needs a legend:<name> Information in the Domain
CODED = ("_class", "_flag", "_code", "mineral_index", "mineral")


class Checker:
    def __init__(self, path):
        self.path = path
        self.dir = os.path.dirname(os.path.abspath(path))
        self.files = {}
        self.problems = []
        self.items = 0
        self.legends = {}   # array name → value names
        self.codes = {}     # coded array name → the largest value seen

    def problem(self, msg):
        self.problems.append(msg)

    def h5(self, name):
        if name not in self.files:
            self.files[name] = h5py.File(os.path.join(self.dir, name), "r")
        return self.files[name]

    def data_item(self, item, where):
        """The dataset an HDF DataItem names (checked), or None."""
        if item.get("Format") == "XML" and item.get("Dimensions") == "1":
            try:
                float(item.text)
            except (TypeError, ValueError):
                self.problem(f"{where}: inline value {item.text!r} is not a number")
            return None
        if item.get("Format") != "HDF":
            self.problem(f"{where}: a DataItem not in HDF format")
            return None
        self.items += 1
        text = item.text.strip()
        if ":" not in text:
            self.problem(f"{where}: DataItem '{text}' is not FILE:/DATASET")
            return None
        fname, dname = text.split(":", 1)
        try:
            f = self.h5(fname)
        except OSError as e:
            self.problem(f"{where}: cannot open {fname}: {e}")
            return None
        if dname not in f or not isinstance(f[dname], h5py.Dataset):
            self.problem(f"{where}: {fname}:{dname} does not exist")
            return None
        ds = f[dname]
        dims = tuple(int(d) for d in item.get("Dimensions", "").split())
        if tuple(ds.shape) != dims:
            self.problem(f"{where}: {dname} has shape {ds.shape}, the XDMF says {dims}")
        key = (item.get("NumberType", "Float"), item.get("Precision", "4"))
        want = DTYPES.get(key)
        if want is None:
            self.problem(f"{where}: unknown NumberType/Precision {key}")
        elif ds.dtype != np.dtype(want):
            self.problem(f"{where}: {dname} is {ds.dtype}, the XDMF says {key[0]} {key[1]} ({np.dtype(want)})")
        return ds

    def uniform_grid(self, grid, where):
        geo = grid.find("Geometry")
        top = grid.find("Topology")
        if geo is None or top is None:
            self.problem(f"{where}: a grid without Geometry or Topology")
            return
        gds = self.data_item(geo.find("DataItem"), f"{where}/Geometry")
        nodes = gds.shape[0] if gds is not None else None
        if geo.get("GeometryType") != "XYZ":
            self.problem(f"{where}: {geo.get('GeometryType')} geometry, not XYZ (ParaView's filters want 3D points)")
        elif gds is not None and (gds.shape[1:] != (3,) or np.any(gds[:, 2] != 0)):
            self.problem(f"{where}: XYZ geometry of shape {gds.shape} or with z != 0")
        ncell = int(top.get("NumberOfElements", "-1"))
        tds = self.data_item(top.find("DataItem"), f"{where}/Topology")
        kind = top.get("TopologyType")
        if tds is not None:
            conn = tds[()]
            if kind == "Mixed":
                counted, k, ids = 0, 0, []
                per = {4: 3, 5: 4}
                while k < len(conn):
                    t = int(conn[k])
                    if t not in per:
                        self.problem(f"{where}: Mixed cell type {t} at {k}")
                        break
                    ids.extend(conn[k + 1:k + 1 + per[t]])
                    k += 1 + per[t]
                    counted += 1
                if counted != ncell:
                    self.problem(f"{where}: Mixed list holds {counted} cells, NumberOfElements {ncell}")
                conn = np.array(ids)
            else:
                npe = int(top.get("NodesPerElement", "0"))
                if tds.shape != (ncell, npe):
                    self.problem(f"{where}: {kind} connectivity {tds.shape} for {ncell} × {npe}")
            if nodes is not None and len(conn) and (conn.min() < 0 or conn.max() >= nodes):
                self.problem(f"{where}: node ids outside 0..{nodes - 1}")
        names = set()
        for a in grid.findall("Attribute"):
            name = a.get("Name", "")
            aw = f"{where}/Attribute {name}"
            if name in names:
                self.problem(f"{aw}: named twice")
            names.add(name)
            if not name.endswith(SUFFIXES):
                self.problem(f"{aw}: the name does not end in a unit or a dimensionless kind {SUFFIXES}")
            if a.get("Center") == "Grid":
                if a.find("DataItem").get("Format") != "XML":
                    self.problem(f"{aw}: a Grid attribute not inline")
                self.data_item(a.find("DataItem"), aw)
                if name == "event_code":
                    self.code_seen(name, int(float(a.find("DataItem").text)))
                continue
            ds = self.data_item(a.find("DataItem"), aw)
            if ds is None:
                continue
            if a.get("AttributeType") == "Vector" and (ds.ndim != 2 or ds.shape[1] != 3 or np.any(ds[:, 2] != 0)):
                self.problem(f"{aw}: a Vector of shape {ds.shape} or with z != 0 (ParaView's Warp By Vector "
                             f"and Glyph want 3 components)")
            if any(name.endswith(c) for c in CODED) and ds.size:
                self.code_seen(name, int(ds[()].max()))
            n = nodes if a.get("Center") == "Node" else ncell
            if ds.shape[0] != n:
                self.problem(f"{aw}: {ds.shape[0]} values for {n} {a.get('Center').lower()}s")
            if a.get("AttributeType") == "Scalar" and len(ds.shape) != 1:
                self.problem(f"{aw}: a Scalar of shape {ds.shape}")

    def code_seen(self, name, value):
        self.codes[name] = max(self.codes.get(name, value), value)

    def grid(self, grid, where):
        if grid.get("GridType") == "Collection":
            for k, g in enumerate(grid.findall("Grid")):
                self.grid(g, f"{where}/{g.get('Name', k)}")
        else:
            self.uniform_grid(grid, where)

    def block_series(self, series):
        """One block's Temporal collection: per step an unnamed Spatial grid with its Time
        holding one Uniform grid of the block's name. Returns its times."""
        name = series.get("Name")
        times = []
        for k, s in enumerate(series.findall("Grid")):
            where = f"{name}/step {k}"
            if s.get("Name"):
                self.problem(f"{where}: a named step grid ({s.get('Name')}): ParaView then renames the blocks")
            t = s.find("Time")
            if t is None:
                self.problem(f"{where}: no Time")
            else:
                times.append(float(t.get("Value")))
            inner = s.findall("Grid")
            if len(inner) != 1 or inner[0].get("Name") != name:
                self.problem(f"{where}: holds {[g.get('Name') for g in inner]}, not one grid named {name}")
            self.grid(s, where)
        if any(b <= a for a, b in zip(times, times[1:])):
            self.problem(f"{name}: times do not strictly increase: {times}")
        return times

    def run(self):
        root = ET.parse(self.path).getroot()
        if root.tag != "Xdmf":
            self.problem(f"root element {root.tag}, not Xdmf")
            return
        domain = root.find("Domain")
        for info in domain.findall("Information"):
            if info.get("Name", "").startswith("legend:"):
                names = [kv.split("=", 1) for kv in info.get("Value", "").split(";") if kv]
                if [int(k) for k, _ in names] != list(range(len(names))):
                    self.problem(f"{info.get('Name')}: codes not 0, 1, …: {info.get('Value')}")
                self.legends[info.get("Name")[len("legend:"):]] = [v for _, v in names]
        grids = domain.findall("Grid")
        if not grids:
            self.problem("no Grid under Domain")
            return
        series = [g for g in grids if g.get("CollectionType") == "Temporal"]
        times = []
        if series:
            steps = {g.get("Name"): self.block_series(g) for g in series}
            times = next(iter(steps.values()))
            if any(t != times for t in steps.values()):
                self.problem(f"the blocks list other times: {steps}")
            for fname, f in self.files.items():
                if "snapshots" in f and len(f["snapshots"]) != len(times):
                    self.problem(f"{fname} holds {len(f['snapshots'])} snapshots, the XDMF lists {len(times)}")
        else:
            for g in grids:
                self.grid(g, g.get("Name"))
        for name, top in self.codes.items():
            if name not in self.legends:
                self.problem(f"{name}: coded values without a legend:{name} Information")
            elif top >= len(self.legends[name]):
                self.problem(f"{name}: value {top} beyond its legend {self.legends[name]}")
        for fname, f in self.files.items():
            if "mesh/mineral_names" in f and "mineral_index" in self.legends and \
                    [n.decode() for n in f["mesh/mineral_names"][()]] != self.legends["mineral_index"]:
                self.problem(f"legend:mineral_index {self.legends['mineral_index']} is not {fname}'s mineral_names")
        print(f"{self.path}: {len(times)} time steps ({times[0] * 1e3 if times else 0:.4g} to "
              f"{times[-1] * 1e3 if times else 0:.4g} ms), {self.items} data items checked, "
              f"legends for {sorted(self.legends)}")


def main(path):
    c = Checker(path)
    c.run()
    for p in c.problems:
        print(f"{path}: {p}", file=sys.stderr)
    return 1 if c.problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
