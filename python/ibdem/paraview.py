"""`python3 -m ibdem paraview-state RUN`: RUN/open_in_paraview.py, a ParaView Python state that
opens the run in one step: the grains as spheres of their radius coloured by speed, the contact
network coloured by |normal force|, the fluid in the plane y = 0 (fluid_y0.pvd, else a y = 0
slice of fluid.pvd) coloured by speed, and the wall-wear surface (analysis/wear.vtp) when it
exists, with the time controls on the outputs.

    paraview --state=RUN/open_in_paraview.py     # or File > Load State..., or
    pvpython RUN/open_in_paraview.py             # builds the pipeline without a window

With `--pvsm` (needs pvpython, Debian's paraview and python3-paraview) it also writes
RUN/open_in_paraview.pvsm, the same state as ParaView's XML (File > Load State...).
The script finds the run folder from its own location, so the folder may be moved.
"""
import os
import shutil
import subprocess
import tempfile

TEMPLATE = r'''# ParaView state of the ibdem run in this folder (written by `python3 -m ibdem paraview-state`).
#   paraview --state=open_in_paraview.py     (or File > Load State...)
#   pvpython open_in_paraview.py             (the pipeline without a window)
import os
from paraview.simple import *  # noqa: F401,F403

RUN = {run!r}
try:
    _here = os.path.dirname(os.path.abspath(__file__))
    if os.path.exists(os.path.join(_here, "case.toml")):
        RUN = _here
except NameError:  # Load State may run the script without __file__
    pass


def _p(name):
    return os.path.join(RUN, name)


view = GetActiveViewOrCreate("RenderView")
IBDEM = {{}}
if os.path.exists(_p("particles.pvd")):
    grains = PVDReader(registrationName="grains", FileName=_p("particles.pvd"))
    spheres = Glyph(registrationName="grain spheres", Input=grains, GlyphType="Sphere")
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = 12
    spheres.GlyphType.PhiResolution = 12
    d = Show(spheres, view)
    ColorBy(d, ("POINTS", "velocity", "Magnitude"))
    d.SetScalarBarVisibility(view, True)
    IBDEM["grains"] = grains
if os.path.exists(_p("contacts.pvd")):
    contacts = PVDReader(registrationName="force network", FileName=_p("contacts.pvd"))
    d = Show(contacts, view)
    ColorBy(d, ("CELLS", "normal_force"))
    d.LineWidth = 2.0
    IBDEM["contacts"] = contacts
if os.path.exists(_p("fluid_y0.pvd")):
    plane = PVDReader(registrationName="fluid y = 0", FileName=_p("fluid_y0.pvd"))
    IBDEM["slice"] = plane
elif os.path.exists(_p("fluid.pvd")):
    box = PVDReader(registrationName="fluid", FileName=_p("fluid.pvd"))
    plane = Slice(registrationName="fluid y = 0", Input=box)
    plane.SliceType = "Plane"
    plane.SliceType.Origin = [0.0, 0.0, 0.0]
    plane.SliceType.Normal = [0.0, 1.0, 0.0]
    IBDEM["slice"] = plane
if "slice" in IBDEM:
    d = Show(IBDEM["slice"], view)
    ColorBy(d, ("CELLS", "velocity", "Magnitude"))
    d.Opacity = 0.6
if os.path.exists(_p("analysis/wear.vtp")):
    wall = XMLPolyDataReader(registrationName="wall wear", FileName=[_p("analysis/wear.vtp")])
    d = Show(wall, view)
    ColorBy(d, ("CELLS", "relative_wear"))
    d.Opacity = 0.35
    IBDEM["wear"] = wall
# the time controls on the outputs; this renders, so not without a display (pvpython on a
# headless machine builds the pipeline only)
if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
view.CameraPosition = [0.05, -0.45, 0.08]
view.CameraFocalPoint = [0.06, 0.0, 0.06]
view.CameraViewUp = [0.0, 0.0, 1.0]
'''


PRIVATE_PVPYTHON = "/opt/ibdem-pvpython/usr/bin/pvpython"
PRIVATE_SITE = "/opt/ibdem-pvpython/usr/lib/python3/dist-packages"


def find_pvpython(pvpython=None):
    """(pvpython, site): the program and, for the private copy that scripts/install-deps.sh
    unpacks into /opt/ibdem-pvpython (Debian's python3-paraview conflicts with python3-vtk9,
    which the VTK reader tests need, so it is unpacked, not installed), the folder of its Python
    modules, which must come first on sys.path (prelude()); site is None for an installed
    pvpython. (None, None) when there is none. IBDEM_PVPYTHON overrides."""
    for cand in (pvpython, os.environ.get("IBDEM_PVPYTHON"), shutil.which("pvpython")):
        if cand and os.path.exists(cand):
            return cand, (PRIVATE_SITE if os.path.realpath(cand).startswith("/opt/ibdem-pvpython")
                          else None)
    if os.path.exists(PRIVATE_PVPYTHON):
        return PRIVATE_PVPYTHON, PRIVATE_SITE
    return None, None


def prelude(site):
    """Python lines that put a private ParaView's modules first on sys.path (see find_pvpython)."""
    if not site:
        return ""
    return (f"import sys\nsys.path[:] = [{site!r}] + [p for p in sys.path if p not in "
            f"({site!r}, '//lib/python3/dist-packages')]\n")


def write(run_dir, pvsm=False, pvpython=None):
    """Write RUN/open_in_paraview.py (and the .pvsm with pvsm=True); returns the paths."""
    run_dir = os.path.abspath(run_dir)
    path = os.path.join(run_dir, "open_in_paraview.py")
    with open(path + ".tmp", "w") as f:
        f.write(TEMPLATE.format(run=run_dir))
    os.replace(path + ".tmp", path)
    out = [path]
    if pvsm:
        exe, site = find_pvpython(pvpython)
        if not exe:
            raise FileNotFoundError("pvpython not found (apt-get install paraview python3-paraview)")
        target = os.path.join(run_dir, "open_in_paraview.pvsm")
        code = prelude(site) + (f"exec(open({path!r}).read(), {{'__file__': {path!r}}})\n"
                f"from paraview.simple import SaveState\nSaveState({target!r})\n")
        with tempfile.TemporaryDirectory() as tmp:
            script = os.path.join(tmp, "save_state.py")
            with open(script, "w") as f:
                f.write(code)
            subprocess.run([exe, script], check=True, capture_output=True, text=True, timeout=300)
        out.append(target)
    return out
