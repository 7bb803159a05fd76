#!/usr/bin/python3
"""Frames of the standing wave over one period: the water by its speed |u|.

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

render_tutorial(here, "h*/VTK/*.pvd",
                ["-c", "velocity", "--hide", "dummy", "-t", "0,0.15,0.3,0.45,0.6"])
