#!/usr/bin/python3
"""Frames of the cylinder collapse (Zhang et al. 2009, Fig. 6): each cylinder its own colour,
drawn as a disc of its diameter.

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

# demFlow writes no walls: the view is the tank's lower part (26 cm wide), where the layers go.
render_tutorial(here, "layers*/VTK/*.pvd",
                ["-c", "body", "-t", "0,0.1,0.2,0.3,0.5", "--size", "1400", "700",
                 "--bounds", "-0.005", "0.265", "-0.005", "0.125"])
