"""The ParaView state of a run in pvpython (ctest Python.ParaViewState): the synthetic run of
fixture.py gets its state (python3 -m ibdem paraview-state --pvsm); pvpython runs the Python
state and must find the grains (6 points at the last time, as the reader), the contacts (the source "force network", 7
line cells), the y = 0 plane (its cells as the reader's image) and the sphere glyphs; then it
loads the written .pvsm with LoadState and must find the same sources. Exit 77 (ctest
SKIP_RETURN_CODE) without pvpython (apt-get install paraview python3-paraview, or the private
copy of scripts/install-deps.sh: ibdem.paraview.find_pvpython).

    /usr/bin/python3 -m ibdem.tests.paraview_test
"""
import os
import shutil
import subprocess
import sys
import tempfile

os.environ.setdefault("IBDEM_PROGRESS", "0")

from ibdem import paraview, reader  # noqa: E402
from ibdem.tests import fixture  # noqa: E402

SKIP = 77

CHECK = r'''
import sys
mode, path = sys.argv[1], sys.argv[2]
from paraview.simple import GetSources, LoadState
if mode == "py":
    exec(open(path).read(), {"__file__": path, "__name__": "__state__"})
else:
    LoadState(path)
for (name, _), src in sorted(GetSources().items()):
    ts = list(getattr(src, "TimestepValues", []) or [])
    src.UpdatePipeline(max(ts) if ts else 0.0)
    di = src.GetDataInformation()
    print(f"SOURCE|{name}|{di.GetNumberOfPoints()}|{di.GetNumberOfCells()}")
'''


def main():
    pv, site = paraview.find_pvpython()
    if not pv:
        print("SKIP: no pvpython (apt-get install paraview python3-paraview)")
        return SKIP
    tmp = tempfile.mkdtemp(prefix="ibdem_pv_")
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    try:
        run_dir = fixture.make_run(os.path.join(tmp, "run"))
        py, pvsm = paraview.write(run_dir, pvsm=True)
        run = reader.Run(run_dir)
        img = reader.read_vti(reader.read_pvd(os.path.join(run_dir, "fluid_y0.pvd"))[-1][1])
        want = {"grains": (run.particle_frames()[-1].n, None), "force network": (None, 7),
                "fluid y = 0": (None, img.cells[0] * img.cells[1] * img.cells[2]),
                "grain spheres": (None, None)}
        script = os.path.join(tmp, "check.py")
        with open(script, "w") as f:
            f.write(paraview.prelude(site) + CHECK)
        failures = []
        for mode, path in (("py", py), ("pvsm", pvsm)):
            p = subprocess.run([pv, script, mode, path], capture_output=True, text=True,
                               timeout=300, env=env)
            got = {}
            for ln in p.stdout.splitlines():
                if ln.startswith("SOURCE|"):
                    _, name, npts, ncells = ln.split("|")
                    got[name] = (int(npts), int(ncells))
            for name, (npts, ncells) in want.items():
                g = got.get(name)
                ok = g is not None and (npts is None or g[0] == npts) and (ncells is None or g[1] == ncells)
                print(f"{mode}: {name}: {g} (want points {npts}, cells {ncells}): {'ok' if ok else 'FAIL'}")
                if not ok:
                    failures.append(f"{mode} {name}")
            if p.returncode != 0:
                print(p.stdout[-2000:], p.stderr[-2000:])
                failures.append(f"{mode} exit {p.returncode}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("FAIL: " + ", ".join(failures) if failures else "ParaView state: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
