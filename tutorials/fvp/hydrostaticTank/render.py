#!/usr/bin/python3
"""The water at rest by pressure (hydrostatic: p = rho g (H - y)), walls grey.

  fvpRender --script render.py            (Allrun does this; headless through Xvfb)
  fvpRender --script render.py -t all     every frame (an animation); any fvpRender option
  fvpPvbatch render.py                    drawn by ParaView (pvbatch, paraview.simple),
                                          headless; needs etc/install-paraview-python
  pvbatch render.py                       the same under X (e.g. xvfb-run -a pvbatch ...)

Frames: render/<case>_<colouring>_<frame>.png. Options: fvpRender --help.
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
from fvpRenderLib import render_tutorial  # noqa: E402

render_tutorial(here, "VTK/*.pvd", ["-c", "pressure", "-t", "latest"])
