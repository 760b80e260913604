"""A rotorwake run directory as pandas DataFrames and numpy arrays.

The layout is the one of docs/output-files.md: CSV files whose first line is the header, each
with a `<stem>.units.json` sidecar (units and provenance), manifest.json, wake/<rotor>_<step>.vtp
snapshots listed in wake.pvd, probes/<name>.csv, bvi/<step>.csv.
"""
import base64
import json
import pathlib
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np
import pandas as pd


def _read_csv(path):
    """A CSV of the run with its units attached as frame.attrs["units"] (name -> unit)."""
    frame = pd.read_csv(path)
    sidecar = path.with_suffix(".units.json")
    if sidecar.exists():
        meta = json.loads(sidecar.read_text())
        frame.attrs["units"] = {c["name"]: c["unit"] for c in meta.get("columns", [])}
        frame.attrs["sidecar"] = meta
    return frame


def _zlib_bytes(text):
    """The bytes of a compressor="vtkZLibDataCompressor" inline array: base64 of the header
    [blocks, block size, last block's size (0: full), compressed size of each block] (UInt64),
    then, encoded separately, base64 of the deflated blocks."""
    blocks, block_size, last = struct.unpack("<3Q", base64.b64decode(text[:32]))
    header_chars = 4 * ((24 + 8 * blocks + 2) // 3)
    sizes = struct.unpack(f"<{blocks}Q", base64.b64decode(text[:header_chars])[24:])
    data = base64.b64decode(text[header_chars:])
    out, at = [], 0
    for size in sizes:
        out.append(zlib.decompress(data[at:at + size]))
        at += size
    raw = b"".join(out)
    expected = 0 if blocks == 0 else (blocks - 1) * block_size + (last or block_size)
    if len(raw) != expected:
        raise ValueError(f"compressed array inflates to {len(raw)} bytes, header says {expected}")
    return raw


def _data_array(element, compressed=False):
    """A VTK XML DataArray written format="binary" (UInt64 byte count, then raw little-endian
    values, base64 encoded; or zlib blocks when `compressed`) or format="ascii", as a numpy
    array."""
    dtype = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4",
             "UInt64": "<u8", "UInt8": "u1"}[element.get("type")]
    components = int(element.get("NumberOfComponents", "1"))
    text = "".join((element.text or "").split())
    if element.get("format") == "ascii":
        values = np.array((element.text or "").split(), dtype=dtype)
    elif compressed:
        values = np.frombuffer(_zlib_bytes(text), dtype=dtype)
    else:
        raw = base64.b64decode(text)
        (count,) = struct.unpack("<Q", raw[:8])
        values = np.frombuffer(raw[8:8 + count], dtype=dtype)
    return values.reshape(-1, components) if components > 1 else values


def _vtk_file(path):
    """(root element, array decoder, TimeValue or None) of a VTK XML file of the run."""
    root = ET.parse(path).getroot()
    compressed = root.get("compressor") == "vtkZLibDataCompressor"

    def array(element):
        return _data_array(element, compressed)

    time_s = None
    for a in root.iter("DataArray"):
        if a.get("Name") == "TimeValue":
            time_s = float(array(a)[0])
    return root, array, time_s


def read_vts(path):
    """A plane probe's .vts grid: "points" (nv, nu, 3) and every point array (nv, nu[, k]), at
    index [j, i] for the grid point origin + i/(nu-1) u + j/(nv-1) v, and the file's "time_s"."""
    root, array, time_s = _vtk_file(path)
    grid = root.find("StructuredGrid")
    extent = [int(v) for v in grid.get("WholeExtent").split()]
    nu, nv = extent[1] + 1, extent[3] + 1
    piece = grid.find("Piece")
    out = {"time_s": time_s, "points": array(piece.find("Points/DataArray")).reshape(nv, nu, 3)}
    for a in piece.findall("PointData/DataArray"):
        values = array(a)
        out[a.get("Name")] = values.reshape((nv, nu) + values.shape[1:])
    return out


def read_vtp(path):
    """A .vtp snapshot: one dict per polyline (filament) with "points" ((n, 3), metres, z up),
    every point-data array sliced to it, the file's "time_s", and its cell data in "cell"
    (per-filament values; "blade" 1 … N_b and "trailer", 0 the tip vortex, also as ints)."""
    root, array, time_s = _vtk_file(path)
    piece = root.find("PolyData/Piece")
    lines = piece.find("Lines")
    if lines is None:
        return []
    points = array(piece.find("Points/DataArray"))
    point_data = {a.get("Name"): array(a) for a in piece.findall("PointData/DataArray")}
    cells = {a.get("Name"): array(a) for a in lines.findall("DataArray")}
    cell_data = {a.get("Name"): array(a) for a in piece.findall("CellData/DataArray")}
    # VTK orders cell data vertices first, then polylines.
    first_line = 0
    verts = piece.find("Verts")
    if verts is not None:
        offsets = [a for a in verts.findall("DataArray") if a.get("Name") == "offsets"]
        first_line = len(array(offsets[0])) if offsets else 0
    filaments, start = [], 0
    for i, end in enumerate(cells["offsets"]):
        index = cells["connectivity"][start:end]
        filament = {"points": points[index], "time_s": time_s,
                    "cell": {name: values[first_line + i] for name, values in cell_data.items()}}
        for name, values in point_data.items():
            filament[name] = values[index]
        for name in ("blade", "trailer"):
            if name in filament["cell"]:
                filament[name] = int(filament["cell"][name])
        filaments.append(filament)
        start = end
    return filaments


def read_vtp_polygons(path):
    """The polygons of a .vtp file (the blade surfaces of blade_lines/): "points" (n, k, 3), the
    k corners of each of the n polygons (metres, z up), every point-data array as (n, k), and the
    cell data per polygon in "cell" (VTK's cell order: vertices, lines, then polygons)."""
    root, array, time_s = _vtk_file(path)
    piece = root.find("PolyData/Piece")
    polys = piece.find("Polys")
    if polys is None:
        return {"points": np.zeros((0, 0, 3)), "time_s": time_s, "cell": {}}
    cells = {a.get("Name"): array(a) for a in polys.findall("DataArray")}
    offsets, connectivity = cells["offsets"], cells["connectivity"]
    corners = np.diff(np.concatenate(([0], offsets)))
    if len(set(corners)) > 1:
        raise ValueError(f"{path}: polygons with different corner counts {sorted(set(corners))}")
    k = int(corners[0])
    index = connectivity.reshape(-1, k)
    first = sum(len(array(a)) for section in ("Verts", "Lines") if piece.find(section) is not None
                for a in piece.find(section).findall("DataArray") if a.get("Name") == "offsets")
    out = {"points": array(piece.find("Points/DataArray"))[index], "time_s": time_s,
           "cell": {a.get("Name"): array(a)[first:first + len(index)]
                    for a in piece.findall("CellData/DataArray")}}
    for a in piece.findall("PointData/DataArray"):
        out[a.get("Name")] = array(a)[index]
    return out


class Run:
    """One run directory. Tables are read on first use."""

    def __init__(self, directory):
        self.directory = pathlib.Path(directory)
        manifest = self.directory / "manifest.json"
        if not manifest.exists():
            raise FileNotFoundError(f"{manifest}: not a rotorwake run directory")
        self.manifest = json.loads(manifest.read_text())
        self._tables = {}

    def _table(self, relative):
        if relative not in self._tables:
            path = self.directory / relative
            if not path.exists():
                partial = path.with_name(path.name + ".partial")
                if not partial.exists():
                    raise FileNotFoundError(f"{path}: no such file in the run")
                path = partial
            self._tables[relative] = _read_csv(path)
        return self._tables[relative]

    @property
    def complete(self):
        return self.manifest.get("status") == "complete"

    @property
    def history(self):
        return self._table("history.csv")

    @property
    def blades(self):
        return self._table("blades.csv")

    @property
    def spanwise(self):
        return self._table("spanwise.csv")

    def units(self, table):
        """{column: unit} of "history", "blades", "spanwise" or a path relative to the run."""
        name = table if table.endswith(".csv") else table + ".csv"
        return self._table(name).attrs.get("units", {})

    @property
    def probes(self):
        folder = self.directory / "probes"
        return {p.stem: self._table(f"probes/{p.name}") for p in sorted(folder.glob("*.csv"))}

    @property
    def bvi(self):
        """{step: DataFrame of the BVI points at that step}."""
        folder = self.directory / "bvi"
        return {int(p.stem): self._table(f"bvi/{p.name}") for p in sorted(folder.glob("*.csv"))}

    @property
    def wake_steps(self):
        """The steps with a wake snapshot, in order."""
        steps = {int(p.stem.rsplit("_", 1)[1]) for p in (self.directory / "wake").glob("*.vtp")}
        return sorted(steps)

    def wake(self, step):
        """{rotor: [filament dicts]} of the snapshot at `step` (read_vtp)."""
        return self._snapshot("wake", step)

    def blade_lines(self, step):
        """{rotor: [one dict per blade]} at snapshot `step`: "points" along the blade's lifting
        line (its sections' quarter-chord points, z up), the section values per point (r_R,
        gamma_m2_s, Cl, alpha_deg, inflow_m_s, Fn_N_m) and "blade" 1 … N_b."""
        return self._snapshot("blade_lines", step)

    def blade_surfaces(self, step):
        """{rotor: read_vtp_polygons} at snapshot `step`: one quadrilateral per blade section from
        leading to trailing edge, at its chord and pitch, with the section's values ("r_R",
        "gamma_m2_s", "Cl", …, per corner) and cell["blade"] 1 … N_b."""
        out = {}
        for p in sorted((self.directory / "blade_lines").glob(f"*_{step:06d}.vtp")):
            out[p.stem.rsplit("_", 1)[0]] = read_vtp_polygons(p)
        return out

    def plane_probe(self, name, step):
        """The plane probe `name` at snapshot `step` (read_vts): its grid of points and
        velocity_m_s in the probe's frame."""
        path = self.directory / "probes" / f"{name}_{step:06d}.vts"
        if not path.exists():
            raise FileNotFoundError(f"{path}: no such plane-probe grid in the run")
        return read_vts(path)

    def _snapshot(self, folder, step):
        out = {}
        for p in sorted((self.directory / folder).glob(f"*_{step:06d}.vtp")):
            out[p.stem.rsplit("_", 1)[0]] = read_vtp(p)
        return out


def read_run(directory):
    """Opens a run directory (manifest.json must exist)."""
    return Run(directory)
