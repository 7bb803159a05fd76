"""fvpRender's ParaView scene: the frames of fvpRenderLib drawn by a ParaView pipeline
(paraview.simple), for pvbatch.

fvpRenderLib chooses it (--backend auto) when paraview.simple is importable, i.e. under pvbatch
with ParaView's Python modules on the path (bin/fvpPvbatch sets that up). The pipeline is what
one would build in the GUI: the .pvd (or .vtu) opened by ParaView's reader at the frame's time,
one Threshold on `type` per particle type, shifted in z so that solids lie over the fluid over
the walls, each drawn as Point Gaussian discs (a plain circle of the particle spacing or of the
particle's `diameter`) in flat colours; `type` through a categorical colour map, `bodyId` through
another for -c body, a field through Cool to Warm over the range fvpRenderLib surveyed; the
camera parallel and fixed on the tank, the time in a Text source, the legend or colour bar in
the right-hand column. The colours are fvpRenderLib's, so both back ends give the same picture
(and tests/render/checkFrames.py checks either).
"""
import os

from paraview import simple as pv

# The one place both back ends share: palettes, type codes, the Scene interface.
import fvpRenderLib as lib

pv._DisableFirstRenderCameraReset()


def _flat(colours):
    return [c for rgb in colours for c in rgb]


class PvScene:
    """fvpRenderLib.Scene's interface (render(frame, path)) on a ParaView render view."""

    def __init__(self, args, bounds, spacing, colouring, value_range, present):
        self.args, self.bounds, self.spacing, self.present = args, bounds, spacing, present
        self.colouring, self.value_range = colouring, value_range
        w, h = args.size
        self.view = pv.CreateView("RenderView")
        self.view.ViewSize = [w, h]
        self.view.OrientationAxesVisibility = 0
        self.view.UseColorPaletteForBackground = 0
        self.view.Background = list(lib.BACKGROUND)
        self.view.UseFXAA = 0
        self.view.UseToneMapping = 0
        self.view.CameraParallelProjection = 1
        self.reader = None
        self.layers = []  # (type name, Threshold or None, Transform, representation)
        self.type_lut = self._type_lut()
        self.body_lut = None
        self.field_lut = self._field_lut() if colouring.is_scalar else None
        font = max(12, h // 30)
        self.text = pv.Text(Text="")
        self.text_rep = pv.Show(self.text, self.view)
        self.text_rep.WindowLocation = "Any Location"
        # fvpRenderLib's position: 10 px from the left, its baseline a font below the top.
        self.text_rep.Position = [10.0 / w, 1.0 - (10.0 + font) / h]
        self.text_rep.FontSize = font
        self.text_rep.Color = [0.0, 0.0, 0.0]
        self.text_rep.FontFamily = "Arial"
        self._camera()

    # -- colour maps ---------------------------------------------------------------------

    def _type_lut(self):
        """`type` as categories, fvpRenderLib's type colours; with -c body the solid entry is
        the first body's colour (the legend's "solid (by body)")."""
        lut = pv.GetColorTransferFunction("type")
        lut.InterpretValuesAsCategories = 1
        lut.AnnotationsInitialized = 1
        annotations, colours = [], []
        for code, name in enumerate(lib.TYPES[:5]):
            if name in self.args.hide or name not in self.present:
                continue
            colour, label = lib.TYPE_COLOURS[name], name
            if name == "solid" and self.colouring.spec == "body":
                colour, label = lib.BODY_COLOURS[0], "solid (by body)"
            annotations += [str(code), label]
            colours.append(colour)
        lut.Annotations = annotations
        lut.IndexedColors = _flat(colours)
        return lut

    def _body_lut(self, ids):
        lut = pv.GetColorTransferFunction("bodyId")
        lut.InterpretValuesAsCategories = 1
        lut.AnnotationsInitialized = 1
        lut.Annotations = [v for b in ids for v in (str(b), f"body {b}")]
        lut.IndexedColors = _flat(lib.BODY_COLOURS[int(b) % len(lib.BODY_COLOURS)] for b in ids)
        return lut

    def _field_lut(self):
        c = self.colouring
        lut = pv.GetColorTransferFunction(c.field)
        lut.ApplyPreset("Cool to Warm", True)
        lut.AutomaticRescaleRangeMode = "Never"
        self._range(lut)
        if c.component in ("x", "y", "z"):
            lut.VectorMode = "Component"
            lut.VectorComponent = "xyz".index(c.component)
        else:
            lut.VectorMode = "Magnitude"
        return lut

    def _range(self, lut):
        """The surveyed range, the same for every frame (ColorBy would take the data's)."""
        lo, hi = self.value_range
        if hi <= lo:
            hi = lo + (abs(lo) * 1e-6 or 1.0)
        lut.RescaleTransferFunction(lo, hi)
        pv.GetOpacityTransferFunction(self.colouring.field).RescaleTransferFunction(lo, hi)

    def _legend(self):
        """The colour bar of the field, or the type map's categories as the legend; any other
        map's bar hidden (ColorBy may show one)."""
        bar = self.args.colour_bar
        lut = self.field_lut if self.colouring.is_scalar else self.type_lut
        for other in (self.type_lut, self.body_lut, self.field_lut):
            if other is not None and (other is not lut or bar <= 0):
                pv.HideScalarBarIfNotNeeded(other, self.view)
                pv.GetScalarBar(other, self.view).Visibility = 0
        if bar <= 0:
            return
        sb = pv.GetScalarBar(lut, self.view)
        sb.Title = self.colouring.title() if self.colouring.is_scalar else ""
        sb.ComponentTitle = ""
        sb.WindowLocation = "Any Location"
        sb.Orientation = "Vertical"
        if self.colouring.is_scalar:
            sb.Position = [1.0 - bar + 0.02, 0.08]
            sb.ScalarBarLength = 0.8
        else:  # a swatch per type from the top, fvpRenderLib's rows
            n = max(1, len(self.type_lut.Annotations) // 2)
            length = min(0.8, n * 2.4 * max(10, self.args.size[1] // 40) / self.args.size[1])
            sb.Position = [1.0 - bar + 0.02, 0.92 - length]
            sb.ScalarBarLength = length
        # The labels right of the bar, off the tank: a field's ticks, the types' names.
        sb.TextPosition = ("Ticks right/top, annotations left/bottom" if self.colouring.is_scalar
                           else "Ticks left/bottom, annotations right/top")
        sb.HorizontalTitle = 1
        sb.ScalarBarThickness = max(8, int(0.3 * bar * self.args.size[0] * 0.5))
        sb.TitleColor = sb.LabelColor = [0.0, 0.0, 0.0]
        sb.TitleBold = sb.LabelBold = sb.TitleItalic = sb.LabelItalic = 0
        sb.TitleShadow = sb.LabelShadow = 0
        size = max(10, self.args.size[1] // 45)
        sb.TitleFontSize = sb.LabelFontSize = size
        sb.RangeLabelFormat = "%-#8.3g"
        sb.LabelFormat = "%-#8.3g"
        sb.AddRangeLabels = 1
        sb.DrawTickMarks = 0
        sb.Visibility = 1

    def _camera(self):
        """fvpRenderLib's camera, moved right so that the tank fills the view left of the
        legend column (ParaView's legend lies over the one view; fvpRenderLib has two)."""
        xmin, xmax, ymin, ymax = self.bounds
        w, h = self.args.size
        bar = self.args.colour_bar
        aspect = (1.0 - bar) * w / h
        band = 0.08
        cx = 0.5 * (xmin + xmax)
        half_h = max(0.5 * (ymax - ymin) / (1.0 - band), 0.5 * (xmax - xmin) / aspect) * 1.02
        cy = ymin + 0.98 * half_h
        camx = cx + bar * half_h * w / h
        self.view.CameraFocalPoint = [camx, cy, 0.0]
        self.view.CameraPosition = [camx, cy, 10.0 * half_h + 1.0]
        self.view.CameraViewUp = [0.0, 1.0, 0.0]
        self.view.CameraParallelScale = half_h

    # -- pipeline ------------------------------------------------------------------------

    def _open(self):
        series = self.args.series
        if series.endswith(".pvd"):
            self.reader = pv.PVDReader(FileName=os.path.abspath(series))
        else:
            self.reader = pv.XMLUnstructuredGridReader(FileName=[os.path.abspath(series)])
        self.reader.UpdatePipelineInformation()

    def _layer(self, name, code, frame):
        """The representation of one particle type (code None: every particle)."""
        for layer in self.layers:
            if layer[0] == name:
                return layer[3]
        source = self.reader
        threshold = None
        if code is not None:
            threshold = pv.Threshold(Input=self.reader)
            threshold.Scalars = ["POINTS", "type"]
            threshold.LowerThreshold = code
            threshold.UpperThreshold = code
            threshold.ThresholdMethod = "Between"
            source = threshold
        layers = {"wall": 0, "dummy": 0, "plate": 1, "fluid": 2, "solid": 3}
        b = self.bounds
        shift = pv.Transform(Input=source)
        shift.Transform = "Transform"
        shift.Transform.Translate = [0.0, 0.0, layers[name] * 1e-3 * (b[1] - b[0] + b[3] - b[2])]
        rep = pv.Show(shift, self.view)
        rep.SetRepresentationType("Point Gaussian")
        rep.ShaderPreset = "Plain circle"
        rep.Emissive = 0
        rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
        rep.Opacity = self.args.fluid_opacity if name == "fluid" else 1.0
        if frame.diameter is not None and not self.args.spacing:
            rep.ScaleByArray = 1
            rep.SetScaleArray = ["POINTS", "diameter"]
            rep.UseScaleFunction = 0
            rep.GaussianRadius = 0.5 * self.args.disc_scale
        else:
            rep.ScaleByArray = 0
            rep.GaussianRadius = 0.5 * self.spacing * self.args.disc_scale
        self._colour(rep, name, frame)
        self.layers.append((name, threshold, shift, rep))
        return rep

    def _colour(self, rep, name, frame):
        c = self.colouring
        if name in c.coloured_types():
            pv.ColorBy(rep, ("POINTS", c.field) if c.component in ("", "magnitude") else
                       ("POINTS", c.field, c.component.upper()))
            rep.LookupTable = self.field_lut
        elif c.spec == "body" and name == "solid" and "bodyId" in frame.arrays:
            pv.ColorBy(rep, ("POINTS", "bodyId"))
            rep.LookupTable = self.body_lut
        elif "type" in frame.arrays:
            pv.ColorBy(rep, ("POINTS", "type"))
            rep.LookupTable = self.type_lut
        else:  # a series without `type`: one flat colour
            pv.ColorBy(rep, None)
            rep.AmbientColor = rep.DiffuseColor = list(lib.TYPE_COLOURS[name])
        rep.MapScalars = 1

    def render(self, frame, path):
        if self.reader is None:
            self._open()
        if self.colouring.spec == "body" and "bodyId" in frame.arrays:
            solid = frame.type == lib.TYPES.index("solid")
            ids = sorted({int(b) for b in frame.arrays["bodyId"][solid]})
            self.body_lut = self._body_lut(ids)
        shown = set()
        for code, name in enumerate(lib.TYPES):
            if name == "inactive" or name in self.args.hide or not (frame.type == code).any():
                continue
            rep = self._layer(name, code if "type" in frame.arrays else None, frame)
            if name == "solid" and self.body_lut is not None:
                rep.LookupTable = self.body_lut
            rep.Visibility = 1
            shown.add(name)
        for name, _, _, rep in self.layers:
            if name not in shown:
                rep.Visibility = 0
        if self.field_lut is not None:
            self._range(self.field_lut)
        self._legend()
        label = f"t = {frame.time:.{self.args.time_digits}f} s"
        self.text.Text = f"{self.args.title}   {label}" if self.args.title else label
        self.view.ViewTime = frame.time
        self._camera()
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        # ParaView picks the format by the extension; fvpRender writes PNG whatever the name.
        png = path if path.lower().endswith(".png") else path + ".fvpRender.png"
        pv.SaveScreenshot(png, self.view, ImageResolution=list(self.args.size),
                          TransparentBackground=0)
        if png != path:
            os.replace(png, path)

    def close(self):
        """Drop the view and the pipeline (a render.py renders several series in one run)."""
        for _, threshold, shift, _ in reversed(self.layers):
            pv.Delete(shift)
            if threshold is not None:
                pv.Delete(threshold)
        self.layers = []
        for proxy in (self.text, self.reader):
            if proxy is not None:
                pv.Delete(proxy)
        pv.Delete(self.view)
        self.reader = self.view = None
