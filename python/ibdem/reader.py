"""Reader of an ibdem run folder (docs/outputs.md): run folder -> tables and frames.

Shared by every script in scripts/analysis/ (docs/analysis.md). Reads a *finished* run's files
only; nothing is re-run. Needs numpy; the VTK XML files are parsed directly (the driver writes
them as uncompressed "appended raw" binary, docs/outputs.md), so the vtk module is not needed.

    run = Run("runs/elbow_dem")
    run.case                      # dict: the resolved case.toml (every key, defaults filled in)
    run.series()                  # dict column -> numpy array (series.csv)
    run.exits()                   # dict column -> numpy array (exits.csv; empty arrays if none)
    run.particle_frames()         # list of ParticleFrame, sorted by time (VTK, else dumps)
    run.contact_frames()          # list of ContactFrame (vtk/contacts_*.vtp)
    run.fluid_image(name)         # ImageData of a fluid .vti (fluid_mean.vti, ...), or None
    run.pipe                      # pipe_geometry.PipeGeometry of the case's pipe

Frames are loaded lazily and cached on the Run object, so analyze_run.py parses each file once.
"""
import csv
import math
import os
import re
import sys
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np

from ibdem.pipe import PipeGeometry
from ibdem.progress import Progress
from ibdem.provenance import machine  # noqa: F401  (re-exported: ir.machine())

PROGRESS_MIN_FILES = 40  # frame series at least this long report their reading (stderr)

_VTK_TYPES = {
    "Float64": "f8", "Float32": "f4", "Int64": "i8", "UInt64": "u8", "Int32": "i4",
    "UInt32": "u4", "Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2",
}


def read_vtk_xml(path):
    """Parse a VTK XML file written with appended raw (uncompressed) data or inline ascii.

    Returns (root, arrays): the ElementTree root of the XML header and a dict
    section -> {name: numpy array}, section one of PointData, CellData, FieldData, Points,
    Verts, Lines, Polys; vector arrays have shape (n, components).
    """
    with open(path, "rb") as f:
        data = f.read()
    tag = b"<AppendedData"
    k = data.find(tag)
    if k < 0:
        head, raw = data, b""
    else:
        head = data[:k] + b"</VTKFile>"
        start = data.index(b"_", data.index(b">", k)) + 1
        raw = data[start:]
    root = ET.fromstring(head)
    if root.get("compressor"):
        raise ValueError(f"{path}: compressed VTK files are not supported")
    order = "<" if root.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
    htype = order + ("u8" if root.get("header_type", "UInt32") == "UInt64" else "u4")
    hsize = np.dtype(htype).itemsize
    arrays = {}
    for sec in root.iter():
        if sec.tag not in ("PointData", "CellData", "FieldData", "Points", "Verts", "Lines",
                           "Polys"):
            continue
        out = arrays.setdefault(sec.tag, {})
        for da in sec.findall("DataArray"):
            dt = np.dtype(order + _VTK_TYPES[da.get("type")])
            ncomp = int(da.get("NumberOfComponents", "1"))
            fmt = da.get("format")
            if fmt == "appended":
                off = int(da.get("offset"))
                nbytes = int(np.frombuffer(raw, htype, 1, off)[0])
                a = np.frombuffer(raw, dt, nbytes // dt.itemsize, off + hsize).copy()
            elif fmt == "ascii":
                a = np.array((da.text or "").split(), dtype=dt)
            else:
                raise ValueError(f"{path}: DataArray format {fmt} is not supported")
            if ncomp > 1:
                a = a.reshape(-1, ncomp)
            out[da.get("Name")] = a
    return root, arrays


def read_pvd(path):
    """The (time, absolute file path) entries of a .pvd collection, sorted by time."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    entries = [(float(d.get("timestep")), os.path.join(base, d.get("file")))
               for d in root.iter("DataSet")]
    return sorted(entries)


def read_csv_table(path):
    """A CSV table (one header line) as dict column -> numpy array: float ('nan' allowed), or
    str for a column that is not all numbers.

    A cut-short last line (a crashed run) is dropped."""
    cols = {}
    if not os.path.exists(path):
        return cols
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return cols
    header = rows[0]
    body = [r for r in rows[1:] if len(r) == len(header)]
    for j, name in enumerate(header):
        try:
            cols[name] = np.array([float(r[j]) for r in body], dtype=float)
        except ValueError:  # a text column
            cols[name] = np.array([r[j] for r in body])
    return cols


@dataclass
class ParticleFrame:
    """One output time of the grains (arrays in the order of the file)."""
    time: float
    step: int
    id: np.ndarray                 # int64
    x: np.ndarray                  # (n, 3) m
    v: np.ndarray                  # (n, 3) m/s
    radius: np.ndarray             # m
    insertion_time: np.ndarray     # s
    quadrant: np.ndarray           # int64, -1 if not inserted by the inserter
    omega: np.ndarray = None       # (n, 3) rad/s
    force: np.ndarray = None       # (n, 3) N
    fluid_force: np.ndarray = None  # (n, 3) N, the fluid's (runs before 2026-12-18: None)

    @property
    def n(self):
        return len(self.id)

    def speed(self):
        return np.linalg.norm(self.v, axis=1)


@dataclass
class ContactFrame:
    """One output time of the contact network (one row per contact)."""
    time: float
    step: int
    p0: np.ndarray                 # (m, 3) centre of grain i
    p1: np.ndarray                 # (m, 3) centre of grain j, or the wall contact point
    normal_force: np.ndarray       # N, signed along the contact normal
    wall: np.ndarray               # 0 grain-grain, 1 grain-wall
    extra: dict = field(default_factory=dict)


@dataclass
class ImageData:
    """A uniform grid of cells (VTK ImageData): cell (i, j, k) centred at
    origin + ((i+1/2) h_x, (j+1/2) h_y, (k+1/2) h_z); arrays shaped (nz, ny, nx[, comp])."""
    time: float
    origin: np.ndarray
    spacing: np.ndarray
    cells: tuple                   # (nx, ny, nz)
    arrays: dict

    def centres(self, axis):
        return self.origin[axis] + (np.arange(self.cells[axis]) + 0.5) * self.spacing[axis]


def read_vti(path):
    root, arrays = read_vtk_xml(path)
    img = root.find("ImageData")
    ext = [int(v) for v in img.get("WholeExtent").split()]
    cells = (ext[1] - ext[0], ext[3] - ext[2], ext[5] - ext[4])
    origin = np.array([float(v) for v in img.get("Origin").split()])
    spacing = np.array([float(v) for v in img.get("Spacing").split()])
    out = {}
    for name, a in arrays.get("CellData", {}).items():
        shape = (cells[2], cells[1], cells[0]) + (a.shape[1:] if a.ndim > 1 else ())
        out[name] = a.reshape(shape)
    tv = arrays.get("FieldData", {}).get("TimeValue")
    return ImageData(float(tv[0]) if tv is not None else math.nan, origin, spacing, cells, out)


_DUMP_STEP = re.compile(r"particles\.(\d+)\.txt$")


def read_dump(path, fluid_step):
    """One LAMMPS dump frame (docs/outputs.md) as a ParticleFrame."""
    with open(path) as f:
        lines = f.read().splitlines()
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    names = lines[k].split()[2:]
    body = np.array([l.split() for l in lines[k + 1:k + 1 + n]], dtype=float).reshape(n, len(names))
    c = {nm: body[:, j] for j, nm in enumerate(names)}

    def vec(a, b, cc):
        return np.column_stack([c[a], c[b], c[cc]]) if a in c else None
    return ParticleFrame(
        time=step * fluid_step, step=step, id=c["id"].astype(np.int64),
        x=vec("x", "y", "z"), v=vec("vx", "vy", "vz"), radius=c["radius"],
        insertion_time=c.get("insertion_time", np.full(n, np.nan)),
        quadrant=c.get("quadrant", np.full(n, -1.0)).astype(np.int64),
        omega=vec("omegax", "omegay", "omegaz"), force=vec("fx", "fy", "fz"),
        fluid_force=vec("ffluidx", "ffluidy", "ffluidz"))


def _step_of(path):
    m = re.search(r"_(\d+)\.vt[pi]$", path)
    return int(m.group(1)) if m else -1


class Run:
    """A finished run folder (the --out DIR of `ibdem run`)."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        if not os.path.isdir(self.path):
            raise FileNotFoundError(f"{path}: not a run folder")
        case_path = os.path.join(self.path, "case.toml")
        if not os.path.exists(case_path):
            raise FileNotFoundError(f"{case_path}: missing (is {path} an ibdem run folder?)")
        with open(case_path, "rb") as f:
            self.case = tomllib.load(f)
        self.pipe = PipeGeometry.from_case(self.case)
        self._particles = None
        self._contacts = None
        self._series = None
        self._exits = None

    # --- case keys used by the analyses ---------------------------------------------------
    @property
    def fluid_step(self):
        return float(self.case.get("time", {}).get("fluid_step", 1e-3))

    @property
    def grain_diameter(self):
        return float(self.case.get("particles", {}).get("diameter", 0.006))

    @property
    def inlet_velocity(self):
        inlet = self.case.get("inlet", {})
        if "velocity" in inlet:
            return float(inlet["velocity"])
        sched = inlet.get("schedule")
        return float(sched[0][1]) if sched else 0.06

    def region(self, name):
        """analysis.horizontal (an x-range) or analysis.vertical (a z-range), m."""
        default = {"horizontal": [0.0381, 0.0635], "vertical": [0.0508, 0.0762]}[name]
        return [float(v) for v in self.case.get("analysis", {}).get(name, default)]

    # --- tables ----------------------------------------------------------------------------
    def series(self):
        if self._series is None:
            self._series = read_csv_table(os.path.join(self.path, "series.csv"))
            if not self._series:
                raise FileNotFoundError(f"{self.path}/series.csv: missing or empty")
        return self._series

    def exits(self):
        if self._exits is None:
            e = read_csv_table(os.path.join(self.path, "exits.csv"))
            names = ["time", "id", "x", "y", "z", "vx", "vy", "vz", "end", "insertion_time",
                     "quadrant"]
            self._exits = {k: e.get(k, np.zeros(0)) for k in names}
        return self._exits

    # --- frames ----------------------------------------------------------------------------
    def particle_frames(self, source="auto"):
        """Every particle output, sorted by time: from particles.pvd (VTK) if it lists files,
        else from dump/particles.<step>.txt. source = "vtk" or "dump" forces one."""
        if self._particles is not None and source == "auto":
            return self._particles
        pvd = os.path.join(self.path, "particles.pvd")
        dump_dir = os.path.join(self.path, "dump")
        frames = []
        entries = read_pvd(pvd) if os.path.exists(pvd) else []  # empty when output.vtk = false
        if source == "vtk" or (source == "auto" and entries):
            bar = Progress(f"reading {os.path.basename(self.path)}/particles.pvd", len(entries),
                           enabled=len(entries) >= PROGRESS_MIN_FILES)
            for t, p in entries:
                bar.step()
                _, a = read_vtk_xml(p)
                pd = a.get("PointData", {})
                n = len(pd.get("id", []))
                x = a.get("Points", {}).get("Points", np.zeros((0, 3))).reshape(-1, 3)
                frames.append(ParticleFrame(
                    time=t, step=_step_of(p), id=pd["id"].astype(np.int64), x=x,
                    v=pd["velocity"].reshape(-1, 3), radius=pd["radius"],
                    insertion_time=pd.get("insertion_time", np.full(n, np.nan)),
                    quadrant=pd.get("inlet_quadrant", np.full(n, -1)).astype(np.int64),
                    omega=pd.get("angular_velocity", np.zeros((n, 3))).reshape(-1, 3),
                    force=pd.get("force", np.zeros((n, 3))).reshape(-1, 3),
                    fluid_force=(pd["fluid_force"].reshape(-1, 3) if "fluid_force" in pd
                                 else None)))
        elif source in ("auto", "dump") and os.path.isdir(dump_dir):
            files = [f for f in os.listdir(dump_dir) if _DUMP_STEP.search(f)]
            files.sort(key=lambda f: int(_DUMP_STEP.search(f).group(1)))
            bar = Progress(f"reading {os.path.basename(self.path)}/dump", len(files),
                           enabled=len(files) >= PROGRESS_MIN_FILES)
            for f in files:
                bar.step()
                frames.append(read_dump(os.path.join(dump_dir, f), self.fluid_step))
        else:
            raise Skip(f"{self.path}: no particle outputs (particles.pvd or dump/)")
        frames.sort(key=lambda fr: fr.time)
        if not frames:
            raise Skip(f"{self.path}: no particle frames")
        if source == "auto":
            self._particles = frames
        return frames

    def contact_frames(self):
        """Every contact-network output (contacts.pvd), sorted by time; [] if none."""
        if self._contacts is None:
            pvd = os.path.join(self.path, "contacts.pvd")
            self._contacts = []
            if os.path.exists(pvd):  # an empty collection when output.vtk = false
                entries = read_pvd(pvd)
                bar = Progress(f"reading {os.path.basename(self.path)}/contacts.pvd", len(entries),
                               enabled=len(entries) >= PROGRESS_MIN_FILES)
                for t, p in entries:
                    bar.step()
                    self._contacts.append(self.read_contacts(p, t))
        return self._contacts

    @staticmethod
    def read_contacts(path, t):
        _, a = read_vtk_xml(path)
        pts = a.get("Points", {}).get("Points", np.zeros((0, 3))).reshape(-1, 3)
        conn = a.get("Lines", {}).get("connectivity", np.zeros(0, np.int64)).astype(np.int64)
        cd = a.get("CellData", {})
        extra = {k: v for k, v in cd.items() if k not in ("normal_force", "wall")}
        return ContactFrame(time=t, step=_step_of(path), p0=pts[conn[0::2]], p1=pts[conn[1::2]],
                            normal_force=cd.get("normal_force", np.zeros(len(conn) // 2)),
                            wall=cd.get("wall", np.zeros(len(conn) // 2)).astype(np.int64),
                            extra=extra)

    def frame_at(self, t, frames=None):
        """The frame whose time is nearest t."""
        frames = self.particle_frames() if frames is None else frames
        return min(frames, key=lambda fr: abs(fr.time - t)) if frames else None

    # --- fluid -----------------------------------------------------------------------------
    def fluid_image(self, name):
        """A fluid image file of the run folder (e.g. "fluid_mean.vti", "fluid_mean_y0.vti"),
        or None when the run wrote none."""
        p = os.path.join(self.path, name)
        return read_vti(p) if os.path.exists(p) else None

    def fluid_series(self, pvd_name="fluid_y0.pvd"):
        """(time, path) entries of a fluid .pvd series; [] if absent."""
        p = os.path.join(self.path, pvd_name)
        return read_pvd(p) if os.path.exists(p) else []


def track(frames):
    """Per-grain histories over the frames: dict id -> (frame indices, row indices)."""
    hist = {}
    for k, fr in enumerate(frames):
        for r, gid in enumerate(fr.id.tolist()):
            h = hist.get(gid)
            if h is None:
                hist[gid] = h = ([], [])
            h[0].append(k)
            h[1].append(r)
    return {g: (np.array(a), np.array(b)) for g, (a, b) in hist.items()}


def read_csv_rows(path):
    """The data rows of a CSV file written by write_csv (header skipped), as lists of text."""
    with open(path, newline="") as f:
        r = csv.reader(f)
        next(r, None)
        return [row for row in r]


def write_csv(path, header, rows):
    """Write a CSV table: one header line, then rows (numbers as repr, shortest round trip)."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([_fmt(v) for v in r])


def _fmt(v):
    if isinstance(v, (bool, np.bool_)):
        return int(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return "nan" if math.isnan(v) else repr(v)
    return v


def write_summary(path, items):
    """A key-value summary table: rows (quantity, value, unit, definition)."""
    write_csv(path, ["quantity", "value", "unit", "definition"], items)


def analysis_main(description, run_fn, add_args=None):
    """Command line shared by the analysis scripts: SCRIPT RUN_DIR [--out DIR] [options]."""
    import argparse
    ap = argparse.ArgumentParser(description=description,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="a finished ibdem run folder (ibdem run ... --out RUN_DIR)")
    ap.add_argument("--out", help="output folder (default RUN_DIR/analysis)")
    if add_args:
        add_args(ap)
    args = ap.parse_args()
    out = args.out or os.path.join(args.run_dir, "analysis")
    os.makedirs(out, exist_ok=True)
    opts = {k: v for k, v in vars(args).items() if k not in ("run_dir", "out")}
    try:
        summary = run_fn(Run(args.run_dir), out, **opts)
    except Skip as e:
        print(f"skipped: {e}")
        return
    for q, v, unit, _ in summary or []:
        print(f"{q} = {v} {unit}")


def contact_indices(pframe, cframe):
    """Rows of pframe's grains at the ends of each contact of cframe (same output step): arrays
    (i, j), j = -1 for a wall contact. The contact file's line ends are the grain centres
    written bit for bit as in the particle file, so they are matched exactly; an end that
    matches no grain (frames of different steps) gives -1 in i as well."""
    index = {row.tobytes(): k for k, row in enumerate(np.ascontiguousarray(pframe.x))}
    i = np.array([index.get(p.tobytes(), -1) for p in np.ascontiguousarray(cframe.p0)], int)
    j = np.array([index.get(p.tobytes(), -1) if w == 0 else -1
                  for p, w in zip(np.ascontiguousarray(cframe.p1), cframe.wall)], int)
    return i, j


class Skip(Exception):
    """Raised by an analysis whose inputs the run does not have (e.g. no fluid outputs)."""
