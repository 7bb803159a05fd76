#!/usr/bin/python3
"""The Poiseuille channel by the streamwise velocity u_x, walls grey.

  fvpRender --script render.py            (Allrun does this; headless through Xvfb)
  fvpRender --script render.py -t all     every frame (an animation); any fvpRender option
  pvbatch render.py                       with ParaView's Python, under X

Frames: render/<case>_<colouring>_<frame>.png. Options: fvpRender --help.
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
from fvpRenderLib import render_tutorial  # noqa: E402

render_tutorial(here, "*-*/VTK/*.pvd", ["-c", "velocity:x", "-t", "latest"])
