"""Shared helpers for debrisflow's Catalyst pipelines.

The adaptor (adaptors/catalyst) publishes three channels, each found with
TrivialProducer(registrationName=...): "particles" (vtkPolyData with every particle
field), "bed" (vtkImageData over the bed plane) and "diagnostics" (a one-row vtkTable).
Settings arrive as environment variables set by the adaptor (the case's insitu section):

  DEBRISFLOW_INSITU_DIR             the folder for images and extracts
  DEBRISFLOW_IMAGE_SIZE             "WIDTHxHEIGHT"
  DEBRISFLOW_PARTICLE_EXTRACT_EVERY particle extracts every this many calls
  DEBRISFLOW_DIMENSION              2 or 3 (2-D cases lie in the x-z plane, y = 0)
  DEBRISFLOW_DP                     the particle spacing (m)
  DEBRISFLOW_WINDOW                 "BEHIND,AHEAD": the side views' window around the front (m)
  DEBRISFLOW_VERTICAL_EXAGGERATION  heights drawn this many times their scale in side views
  DEBRISFLOW_EROSION_RANGE          "LOW,HIGH": the erosion-depth colour range (m)
  DEBRISFLOW_LAMBDA_RANGE           "LOW,HIGH": the pore-pressure-ratio colour range (-)

Pipelines that render (create a view or save a screenshot) are called every
insitu.render_every-th call only; the others at every call (the adaptor decides).

Particle states: 0 boundary, 1 debris (fluid), 2 static sediment, 3 mobile sediment.
Coordinates are the case's: on the flume, x runs down the bed and z is normal to it.
"""
import math
import os

from paraview.simple import (ColorBy, GetColorTransferFunction, GetScalarBar, Show, Text,
                             Threshold)

STATES = [(0, "wall"), (1, "debris"), (2, "static bed"), (3, "moving bed")]
STATE_COLOURS = [0.62, 0.62, 0.62,   # boundary
                 0.80, 0.33, 0.10,   # debris
                 0.45, 0.32, 0.18,   # static sediment
                 0.98, 0.80, 0.15]   # mobile sediment
INK = [0.1, 0.1, 0.1]
MARK = [0.85, 0.0, 0.0]  # the window's frame in the overview strip


def output_dir():
    path = os.environ.get("DEBRISFLOW_INSITU_DIR", ".")
    os.makedirs(path, exist_ok=True)
    return path


def image_size():
    w, h = os.environ.get("DEBRISFLOW_IMAGE_SIZE", "1280x480").lower().split("x")
    return [int(w), int(h)]


def particle_extract_every():
    return int(os.environ.get("DEBRISFLOW_PARTICLE_EXTRACT_EVERY", "10"))


def dimension():
    return int(os.environ.get("DEBRISFLOW_DIMENSION", "3"))


def spacing():
    return float(os.environ.get("DEBRISFLOW_DP", "0.01"))


def _pair(name, default):
    text = os.environ.get(name, "")
    if not text:
        return list(default)
    a, b = text.split(",")
    return [float(a), float(b)]


def window():
    """(metres behind the front, metres ahead of it)"""
    return _pair("DEBRISFLOW_WINDOW", (20.0, 5.0))


def vertical_exaggeration():
    return float(os.environ.get("DEBRISFLOW_VERTICAL_EXAGGERATION", "1"))


def erosion_range():
    return _pair("DEBRISFLOW_EROSION_RANGE", (-0.2, 0.2))


def lambda_range():
    return _pair("DEBRISFLOW_LAMBDA_RANGE", (0.0, 1.0))


def local(proxy, time=None):
    """The data object a producer or filter holds now (no copy: Catalyst runs in the
    simulation's process)."""
    if time is None:
        proxy.UpdatePipeline()
    else:
        proxy.UpdatePipeline(time)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def diagnostics_row(diagnostics, time):
    """The diagnostics channel's one row as a dict of floats."""
    table = local(diagnostics, time)
    return {table.GetColumnName(c): float(table.GetColumn(c).GetValue(0))
            for c in range(table.GetNumberOfColumns())}


def points_and_state(particles, time):
    """(x, z, state) of every particle as numpy arrays (2-D cases arrive as (x, 0, z))."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    data = local(particles, time)
    if data is None or data.GetNumberOfPoints() == 0:
        return None
    xyz = vtk_to_numpy(data.GetPoints().GetData())
    state = vtk_to_numpy(data.GetPointData().GetArray("state"))
    return xyz[:, 0], xyz[:, 2], state


def front_of(row, pts):
    """The front: the solver's front_x, or the furthest flowing particle before it has one."""
    front = row.get("front_x", float("nan"))
    if math.isfinite(front):
        return front
    if pts is not None:
        x, _, state = pts
        moving = (state == 1) | (state == 3)
        if moving.any():
            return float(x[moving].max())
    return float("nan")


def volume_unit():
    return "m^3/m" if dimension() == 2 else "m^3"


def title(info, row, front):
    """The line every image carries: time, front, entrained volume."""
    where = "front x = %.1f m" % front if math.isfinite(front) else "no front yet"
    return "t = %.2f s   %s   entrained %.3g %s" % (info.time, where, row.get("entrained_volume", 0.0),
                                                   volume_unit())


def section(particles):
    """What a side view shows: in 3-D the particles from the channel's centre plane
    back (the near half clipped away, so side walls do not hide the flow); in 2-D all."""
    if dimension() == 2:
        return particles
    from paraview.simple import Clip
    b = bounds_of(particles)
    clip = Clip(registrationName="section_%d" % id(particles), Input=particles)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = [0.0, 0.5 * (b[2] + b[3]), 0.0]
    clip.ClipType.Normal = [0.0, 1.0, 0.0]
    clip.Invert = 0
    return clip


def point_size(display, view):
    """Particles drawn about one spacing wide at the view's current scale."""
    pixels_per_metre = view.ViewSize[1] / (2.0 * view.CameraParallelScale)
    display.PointSize = max(2.0, min(12.0, round(spacing() * pixels_per_metre)))


def image_path(stem, info):
    """<insitu>/<stem>_<step>.png"""
    return os.path.join(output_dir(), "%s_%06d.png" % (stem, info.timestep))


def save_image(view, stem, info, size):
    """Writes <insitu>/<stem>_<step>.png through SaveScreenshot (a view or a layout), PNG
    compression level 1. The shipped pipelines use write_png, which is faster."""
    from paraview.simple import SaveScreenshot
    SaveScreenshot(image_path(stem, info), view, ImageResolution=size, CompressionLevel="1")


def grab(view):
    """Renders a view at its ViewSize and returns the picture (vtkImageData, RGB)."""
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    view.StillRender()
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ReadFrontBufferOff()
    w2i.ShouldRerenderOff()
    w2i.SetInputBufferTypeToRGB()
    w2i.Update()
    image = w2i.GetOutput()
    copy = image.NewInstance()
    copy.DeepCopy(image)
    return copy


def write_png(pictures, path):
    """Writes pictures (vtkImageData, top to bottom, one width) as one PNG at compression
    level 1. Rendering each view at its own size and reading it back costs a fifth of a
    SaveScreenshot of a layout here (the latter renders every view again at the layout's
    size and composites them)."""
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkIOImage import vtkPNGWriter
    if len(pictures) == 1:
        image = pictures[0]
    else:
        stack = vtkImageAppend()
        stack.SetAppendAxis(1)
        for p in reversed(pictures):  # image rows run bottom to top
            stack.AddInputData(p)
        stack.Update()
        image = stack.GetOutput()
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(1)
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def text_label(view, location="Upper Left Corner", size=14):
    """A text source in a corner of the view; set its .Text each call."""
    text = Text(registrationName="label_%d_%s" % (id(view), location.replace(" ", "_")))
    display = Show(text, view)
    display.WindowLocation = location
    display.FontSize = size
    display.Color = INK
    display.BackgroundColor = [1.0, 1.0, 1.0, 0.75]  # readable over the particles
    return text


def time_label(view):
    return text_label(view)


def begin(info):
    """Call first in catalyst_execute: puts ParaView's time keeper at this call's time,
    so writers and filters ask the channels for the time they hold."""
    from paraview.simple import GetTimeKeeper
    GetTimeKeeper().Time = info.time


def update_time(text, info, view=None):
    """The label's text, and the view's time (its producers have only this time)."""
    text.Text = "t = %.2f s   (step %d)" % (info.time, info.timestep)
    if view is not None:
        view.ViewTime = info.time


def states(particles, low, high, name):
    """Particles whose state lies in [low, high]."""
    f = Threshold(registrationName="%s_%d" % (name, id(particles)), Input=particles)
    f.Scalars = ["POINTS", "state"]
    f.LowerThreshold = low
    f.UpperThreshold = high
    return f


def flowing(particles):
    """Debris and mobile sediment (states 1 and 3)."""
    return states(particles, 1, 3, "flowing")


def white_background(view, size):
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]


def style_bar(bar, title, position=(0.64, 0.04), length=0.33):
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = INK
    bar.LabelColor = INK
    bar.TitleFontSize = 14
    bar.LabelFontSize = 12
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal"
    bar.Position = list(position)
    bar.ScalarBarLength = length
    bar.ScalarBarThickness = 12
    bar.DrawBackground = 1
    bar.BackgroundColor = [1.0, 1.0, 1.0, 0.75]
    bar.BackgroundPadding = 3


def color_legend(display, view, array, title, cmap="Viridis (matplotlib)", vrange=None, position=(0.64, 0.80),
                 below=None):
    """Colours `display` by a point array with a fixed range (when given) and a legend;
    values below the range drawn in `below` (an RGB colour; default: the lowest colour;
    say which in the title: ParaView's legend has no swatch for it)."""
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(cmap, True)
    if vrange is not None:
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RescaleTransferFunction(vrange[0], vrange[1])
    if below is not None:
        lut.UseBelowRangeColor = 1
        lut.BelowRangeColor = below
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    style_bar(bar, title, position, 0.30)
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%-#.2g"
    bar.RangeLabelFormat = "%-#.2g"
    return lut


def state_legend(display, view, position=(0.52, 0.80)):
    """Colours `display` by state with a categorical legend."""
    ColorBy(display, ("POINTS", "state"))
    lut = GetColorTransferFunction("state")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [str(v) for pair in STATES for v in pair]
    lut.IndexedColors = STATE_COLOURS
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    style_bar(bar, "phase", position, 0.42)
    bar.LabelFontSize = 11
    return lut


def frame(view, bounds, looking, margin=0.08):
    """Parallel camera framing `bounds` (xmin, xmax, ymin, ymax, zmin, zmax), looking
    along -y ("side": the x-z plane) or -z ("top": the x-y plane)."""
    xmin, xmax, ymin, ymax, zmin, zmax = bounds
    cx, cy, cz = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax), 0.5 * (zmin + zmax)
    w, h = view.ViewSize
    aspect = w / float(h)
    if looking == "side":
        extent_x, extent_up = xmax - xmin, zmax - zmin
        view.CameraPosition = [cx, cy - 10.0 * max(extent_x, 1e-6), cz]
        view.CameraViewUp = [0.0, 0.0, 1.0]
    else:
        extent_x, extent_up = xmax - xmin, ymax - ymin
        view.CameraPosition = [cx, cy, cz + 10.0 * max(extent_x, 1e-6)]
        view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraFocalPoint = [cx, cy, cz]
    view.CameraParallelProjection = 1
    half_height = max(0.5 * extent_up, 0.5 * extent_x / aspect) * (1.0 + 2.0 * margin)
    view.CameraParallelScale = max(half_height, 1e-6)


def bounds_of(proxy, time=None):
    if time is None:
        proxy.UpdatePipeline()
    else:
        proxy.UpdatePipeline(time)
    return proxy.GetDataInformation().GetBounds()


def valid(bounds):
    return bounds[0] <= bounds[1]


def boxes(source, name):
    """Each particle as a box one spacing wide (drawn with the view's scale, so a side
    view's exaggerated heights stretch the boxes, not blur them sideways)."""
    from paraview.simple import Glyph
    g = Glyph(registrationName="boxes_%s" % name, Input=source, GlyphType="Box")
    g.OrientationArray = ["POINTS", "No orientation array"]
    g.ScaleArray = ["POINTS", "No scale array"]
    g.ScaleFactor = spacing()
    g.GlyphMode = "All Points"
    return g


def flat(display):
    """Colours drawn as the legend shows them (no shading)."""
    display.SetRepresentationType("Surface")
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.Specular = 0.0
    display.Interpolation = "Flat"


_strip_cache = {}


class SideView:
    """A side view that follows the flow: a window from window()[0] m behind the front to
    window()[1] m ahead, heights exaggerated vertical_exaggeration() times, above it a
    strip with the whole flume at true scale and the window marked in red, and a title
    line (time, front, entrained volume). `colour(display, view, exaggerate)` colours the
    window's particles and makes the legend; it may add displays of its own (exaggerate
    sets a display's heights). One image per call: <insitu>/<stem>_<step>.png."""

    STRIP = 0.22  # the overview strip's share of the image height

    def __init__(self, particles, diagnostics, stem, colour, shown=None):
        from paraview.simple import Box, CreateView
        self.particles, self.diagnostics, self.stem = particles, diagnostics, stem
        self.size = image_size()
        w, h = self.size
        self.strip_h = max(40, int(round(self.STRIP * h)))
        self.main_h = h - self.strip_h
        self.exaggeration = vertical_exaggeration()
        self.behind, self.ahead = window()

        self.view = CreateView("RenderView")
        white_background(self.view, [w, self.main_h])
        source = boxes(section(shown if shown is not None else particles), stem)
        self.display = Show(source, self.view)
        flat(self.display)
        self.exaggerate(self.display)
        colour(self.display, self.view, self.exaggerate)
        self.title = text_label(self.view, "Upper Left Corner", 15)

        self.strip = CreateView("RenderView")
        white_background(self.strip, [w, self.strip_h])
        whole = Show(particles, self.strip)
        whole.SetRepresentationType("Points")
        whole.PointSize = 2.0
        state_colours(whole)
        self.box = Box(registrationName="window_%s" % stem)
        marked = Show(self.box, self.strip)
        marked.SetRepresentationType("Outline")
        marked.ColorArrayName = ["POINTS", ""]
        marked.AmbientColor = MARK
        marked.DiffuseColor = MARK
        marked.LineWidth = 2.0
        note = text_label(self.strip, "Upper Left Corner", 11)
        note.Text = "whole flume, true scale; red: the window below"
        scale = text_label(self.strip, "Upper Right Corner", 11)
        scale.Text = "window: %g m behind to %g m ahead of the front, heights x %g" % (
            self.behind, self.ahead, self.exaggeration)
        self.flume = None


    def exaggerate(self, display):
        display.Scale = [1.0, 1.0, self.exaggeration]

    def _frame_strip(self, time):
        b = bounds_of(self.particles, time)
        self.flume = b
        # room above the flume for the strip's two notes
        top = b[5] + 0.6 * (b[5] - b[4])
        frame(self.strip, [b[0], b[1], b[2], b[3], b[4], top], "side", margin=0.03)

    def render(self, info):
        row = diagnostics_row(self.diagnostics, info.time)
        pts = points_and_state(self.particles, info.time)
        if self.flume is None:
            self._frame_strip(info.time)
        front = front_of(row, pts)
        x0, x1 = self.window_of(front)
        z0, z1 = self.heights(pts, x0, x1)
        w = self.size[0]
        width = x1 - x0
        visible = width * self.main_h / float(w)            # drawn (exaggerated) height shown
        real = visible / self.exaggeration                   # true height shown (m)
        centre = z0 + 0.25 * real                            # the bed a quarter up from the bottom
        if z1 > centre + 0.30 * real:                        # a deep flow: lift, keep the bed in
            centre = min(z1 - 0.30 * real, z0 + 0.45 * real)
        cx = 0.5 * (x0 + x1)
        v = self.view
        v.CameraParallelProjection = 1
        v.CameraFocalPoint = [cx, 0.0, centre * self.exaggeration]
        v.CameraPosition = [cx, -1000.0, centre * self.exaggeration]
        v.CameraViewUp = [0.0, 0.0, 1.0]
        v.CameraParallelScale = 0.5 * visible
        self.title.Text = title(info, row, front)
        b = self.flume
        self.box.XLength = width
        self.box.YLength = 0.0
        self.box.ZLength = real
        self.box.Center = [cx, 0.5 * (b[2] + b[3]), centre]
        for view in (self.view, self.strip):
            view.ViewTime = info.time
        write_png([self.strip_picture(info, x0, x1), grab(self.view)], image_path(self.stem, info))
        return front, (x0, x1)

    def strip_picture(self, info, x0, x1):
        """The overview strip: the same for every side view of one call (one window, one
        size), so rendered once a call and shared."""
        key = (info.timestep, round(x0, 6), round(x1, 6), tuple(self.size))
        if _strip_cache.get("key") != key:
            _strip_cache["key"] = key
            _strip_cache["picture"] = grab(self.strip)
        return _strip_cache["picture"]

    def window_of(self, front):
        b = self.flume
        if not math.isfinite(front):
            front = b[0] + self.behind
        return front - self.behind, front + self.ahead

    @staticmethod
    def heights(pts, x0, x1):
        """The lowest and highest debris or sediment in [x0, x1] (m); the walls' top when
        there is none."""
        if pts is None:
            return 0.0, 1.0
        x, z, state = pts
        inside = (x >= x0) & (x <= x1)
        material = inside & (state != 0)
        if material.any():
            return float(z[material].min()), float(z[material].max())
        walls = inside & (state == 0)
        if walls.any():
            top = float(z[walls].max())
            return top, top
        return float(z.min()), float(z.max())


def state_colours(display):
    """Colours a display by state with the phase colours and no legend."""
    ColorBy(display, ("POINTS", "state"))
    lut = GetColorTransferFunction("state")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [str(v) for pair in STATES for v in pair]
    lut.IndexedColors = STATE_COLOURS
    return lut
