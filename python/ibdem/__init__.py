"""ibdem's Python package: read a run folder into numpy arrays, run cases and sweeps, the
analyses of docs/analysis.md, the engineering outputs, the HTML run report and the ParaView
state (docs/python.md).

    import ibdem
    run = ibdem.Run("runs/case_II")
    s = run.series()                      # dict column -> numpy array
    frames = run.particle_frames()        # list of ParticleFrame (x, v, id, radius, ...)

Needs Debian's python3 with numpy (and matplotlib for the figures); no network, no build.
"""
from ibdem.reader import (ContactFrame, ImageData, ParticleFrame, Run, Skip,  # noqa: F401
                          read_csv_table, read_pvd, read_vti, read_vtk_xml, track)
from ibdem.pipe import PipeGeometry  # noqa: F401

__all__ = ["Run", "ParticleFrame", "ContactFrame", "ImageData", "Skip", "PipeGeometry",
           "read_csv_table", "read_pvd", "read_vti", "read_vtk_xml", "track"]
