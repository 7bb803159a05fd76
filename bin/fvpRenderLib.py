"""Render OpenFVP particle series (.pvd + .vtu) to PNG frames: the shared module of fvpRender.

2-D particle views in the manner of the paper's snapshot figures: every particle a disc of the
particle spacing, a fixed camera on the tank (the first frame's extent), a colour bar and the
time. The scene here uses only VTK's own Python API (vtkmodules) and runs under Debian's
/usr/bin/python3 with python3-vtk9; under ParaView's pvbatch (with ParaView's own modules, the
private copy of python3-paraview that etc/install-paraview-python unpacks, as bookworm cannot
install it next to libvtk9-dev; fvpParaViewPython.py) the same frames are drawn by a
paraview.simple pipeline instead (fvpPvRender.py; --backend chooses).

    from fvpRenderLib import main
    main(["case/VTK/case.pvd", "--colour", "type", "--times", "latest", "-o", "frame.png"])

Colourings (--colour):
  type        a fixed colour per particle type (fluid blue, solid orange, walls greys)
  body        solids by bodyId (a distinct colour per body), the rest as for type
  <field>     a scalar point array, e.g. pressure; a vector array by its magnitude (velocity),
              or one component: velocity:x, velocity:y
"""
import argparse
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

# In pvbatch, ParaView's own vtkmodules must come before Debian's (fvpParaViewPython.py).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fvpParaViewPython  # noqa: E402

fvpParaViewPython.use_in_paraview()

import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkActor2D, vtkColorTransferFunction,
                                         vtkCoordinate, vtkPointGaussianMapper,
                                         vtkPolyDataMapper2D, vtkRenderer, vtkRenderWindow,
                                         vtkTextActor, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL implementations)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text rendering)

# Codes of the Int32 field `type` (libfvp/particles/ParticleType.hpp; part of the file format).
TYPES = ["fluid", "solid", "wall", "dummy", "plate", "inactive"]
TYPE_COLOURS = {
    "fluid": (0.29, 0.56, 0.85),
    "solid": (0.91, 0.44, 0.16),
    "wall": (0.45, 0.45, 0.45),
    "dummy": (0.70, 0.70, 0.70),
    "plate": (0.13, 0.13, 0.13),
}
# Distinct body colours (Okabe-Ito without blue, which is the water's), cycled over bodyId.
BODY_COLOURS = [(0.90, 0.62, 0.00), (0.00, 0.62, 0.45), (0.80, 0.47, 0.65), (0.84, 0.37, 0.00),
                (0.94, 0.89, 0.26), (0.55, 0.34, 0.16), (0.60, 0.20, 0.60), (0.20, 0.60, 0.20)]
BACKGROUND = (1.0, 1.0, 1.0)
UNITS = {"pressure": "Pa", "velocity": "m/s", "force": "N", "numberDensity": ""}
# A disc of radius 1 in the splat's own coordinates; outside it the fragment is dropped.
DISC_SHADER = ("//VTK::Color::Impl\n"
               "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
               "if (dist2 > 1.0) { discard; }\n")


class RenderError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Input


def read_pvd(path):
    """[(time, vtu path)] of a .pvd collection, in time order."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise RenderError(f"{path}: cannot read the .pvd collection ({e}); "
                          "give the VTK/<case>.pvd a solver's vtkWrite or fvpToVTK wrote")
    frames = []
    for d in root.iter("DataSet"):
        f = d.get("file")
        frames.append((float(d.get("timestep", "0")), os.path.join(os.path.dirname(path), f)))
    if not frames:
        raise RenderError(f"{path}: no DataSet entries; has the solver written any VTU yet?")
    return sorted(frames, key=lambda x: x[0])


def read_series(path):
    """Frames of a .pvd, or of one .vtu (its time taken from TimeValue, else 0)."""
    if path.endswith(".pvd"):
        return read_pvd(path)
    if path.endswith(".vtu"):
        grid = read_vtu(path)
        tv = grid.GetFieldData().GetArray("TimeValue")
        return [(float(tv.GetTuple1(0)) if tv is not None else 0.0, path)]
    raise RenderError(f"{path}: expected a .pvd series or a .vtu file")


def read_vtu(path):
    if not os.path.isfile(path):
        raise RenderError(f"{path}: no such VTU file (listed in the .pvd but missing)")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() == 0:
        raise RenderError(f"{path}: no particles could be read")
    return grid


class Frame:
    """One VTU's particles as numpy arrays."""

    def __init__(self, path, time):
        grid = read_vtu(path)
        self.path, self.time = path, time
        self.points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
        pd = grid.GetPointData()
        self.arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k))
                       for k in range(pd.GetNumberOfArrays())}
        if "type" in self.arrays:
            self.type = self.arrays["type"].astype(int)
        elif "bodyId" in self.arrays:  # demFlow: one particle per rigid body
            self.type = np.full(len(self.points), TYPES.index("solid"))
        else:  # a series written without the type field: everything is drawn as fluid
            self.type = np.zeros(len(self.points), dtype=int)
        # demFlow's particles are whole discs of their own diameter.
        self.diameter = self.arrays.get("diameter")

    def field(self, name):
        if name not in self.arrays:
            raise RenderError(f"{self.path}: no point array '{name}'; arrays: "
                              f"{', '.join(sorted(self.arrays))} (add it to the vtkWrite "
                              "fields of system/controlDict.yaml)")
        return self.arrays[name]


def select_times(frames, spec):
    """Frames chosen by --times: all, latest, or a comma-separated list of times (the nearest
    frame each; the word latest may be one of them)."""
    if spec == "all":
        return list(enumerate(frames))
    if spec == "latest":
        return [(len(frames) - 1, frames[-1])]
    chosen = []
    for word in spec.split(","):
        if word == "latest":
            t = frames[-1][0]
        else:
            try:
                t = float(word)
            except ValueError:
                raise RenderError(f"--times '{spec}': '{word}' is not a time; give all, latest "
                                  "or a list such as 0,0.1,0.35,latest")
        k = min(range(len(frames)), key=lambda i: abs(frames[i][0] - t))
        if (k, frames[k]) not in chosen:
            chosen.append((k, frames[k]))
    return chosen


def estimate_spacing(points):
    """The particle spacing: the median distance to the nearest neighbour over a sample."""
    if len(points) < 2:
        raise RenderError("cannot estimate the particle spacing from fewer than two particles; "
                          "give --spacing")
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    poly = vtkPolyData()
    poly.SetPoints(pts)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(poly)
    locator.BuildLocator()
    ids = vtkIdList()
    step = max(1, len(points) // 2000)
    dist = []
    for i in range(0, len(points), step):
        locator.FindClosestNPoints(2, points[i], ids)
        j = ids.GetId(1) if ids.GetId(0) == i else ids.GetId(0)
        d = float(np.linalg.norm(points[j] - points[i]))
        if d > 0:
            dist.append(d)
    if not dist:
        raise RenderError("every particle sits on another one: give --spacing")
    return float(np.median(dist))


# ---------------------------------------------------------------------------------------------
# Colourings


class Colouring:
    """What colours the particles: 'type', 'body' or a scalar field (vector: magnitude)."""

    def __init__(self, spec, scalar_types):
        self.spec = spec
        self.field, _, self.component = spec.partition(":")
        self.scalar_types = scalar_types
        if self.component not in ("", "x", "y", "z", "magnitude"):
            raise RenderError(f"--colour '{spec}': component must be x, y, z or magnitude")

    @property
    def is_scalar(self):
        return self.spec not in ("type", "body")

    def scalar(self, frame):
        a = frame.field(self.field).astype(float)
        if a.ndim == 1:
            if self.component not in ("", "magnitude"):
                raise RenderError(f"--colour '{self.spec}': '{self.field}' is a scalar")
            return a
        if self.component in ("", "magnitude"):
            return np.linalg.norm(a, axis=1)
        return a[:, "xyz".index(self.component)]

    def title(self):
        name = self.field if self.component in ("", "magnitude") else self.spec
        if self.is_scalar and self.component == "" and self.field == "velocity":
            name = "|velocity|"
        unit = UNITS.get(self.field, "")
        return f"{name} [{unit}]" if unit else name

    def coloured_types(self):
        return self.scalar_types if self.is_scalar else []


def cool_to_warm(lo, hi):
    """ParaView's default diverging map (Moreland 2009)."""
    ctf = vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    if hi <= lo:
        hi = lo + (abs(lo) * 1e-6 or 1.0)
    ctf.AddRGBPoint(lo, 0.231, 0.299, 0.754)
    ctf.AddRGBPoint(hi, 0.706, 0.016, 0.150)
    return ctf


# ---------------------------------------------------------------------------------------------
# Scene


def disc_actor(points, radius, colour=None, values=None, table=None, opacity=1.0, z=0.0):
    """Discs at the points of the given radius (world units; a number or one per point), of
    one colour or of mapped values."""
    pts = vtkPoints()
    xyz = np.zeros((len(points), 3))
    xyz[:, :points.shape[1]] = points[:, :3]
    xyz[:, 2] = z  # layers one above the other: solids over fluid over walls
    pts.SetData(numpy_to_vtk(xyz, deep=True))
    poly = vtkPolyData()
    poly.SetPoints(pts)
    verts = vtkCellArray()
    for i in range(len(points)):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    poly.SetVerts(verts)
    mapper = vtkPointGaussianMapper()
    mapper.SetInputData(poly)
    if np.ndim(radius):
        radii = numpy_to_vtk(np.ascontiguousarray(radius, dtype=float), deep=True)
        radii.SetName("radius")
        poly.GetPointData().AddArray(radii)
        mapper.SetScaleArray("radius")
        mapper.SetScaleFactor(1.0)
    else:
        mapper.SetScaleFactor(radius)
    mapper.SetSplatShaderCode(DISC_SHADER)
    mapper.EmissiveOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    if values is not None:
        arr = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        arr.SetName("colour")
        poly.GetPointData().SetScalars(arr)
        mapper.SetLookupTable(table)
        mapper.SetScalarModeToUsePointData()
        mapper.ScalarVisibilityOn()
        mapper.UseLookupTableScalarRangeOn()
    else:
        mapper.ScalarVisibilityOff()
        actor.GetProperty().SetColor(*colour)
    prop = actor.GetProperty()
    prop.SetOpacity(opacity)
    prop.SetAmbient(1.0)  # flat colours: the image shows the palette exactly
    prop.SetDiffuse(0.0)
    prop.SetSpecular(0.0)
    return actor


def swatch(x0, y0, x1, y1, colour):
    """A filled rectangle in the normalised coordinates of its renderer's viewport."""
    pts = vtkPoints()
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        pts.InsertNextPoint(x, y, 0.0)
    quad = vtkCellArray()
    quad.InsertNextCell(4)
    for i in range(4):
        quad.InsertCellPoint(i)
    poly = vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(quad)
    coords = vtkCoordinate()
    coords.SetCoordinateSystemToNormalizedViewport()
    mapper = vtkPolyDataMapper2D()
    mapper.SetInputData(poly)
    mapper.SetTransformCoordinate(coords)
    actor = vtkActor2D()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    return actor


class Scene:
    """The render window: the particle view with the time text and, beside it, the colour bar
    or the type legend; the camera stays fixed for every frame."""

    def __init__(self, args, bounds, spacing, colouring, value_range, present):
        self.args, self.bounds, self.spacing, self.present = args, bounds, spacing, present
        self.colouring, self.value_range = colouring, value_range
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*args.size)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(0)
        bar = args.colour_bar
        self.view = vtkRenderer()
        self.view.SetViewport(0.0, 0.0, 1.0 - bar, 1.0)
        self.view.SetBackground(*BACKGROUND)
        self.window.AddRenderer(self.view)
        self.table = self._table()
        if bar > 0:
            self.legend = vtkRenderer()
            self.legend.SetViewport(1.0 - bar, 0.0, 1.0, 1.0)
            self.legend.SetBackground(*BACKGROUND)
            self.window.AddRenderer(self.legend)
            self._legend()
        self.text = vtkTextActor()
        self.text.GetTextProperty().SetFontSize(max(12, args.size[1] // 30))
        self.text.GetTextProperty().SetColor(0, 0, 0)
        self.text.SetPosition(10, args.size[1] - 10 - max(12, args.size[1] // 30))
        self.view.AddActor2D(self.text)
        self._camera()

    def _table(self):
        if self.colouring.is_scalar:
            return cool_to_warm(*self.value_range)
        return None  # type and body: a legend of the types instead of a bar

    def _legend(self):
        """Type colouring: a swatch and the name of each type drawn; the bodies are told apart
        by colour, not named."""
        if self.colouring.is_scalar:
            self.legend.AddActor2D(self._colour_bar())
            return
        names = [t for t in TYPES[:5] if t not in self.args.hide and t in self.present]
        font = max(10, self.args.size[1] // 40)
        row = 1.8 * font / self.args.size[1]
        for k, name in enumerate(names):
            y = 0.9 - k * row
            colour = TYPE_COLOURS[name]
            if name == "fluid":  # the translucent water as it shows on the background
                a = self.args.fluid_opacity
                colour = tuple(a * c + (1.0 - a) * b for c, b in zip(colour, BACKGROUND))
            if name == "solid" and self.colouring.spec == "body":
                colour, name = BODY_COLOURS[0], "solid (by body)"
            self.legend.AddActor2D(swatch(0.05, y, 0.15, y + 0.7 * row, colour))
            text = vtkTextActor()
            text.SetInput(name)
            text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
            text.SetPosition(0.22, y)
            tp = text.GetTextProperty()
            tp.SetFontSize(font)
            tp.SetColor(0, 0, 0)
            self.legend.AddActor2D(text)

    def _colour_bar(self):
        bar = vtkScalarBarActor()
        bar.SetLookupTable(self.table)
        bar.SetTitle(self.colouring.title())
        bar.SetNumberOfLabels(5)
        bar.SetLabelFormat("%-#8.3g")
        bar.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        bar.SetTextPositionToSucceedScalarBar()
        bar.SetPosition(0.05, 0.08)
        bar.SetWidth(0.9)
        bar.SetHeight(0.8)
        bar.SetBarRatio(0.3)
        bar.SetUnconstrainedFontSize(True)
        for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            p.SetColor(0, 0, 0)
            p.ShadowOff()
            p.ItalicOff()
            p.BoldOff()
            p.SetFontSize(max(10, self.args.size[1] // 45))
        return bar

    def _camera(self):
        xmin, xmax, ymin, ymax = self.bounds
        w, h = self.args.size
        aspect = (1.0 - self.args.colour_bar) * w / h
        # The top band of the image is kept for the time text.
        band = 0.08
        cx = 0.5 * (xmin + xmax)
        half_h = max(0.5 * (ymax - ymin) / (1.0 - band), 0.5 * (xmax - xmin) / aspect) * 1.02
        cy = ymin + 0.98 * half_h
        cam = self.view.GetActiveCamera()
        cam.ParallelProjectionOn()
        cam.SetFocalPoint(cx, cy, 0.0)
        cam.SetPosition(cx, cy, 10.0 * half_h + 1.0)
        cam.SetViewUp(0, 1, 0)
        cam.SetParallelScale(half_h)
        cam.SetClippingRange(1e-3 * half_h, 100.0 * half_h + 10.0)

    def actors(self, frame):
        c, args = self.colouring, self.args
        if frame.diameter is not None and not args.spacing:
            radii = 0.5 * frame.diameter.astype(float) * args.disc_scale
        else:
            radii = np.full(len(frame.points), 0.5 * self.spacing * args.disc_scale)
        layers = {"wall": 0, "dummy": 0, "plate": 1, "fluid": 2, "solid": 3}
        dz = 1e-3 * (self.bounds[1] - self.bounds[0] + self.bounds[3] - self.bounds[2])
        out = []
        for code, name in enumerate(TYPES):
            mask = frame.type == code
            if name == "inactive" or name in args.hide or not mask.any():
                continue
            opacity = args.fluid_opacity if name == "fluid" else 1.0
            z = layers[name] * dz
            if name in c.coloured_types():
                out.append(disc_actor(frame.points[mask], radii[mask],
                                      values=c.scalar(frame)[mask], table=self.table,
                                      opacity=opacity, z=z))
            elif c.spec == "body" and name == "solid" and "bodyId" in frame.arrays:
                ids = frame.arrays["bodyId"][mask].astype(int)
                for b in np.unique(ids):
                    colour = BODY_COLOURS[int(b) % len(BODY_COLOURS)]
                    out.append(disc_actor(frame.points[mask][ids == b], radii[mask][ids == b],
                                          colour=colour, z=z))
            else:
                out.append(disc_actor(frame.points[mask], radii[mask],
                                      colour=TYPE_COLOURS[name], opacity=opacity, z=z))
        return out

    def render(self, frame, path):
        actors = self.actors(frame)
        for a in actors:
            self.view.AddActor(a)
        label = f"t = {frame.time:.{self.args.time_digits}f} s"
        self.text.SetInput(f"{self.args.title}   {label}" if self.args.title else label)
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        for a in actors:
            self.view.RemoveActor(a)


# ---------------------------------------------------------------------------------------------
# Command line


def parse(argv):
    p = argparse.ArgumentParser(
        prog="fvpRender",
        description="Render an OpenFVP particle series (.pvd or .vtu) to PNG frames: discs "
                    "of the particle spacing, a fixed camera on the tank, a colour bar and "
                    "the time.")
    p.add_argument("series", help="VTK/<case>.pvd (or one .vtu)")
    p.add_argument("-c", "--colour", default="type",
                   help="type, body, or a point array: pressure, velocity (magnitude), "
                        "velocity:x ... (default: type)")
    p.add_argument("-t", "--times", default="latest",
                   help="all, latest, or a list of times such as 0,0.1,0.35,latest (the nearest "
                        "frame each; default: latest)")
    p.add_argument("-o", "--output", default="render/{case}_{colour}_{index:04d}.png",
                   help="output pattern; {case}, {colour}, {index} (frame in the series) and "
                        "{time} are replaced (default: render/{case}_{colour}_{index:04d}.png)")
    p.add_argument("--size", type=int, nargs=2, default=[1200, 800], metavar=("W", "H"),
                   help="image size in pixels (default: 1200 800)")
    p.add_argument("--spacing", type=float,
                   help="particle spacing dl (m), the disc diameter (default: estimated as the "
                        "median nearest-neighbour distance)")
    p.add_argument("--disc-scale", type=float, default=1.0,
                   help="disc diameter / spacing (default: 1)")
    p.add_argument("--bounds", type=float, nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                   help="the view (default: the extent of the first frame of the series)")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="colour range of a scalar (default: over the frames rendered)")
    p.add_argument("--scalar-types", default="fluid,solid",
                   help="particle types coloured by a scalar; the others keep their type "
                        "colour (default: fluid,solid)")
    p.add_argument("--hide", default="",
                   help="particle types not drawn, e.g. dummy (comma-separated)")
    p.add_argument("--fluid-opacity", type=float, default=1.0,
                   help="opacity of the fluid discs, 0..1 (default: 1)")
    p.add_argument("--title", default="", help="text before the time")
    p.add_argument("--time-digits", type=int, default=3, help="decimals of the time")
    p.add_argument("--colour-bar", type=float, default=0.16,
                   help="width of the colour bar column, a fraction of the image (0: none)")
    p.add_argument("--backend", choices=("auto", "vtk", "paraview"), default="auto",
                   help="who draws: vtk (this module's VTK scene), paraview (a paraview.simple "
                        "pipeline, bin/fvpPvRender.py; needs pvbatch, e.g. fvpRender --pvbatch) "
                        "or auto: paraview when paraview.simple is importable, else vtk")
    args = p.parse_args(argv)
    for opt in ("scalar_types", "hide"):
        words = [w for w in getattr(args, opt).split(",") if w]
        bad = [w for w in words if w not in TYPES]
        if bad:
            p.error(f"--{opt.replace('_', '-')}: unknown particle type(s) {', '.join(bad)}; "
                    f"types: {', '.join(TYPES)}")
        setattr(args, opt, words)
    if not 0.0 <= args.fluid_opacity <= 1.0:
        p.error("--fluid-opacity must lie in [0, 1]")
    if not 0.0 <= args.colour_bar < 0.9:
        p.error("--colour-bar must lie in [0, 0.9)")
    if args.size[0] < 16 or args.size[1] < 16:
        p.error("--size: at least 16 x 16 pixels")
    return args


def view_bounds(frame, spacing):
    lo = frame.points[:, :2].min(axis=0) - spacing
    hi = frame.points[:, :2].max(axis=0) + spacing
    return [lo[0], hi[0], lo[1], hi[1]]


def survey(chosen, colouring):
    """The particle types present in the frames and the range of the colouring's scalar over
    them (None unless it is a scalar), read one frame at a time: a long series is never held
    in memory at once."""
    present, lo, hi = set(), math.inf, -math.inf
    codes = [TYPES.index(t) for t in colouring.scalar_types]
    for _, (t, path) in chosen:
        frame = Frame(path, t)
        present |= {TYPES[k] for k in np.unique(frame.type) if 0 <= k < len(TYPES)}
        if colouring.is_scalar:
            v = colouring.scalar(frame)[np.isin(frame.type, codes)]
            v = v[np.isfinite(v)]
            if len(v):
                lo, hi = min(lo, float(v.min())), max(hi, float(v.max()))
    if not colouring.is_scalar:
        return present, None
    return present, (lo, hi) if lo <= hi else (0.0, 1.0)


def paraview_available():
    """Is this a ParaView interpreter (pvbatch) with paraview.simple importable? Its vtkmodules
    are then ParaView's, those this module imported too."""
    import importlib.util
    if fvpParaViewPython.paraview_library() is None:
        return False
    try:
        return importlib.util.find_spec("paraview.simple") is not None
    except ImportError:  # no package paraview at all
        return False


def make_scene(args):
    """The Scene class of args.backend: this module's, or fvpPvRender's ParaView one."""
    backend = args.backend
    if backend == "auto":
        backend = "paraview" if paraview_available() else "vtk"
    if backend == "vtk":
        return Scene
    if not paraview_available():
        raise RenderError("--backend paraview: paraview.simple cannot be imported; run under "
                          "pvbatch with ParaView's Python modules (fvpRender --pvbatch, or "
                          "bin/fvpPvbatch; etc/install-paraview-python installs them)")
    from fvpPvRender import PvScene
    return PvScene


def render(args):
    """Render the frames of args (parsed by parse); returns the PNG paths written."""
    frames = read_series(args.series)
    chosen = select_times(frames, args.times)
    case = os.path.splitext(os.path.basename(args.series))[0]
    if args.series.endswith(".vtu"):
        case = case.rsplit("_", 1)[0]
    colouring = Colouring(args.colour, args.scalar_types)
    first = Frame(frames[0][1], frames[0][0])
    if args.spacing:
        spacing = args.spacing
    elif first.diameter is not None:
        spacing = float(np.median(first.diameter))
    else:
        spacing = estimate_spacing(first.points)
    bounds = args.bounds or view_bounds(first, spacing)
    present, value_range = survey(chosen, colouring)
    if args.range:
        value_range = tuple(args.range)
    scene = make_scene(args)(args, bounds, spacing, colouring, value_range, present)
    written = []
    for k, (t, vtu) in chosen:
        frame = Frame(vtu, t)
        path = args.output.format(case=case, colour=args.colour.replace(":", "_"), index=k,
                                  time=f"{frame.time:g}")
        scene.render(frame, path)
        written.append(path)
        print(f"fvpRender: {path} (t = {frame.time:g} s, {len(frame.points)} particles)")
    if hasattr(scene, "close"):
        scene.close()
    return written


def render_tutorial(tutorial, patterns, defaults, argv=None):
    """A tutorial's render.py: render every series matching the glob pattern(s), relative to
    the tutorial, with the tutorial's default options; options on the command line come after
    them and so override them (e.g. render.py -t all). Frames go to <tutorial>/render/."""
    argv = sys.argv[1:] if argv is None else argv
    patterns = [patterns] if isinstance(patterns, str) else patterns
    series = sorted(f for p in patterns for f in glob.glob(os.path.join(tutorial, p)))
    if not series:
        # Not an error: a copy of the tutorial may have its vtkWrite removed (the verification
        # tests do), and the tutorial's own test checks that its series is there.
        print(f"render.py: nothing to render: no series {' or '.join(patterns)} in {tutorial} "
              "(./Allrun not run yet, or its vtkWrite switched off)")
        return
    out = os.path.join(tutorial, "render", "{case}_{colour}_{index:04d}.png")
    for s in series:
        main([s, "-o", out] + list(defaults) + list(argv))


def main(argv=None):
    try:
        return render(parse(sys.argv[1:] if argv is None else argv))
    except RenderError as e:
        sys.exit(f"fvpRender: {e}")


if __name__ == "__main__":
    main()
