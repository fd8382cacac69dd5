"""Shared helpers for debrisflow's Catalyst pipelines.

The adaptor (adaptors/catalyst) publishes three channels, each found with
TrivialProducer(registrationName=...): "particles" (vtkPolyData with every particle
field), "bed" (vtkImageData over the bed plane) and "diagnostics" (a one-row vtkTable).
Settings arrive as environment variables set by the adaptor:

  DEBRISFLOW_INSITU_DIR             the folder for images and extracts
  DEBRISFLOW_IMAGE_SIZE             "WIDTHxHEIGHT"
  DEBRISFLOW_PARTICLE_EXTRACT_EVERY particle extracts every this many calls
  DEBRISFLOW_DIMENSION              2 or 3 (2-D cases lie in the x-z plane, y = 0)
  DEBRISFLOW_DP                     the particle spacing (m)

Particle states: 0 boundary, 1 debris (fluid), 2 static sediment, 3 mobile sediment.
"""
import os

from paraview.simple import (ColorBy, GetColorTransferFunction, GetScalarBar, Show, Text,
                             Threshold)

STATES = [(0, "boundary"), (1, "debris"), (2, "static sediment"), (3, "mobile sediment")]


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
    """Writes <insitu>/<stem>_<step>.png. PNG compression level 1 instead of ParaView's
    default 5: a third less time per image (the in-situ cost is mostly images), files
    somewhat larger."""
    from paraview.simple import SaveScreenshot
    SaveScreenshot(image_path(stem, info), view, ImageResolution=size, CompressionLevel="1")


def time_label(view):
    """A text source in the view's upper left corner; call update_time each call."""
    text = Text(registrationName="time_%d" % id(view))
    display = Show(text, view)
    display.WindowLocation = "Upper Left Corner"
    display.FontSize = 14
    display.Color = [0.1, 0.1, 0.1]
    return text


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


def flowing(particles):
    """Debris and mobile sediment (states 1 and 3)."""
    moving = Threshold(registrationName="flowing_%d" % id(particles), Input=particles)
    moving.Scalars = ["POINTS", "state"]
    moving.LowerThreshold = 1
    moving.UpperThreshold = 3
    return moving


def white_background(view, size):
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]


def color_legend(display, view, array, title, cmap="Viridis (matplotlib)", vrange=None):
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(cmap, True)
    if vrange is not None:
        lut.RescaleTransferFunction(vrange[0], vrange[1])
        lut.AutomaticRescaleRangeMode = "Never"
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0.1, 0.1, 0.1]
    bar.LabelColor = [0.1, 0.1, 0.1]
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal"
    bar.Position = [0.62, 0.05]
    bar.ScalarBarLength = 0.33
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%-#.2g"
    bar.RangeLabelFormat = "%-#.2g"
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
