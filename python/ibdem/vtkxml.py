"""Writers of VTK XML files in the program's own layout (docs/outputs.md: version 1.0, UInt64
headers, "appended raw" little-endian data), for outputs of the package (the wall-wear surface)
and for test run folders. The reader is ibdem.reader.read_vtk_xml."""
import os

import numpy as np

_TYPES = {"f8": "Float64", "f4": "Float32", "i8": "Int64", "u8": "UInt64", "i4": "Int32",
          "u1": "UInt8"}


class _Appended:
    def __init__(self):
        self.blobs, self.offset = [], 0

    def array(self, name, a):
        a = np.ascontiguousarray(a)
        dt = a.dtype.newbyteorder("<")
        a = a.astype(dt, copy=False)
        ncomp = a.shape[1] if a.ndim > 1 else 1
        raw = a.tobytes()
        xml = (f'<DataArray type="{_TYPES[dt.kind + str(dt.itemsize)]}"'
               + (f' Name="{name}"' if name else "")
               + (f' NumberOfComponents="{ncomp}"' if ncomp > 1 else "")
               + f' format="appended" offset="{self.offset}"/>')
        blob = np.uint64(len(raw)).tobytes() + raw
        self.blobs.append(blob)
        self.offset += len(blob)
        return xml

    def tail(self):
        return b'<AppendedData encoding="raw">_' + b"".join(self.blobs) + b"</AppendedData>\n</VTKFile>\n"


def _head(kind):
    return (f'<?xml version="1.0"?>\n<VTKFile type="{kind}" version="1.0" '
            'byte_order="LittleEndian" header_type="UInt64">\n')


def _field(ap, time):
    if time is None:
        return ""
    return f"<FieldData>{ap.array('TimeValue', np.array([float(time)]))}</FieldData>\n"


def _write(path, text, ap):
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(text.encode())
        f.write(ap.tail())
    os.replace(tmp, path)


def write_polydata(path, points, point_data=None, cell_data=None, verts=False, lines=None,
                   polys=None, time=None):
    """points (n, 3); verts: one vertex cell per point; lines: (m, 2) point indices; polys: list
    of point-index lists; point_data / cell_data: {name: array}."""
    ap = _Appended()
    pts = np.asarray(points, float).reshape(-1, 3)
    n = len(pts)
    body = _head("PolyData") + "<PolyData>\n" + _field(ap, time)
    cells = {}
    if verts:
        cells["Verts"] = (np.arange(n, dtype=np.int64), np.arange(1, n + 1, dtype=np.int64))
    if lines is not None:
        ln = np.asarray(lines, np.int64).reshape(-1, 2)
        cells["Lines"] = (ln.ravel(), 2 * np.arange(1, len(ln) + 1, dtype=np.int64))
    if polys is not None:
        conn = np.concatenate([np.asarray(p, np.int64) for p in polys]) if polys else np.zeros(0, np.int64)
        cells["Polys"] = (conn, np.cumsum([len(p) for p in polys]).astype(np.int64))
    counts = {k: len(v[1]) for k, v in cells.items()}
    body += (f'<Piece NumberOfPoints="{n}" NumberOfVerts="{counts.get("Verts", 0)}" '
             f'NumberOfLines="{counts.get("Lines", 0)}" NumberOfStrips="0" '
             f'NumberOfPolys="{counts.get("Polys", 0)}">\n')
    body += f"<Points>{ap.array('Points', pts)}</Points>\n"
    for tag, data in (("PointData", point_data), ("CellData", cell_data)):
        body += f"<{tag}>" + "".join(ap.array(k, v) for k, v in (data or {}).items()) + f"</{tag}>\n"
    for k, (conn, off) in cells.items():
        body += f"<{k}>{ap.array('connectivity', conn)}{ap.array('offsets', off)}</{k}>\n"
    body += "</Piece>\n</PolyData>\n"
    _write(path, body, ap)


def write_image(path, origin, spacing, cells, cell_data, time=None):
    """Cell arrays shaped (nz, ny, nx[, comp]) or flat with i fastest."""
    ap = _Appended()
    nx, ny, nz = cells
    ext = f"0 {nx} 0 {ny} 0 {nz}"
    body = (_head("ImageData") + f'<ImageData WholeExtent="{ext}" Origin="{" ".join(map(repr, map(float, origin)))}" '
            f'Spacing="{" ".join(map(repr, map(float, spacing)))}">\n' + _field(ap, time)
            + f'<Piece Extent="{ext}">\n<PointData></PointData>\n<CellData>')
    for k, v in cell_data.items():
        v = np.asarray(v)
        comp = v.shape[-1] if v.ndim in (2, 4) else 1
        body += ap.array(k, v.reshape(-1, comp) if comp > 1 else v.ravel())
    body += "</CellData>\n</Piece>\n</ImageData>\n"
    _write(path, body, ap)


def write_pvd(path, entries):
    """entries: [(time, file relative to the .pvd)]."""
    rows = "".join(f'    <DataSet timestep="{t!r}" part="0" file="{f}"/>\n' for t, f in entries)
    with open(path + ".tmp", "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0" '
                f'byte_order="LittleEndian" header_type="UInt64">\n  <Collection>\n{rows}'
                "  </Collection>\n</VTKFile>\n")
    os.replace(path + ".tmp", path)
