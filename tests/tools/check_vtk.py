#!/usr/bin/python3
"""Open ibdem output files with real readers and check them.

Usage: check_vtk.py [--expect EXPECT.json] FILE...
       check_vtk.py OUTPUT_DIR        (every *.pvd in it, with the files they name, and dump/*.txt)

  .vtp  read with VTK's vtkXMLPolyDataReader
  .vti  read with VTK's vtkXMLImageDataReader
  .pvd  parsed as XML; every referenced file is read with the reader above
  .txt  parsed as a LAMMPS text dump (ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS / ATOMS)

Without --expect, prints a summary of each file and fails only on read errors. With --expect,
EXPECT.json maps each FILE (as given on the command line) to the properties it must have (see
check_* below); values are compared exactly, since the writers store doubles in binary or as
shortest round-trip text. Exit status 0 when every file reads and matches, 1 otherwise.
Needs Debian's python3-vtk9 (run with /usr/bin/python3).
"""
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

errors = []


def fail(path, message):
    errors.append(f"{path}: {message}")


def vtk_read(path, kind):
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader

    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    reader = vtkXMLPolyDataReader() if kind == "vtp" else vtkXMLImageDataReader()
    if not reader.CanReadFile(path):
        fail(path, "the VTK reader cannot read this file")
        return None
    reader.SetFileName(path)
    reader.Update()
    if window.GetOutput().strip():
        fail(path, "VTK reported: " + window.GetOutput().strip())
        return None  # the output of a failed read is not safe to inspect
    return reader.GetOutput()


def arrays(data):
    return {data.GetArrayName(i): data.GetArray(i) for i in range(data.GetNumberOfArrays())}


def compare(path, what, got, want):
    if got != want:
        fail(path, f"{what}: got {got!r}, expected {want!r}")


def check_arrays(path, where, present, want):
    for name, components in want.items():
        if name not in present:
            fail(path, f"{where} array '{name}' missing (has {sorted(present)})")
        else:
            compare(path, f"{where} array '{name}' components",
                    present[name].GetNumberOfComponents(), components)


def check_values(path, present_by_where, values):
    for v in values:
        a = present_by_where[v["where"]].get(v["array"])
        if a is None:
            fail(path, f"no {v['where']} array '{v['array']}' for a value check")
            continue
        compare(path, f"{v['where']} '{v['array']}'[{v['index']}]",
                list(a.GetTuple(v["index"])), list(map(float, v["value"])))


def field_time(data):
    fd = data.GetFieldData()
    a = fd.GetArray("TimeValue") if fd else None
    return a.GetValue(0) if a else None


def check_vtp(path, want):
    d = vtk_read(path, "vtp")
    if d is None:
        return
    print(f"{path}: PolyData, {d.GetNumberOfPoints()} points, {d.GetNumberOfVerts()} verts, "
          f"{d.GetNumberOfLines()} lines, point arrays {sorted(arrays(d.GetPointData()))}, "
          f"cell arrays {sorted(arrays(d.GetCellData()))}")
    if want is None:
        return
    for key, got in (("points", d.GetNumberOfPoints()), ("cells", d.GetNumberOfCells()),
                     ("verts", d.GetNumberOfVerts()), ("lines", d.GetNumberOfLines())):
        if key in want:
            compare(path, key, got, want[key])
    if "time" in want:
        compare(path, "TimeValue", field_time(d), want["time"])
    pa, ca = arrays(d.GetPointData()), arrays(d.GetCellData())
    check_arrays(path, "point", pa, want.get("point_arrays", {}))
    check_arrays(path, "cell", ca, want.get("cell_arrays", {}))
    for p in want.get("point_coords", []):
        compare(path, f"point {p['index']}", list(d.GetPoint(p["index"])), p["value"])
    for c in want.get("line_ends", []):
        cell = d.GetCell(c["cell"])
        compare(path, f"cell {c['cell']} point ids",
                [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())], c["value"])
    check_values(path, {"point": pa, "cell": ca}, want.get("values", []))


def check_vti(path, want):
    d = vtk_read(path, "vti")
    if d is None:
        return
    print(f"{path}: ImageData, dimensions {d.GetDimensions()}, {d.GetNumberOfCells()} cells, "
          f"cell arrays {sorted(arrays(d.GetCellData()))}")
    if want is None:
        return
    for key, got in (("dimensions", list(d.GetDimensions())), ("origin", list(d.GetOrigin())),
                     ("spacing", list(d.GetSpacing())), ("cells", d.GetNumberOfCells())):
        if key in want:
            compare(path, key, got, want[key])
    if "time" in want:
        compare(path, "TimeValue", field_time(d), want["time"])
    pa, ca = arrays(d.GetPointData()), arrays(d.GetCellData())
    check_arrays(path, "point", pa, want.get("point_arrays", {}))
    check_arrays(path, "cell", ca, want.get("cell_arrays", {}))
    for c in want.get("cell_centres", []):
        # the centre of cell (i, j, k), i fastest: origin + (index + 1/2) * spacing
        cell = d.GetCell(c["index"])
        bounds = cell.GetBounds()
        centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
        for a in range(3):
            if abs(centre[a] - c["value"][a]) > 1e-12 * max(1.0, abs(c["value"][a])):
                fail(path, f"cell {c['index']} centre {centre}, expected {c['value']}")
                break
    check_values(path, {"point": pa, "cell": ca}, want.get("values", []))


def check_pvd(path, want):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        fail(path, f"not well-formed XML: {e}")
        return
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        fail(path, "not a VTKFile of type Collection")
        return
    sets = root.findall("./Collection/DataSet")
    times = [float(s.get("timestep")) for s in sets]
    files = [s.get("file") for s in sets]
    print(f"{path}: Collection of {len(sets)} datasets, times {times}")
    base = os.path.dirname(path)
    for f in files:
        target = os.path.join(base, f)
        if not os.path.isfile(target):
            fail(path, f"references missing file {f}")
        elif f.endswith(".vtp"):
            check_vtp(target, None)
        elif f.endswith(".vti"):
            check_vti(target, None)
        else:
            fail(path, f"references {f} of unknown type")
    if want is not None:
        if "times" in want:
            compare(path, "times", times, want["times"])
        if "files" in want:
            compare(path, "files", files, want["files"])


def check_dump(path, want):
    with open(path) as fh:
        lines = fh.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    try:
        assert lines[0] == "ITEM: TIMESTEP", "first line must be ITEM: TIMESTEP"
        step = int(lines[1])
        assert lines[2] == "ITEM: NUMBER OF ATOMS", "line 3 must be ITEM: NUMBER OF ATOMS"
        n = int(lines[3])
        assert lines[4].startswith("ITEM: BOX BOUNDS"), "line 5 must be ITEM: BOX BOUNDS"
        box = [list(map(float, lines[5 + a].split())) for a in range(3)]
        assert all(len(b) == 2 and b[0] <= b[1] for b in box), "box bounds need lo <= hi"
        assert lines[8].startswith("ITEM: ATOMS "), "line 9 must be ITEM: ATOMS ..."
        columns = lines[8].split()[2:]
        rows = [r.split() for r in lines[9:]]
        assert len(rows) == n, f"{len(rows)} atom rows, header says {n}"
        for i, r in enumerate(rows):
            assert len(r) == len(columns), f"row {i} has {len(r)} values for {len(columns)} columns"
        table = [[float(x) for x in r] for r in rows]
    except (AssertionError, IndexError, ValueError) as e:
        fail(path, f"not a valid LAMMPS dump: {e}")
        return
    print(f"{path}: LAMMPS dump, timestep {step}, {n} atoms, columns {columns}")
    if want is None:
        return
    for key, got in (("timestep", step), ("atoms", n), ("columns", columns), ("box", box)):
        if key in want:
            compare(path, key, got, want[key])
    for v in want.get("values", []):
        if v["column"] not in columns:
            fail(path, f"no column {v['column']}")
            continue
        compare(path, f"row {v['row']} {v['column']}",
                table[v["row"]][columns.index(v["column"])], float(v["value"]))


def main(argv):
    expect = {}
    if len(argv) >= 2 and argv[0] == "--expect":
        with open(argv[1]) as fh:
            expect = json.load(fh)
        argv = argv[2:]
    if not argv:
        print(__doc__)
        return 2
    files = []
    for path in argv:
        if os.path.isdir(path):
            found = sorted(glob.glob(os.path.join(path, "*.pvd")))
            found += sorted(glob.glob(os.path.join(path, "dump", "*.txt")))
            if not found:
                fail(path, "no .pvd or dump/*.txt files in this folder")
            files += found
        else:
            files.append(path)
    argv = files
    for path in argv:
        want = expect.get(path)
        if not os.path.isfile(path):
            fail(path, "missing")
        elif path.endswith(".vtp"):
            check_vtp(path, want)
        elif path.endswith(".vti"):
            check_vti(path, want)
        elif path.endswith(".pvd"):
            check_pvd(path, want)
        elif path.endswith(".txt"):
            check_dump(path, want)
        else:
            fail(path, "unknown file type")
    for path in expect:
        if path not in argv:
            fail(path, "has expectations but was not given")
    for e in errors:
        print("ERROR", e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
