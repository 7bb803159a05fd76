#!/usr/bin/python3
"""Frames of the dam break released by the plate (Zhang et al. 2009, Fig. 5): particles by type.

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

render_tutorial(here, ["VTK/*.pvd", "short/VTK/*.pvd"],
                ["-c", "type", "--hide", "dummy", "-t", "0,0.1,0.2,0.3,0.4,0.5,0.6"])
