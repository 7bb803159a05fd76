#!/usr/bin/python3
"""Frames of the dam break with cylinder layers at the times of the paper's Figs. 10, 11 and 14
(Zhang et al. 2009): the water translucent blue, each cylinder its own colour.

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

render_tutorial(here, "layers*-*/VTK/*.pvd",
                ["-c", "body", "--fluid-opacity", "0.45", "--hide", "dummy",
                 "-t", "0,0.1,0.2,0.35,0.5"])
