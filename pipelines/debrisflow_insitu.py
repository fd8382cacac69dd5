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

The shipped maps draw their pictures with numpy (pipelines/debrisflow_draw.py) and
declare "# renders: images": the adaptor calls them every insitu.render_every-th call
and starts no X server for them. Pipelines with ParaView views of their own declare
"# renders: yes" (pipelines/debrisflow_views.py has helpers for those).

Particle states: 0 boundary, 1 debris (fluid), 2 static sediment, 3 mobile sediment.
Coordinates are the case's: on the flume, x runs down the bed and z is normal to it.
"""
import math
import os

import numpy as np

import debrisflow_draw as draw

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
    """The data object a producer holds now (no copy: Catalyst runs in the simulation's
    process)."""
    if time is None:
        proxy.UpdatePipeline()
    else:
        proxy.UpdatePipeline(time)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def begin(info):
    """Call first in catalyst_execute: puts ParaView's time keeper at this call's time,
    so the channels are asked for the time they hold."""
    from paraview.simple import GetTimeKeeper
    GetTimeKeeper().Time = info.time


def diagnostics_row(diagnostics, time):
    """The diagnostics channel's one row as a dict of floats."""
    table = local(diagnostics, time)
    return {table.GetColumnName(c): float(table.GetColumn(c).GetValue(0))
            for c in range(table.GetNumberOfColumns())}


class Particles:
    """The particles channel at one call as numpy arrays, without copies: `xyz` (n x 3),
    `state`, and `array(name)` for any other point array."""

    def __init__(self, data):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        self._data, self._np = data, vtk_to_numpy
        self.xyz = vtk_to_numpy(data.GetPoints().GetData())
        self.state = vtk_to_numpy(data.GetPointData().GetArray("state"))

    # the arrays that only some runs carry, and what brings them (docs/insitu.md)
    ONLY_WITH = {"lambda": "a viscoplastic material", "mu_eff": "a viscoplastic material",
                 "tau_y": "a viscoplastic material", "shear_rate": "a viscoplastic material",
                 "displacement": "a bed (sediment)", "effective_pressure": "an evolving pore pressure",
                 "solid_fraction": "an evolving pore pressure", "coarse": "segregation"}

    def array(self, name):
        a = self._data.GetPointData().GetArray(name)
        if a is None:
            why = " (it comes only with %s)" % Particles.ONLY_WITH[name] if name in Particles.ONLY_WITH else ""
            raise KeyError("the particles channel has no array '%s'%s" % (name, why))
        return self._np(a)


def particles_at(particles, time):
    """Particles(...) of the channel now, or None when it holds none."""
    data = local(particles, time)
    if data is None or data.GetNumberOfPoints() == 0:
        return None
    return Particles(data)


def front_of(row, pts):
    """The front: the solver's front_x, or the furthest flowing particle before it has one."""
    front = row.get("front_x", float("nan"))
    if math.isfinite(front):
        return front
    if pts is not None:
        moving = (pts.state == 1) | (pts.state == 3)
        if moving.any():
            return float(pts.xyz[moving, 0].max())
    return float("nan")


def volume_unit():
    return "m^3/m" if dimension() == 2 else "m^3"


def title(info, row, front):
    """The line every image carries: time, front, entrained volume."""
    where = "front x = %.1f m" % front if math.isfinite(front) else "no front yet"
    return "t = %.2f s   %s   entrained %.3g %s" % (info.time, where, row.get("entrained_volume", 0.0),
                                                   volume_unit())


def image_path(stem, info):
    """<insitu>/<stem>_<step>.png"""
    return os.path.join(output_dir(), "%s_%06d.png" % (stem, info.timestep))


class PhaseColours:
    """Side-view colouring by phase: every particle, walls included, with the phases'
    categorical legend."""
    palette = draw.Palette()

    def colours(self, pts, shown):
        return (draw.PHASE0 + pts.state[shown]).astype(np.uint8)

    def legend(self, canvas, main_h):
        w = canvas.width
        draw.phase_legend(canvas, 0.52 * w, legend_row(main_h), 0.42 * w)


class FieldColours:
    """Side-view colouring by a point array over a fixed range (walls grey, values below
    the range in the below-range colour, with a swatch): the legend's title names the
    field and its unit."""

    def __init__(self, array, legend_title, vrange, cmap=draw.VIRIDIS):
        self.array, self.legend_title, self.vrange = array, legend_title, list(vrange)
        self.palette = draw.Palette(cmap)

    def colours(self, pts, shown):
        c = draw.Palette.index(pts.array(self.array)[shown], self.vrange[0], self.vrange[1])
        c[pts.state[shown] == 0] = draw.WALL
        return c

    def legend(self, canvas, main_h):
        w = canvas.width
        draw.colour_bar(canvas, 0.64 * w, legend_row(main_h), 0.30 * w, self.legend_title, self.vrange[0],
                        self.vrange[1], below_note="below")


def legend_row(main_h):
    """The legend bar's top row in a side view: its lower edge 80 % up the view."""
    return main_h - int(0.80 * main_h) - 12


_strip_cache = {}


class SideView:
    """A side view that follows the flow: a window from window()[0] m behind the front to
    window()[1] m ahead, heights drawn vertical_exaggeration() times their scale, each
    particle a box one spacing wide; above it a strip with the whole flume at true scale
    and the window framed in red; a title line (time, front, entrained volume) and the
    colouring's legend. In 3-D the window shows the channel's centre plane (the particle
    layer nearest it). `colouring`: PhaseColours() or FieldColours(...), or any object
    with a palette, colours(pts, shown) and legend(canvas, main_h). One image per call:
    <insitu>/<stem>_<step>.png."""

    STRIP = 0.22  # the overview strip's share of the image height

    def __init__(self, particles, diagnostics, stem, colouring):
        self.particles, self.diagnostics, self.stem, self.colouring = particles, diagnostics, stem, colouring
        self.size = image_size()
        w, h = self.size
        self.strip_h = max(40, int(round(self.STRIP * h)))
        self.main_h = h - self.strip_h
        self.exaggeration = vertical_exaggeration()
        self.behind, self.ahead = window()
        self.dp = spacing()
        self.flume = None      # (xmin, xmax, zmin, zmax, ycentre) of every particle, at the first call
        self.legend = None     # the main view's legend, drawn once

    def render(self, info):
        """Draws and writes this call's image; returns (front, (x0, x1)), the window."""
        row = diagnostics_row(self.diagnostics, info.time)
        pts = particles_at(self.particles, info.time)
        if pts is None:
            return float("nan"), (0.0, 1.0)
        if self.flume is None:
            x, y, z = pts.xyz[:, 0], pts.xyz[:, 1], pts.xyz[:, 2]
            self.flume = (float(x.min()), float(x.max()), float(z.min()), float(z.max()),
                          0.5 * float(y.min() + y.max()))
        front = front_of(row, pts)
        x0, x1 = self.window_of(front)
        shown = self.section(pts)
        z0, z1 = self.heights(pts, shown, x0, x1)
        w = self.size[0]
        width = x1 - x0
        visible = width * self.main_h / float(w)            # drawn (exaggerated) height shown
        real = visible / self.exaggeration                   # true height shown (m)
        centre = z0 + 0.25 * real                            # the bed a quarter up from the bottom
        if z1 > centre + 0.30 * real:                        # a deep flow: lift, keep the bed in
            centre = min(z1 - 0.30 * real, z0 + 0.45 * real)

        image = draw.Canvas(w, self.size[1])
        image.paste(self.strip_picture(info, pts, x0, x1, centre, real), 0)
        main = self.main_picture(pts, shown, x0, x1, centre)
        main.text(title(info, row, front), 6, 4, 15)
        image.paste(main, self.strip_h)
        image.write_png(image_path(self.stem, info), self.colouring.palette)
        return front, (x0, x1)

    def main_picture(self, pts, shown, x0, x1, centre):
        w, h = self.size[0], self.main_h
        ppm = w / (x1 - x0)                                   # pixels per metre along x
        vpm = ppm * self.exaggeration                        # ... and up
        x, z = pts.xyz[:, 0], pts.xyz[:, 2]
        inside = shown & (x > x0 - self.dp) & (x < x1 + self.dp)
        colours = self.colouring.colours(pts, inside)
        xs, zs = x[inside], z[inside]
        half = 0.5 * self.dp
        c0 = np.floor((xs - half - x0) * ppm)               # ceil at the far edges: boxes that
        c1 = np.ceil((xs + half - x0) * ppm)                # touch leave no hairline between them
        r0 = np.floor(0.5 * h - (zs + half - centre) * vpm)
        r1 = np.ceil(0.5 * h - (zs - half - centre) * vpm)
        canvas = draw.Canvas(w, h)
        walls = pts.state[inside] == 0
        for part in (walls, ~walls):                          # material over walls
            canvas.boxes(c0[part], c1[part], r0[part], r1[part], colours[part])
        if self.legend is None:
            self.legend = draw.Canvas(w, h, fill=draw.TRANSPARENT)
            self.colouring.legend(self.legend, h)
        drawn = self.legend.pix != draw.TRANSPARENT
        canvas.pix[drawn] = self.legend.pix[drawn]
        return canvas

    def strip_picture(self, info, pts, x0, x1, centre, real):
        """The overview strip: the same for every side view of one call (one window, one
        size), so drawn once a call and shared."""
        key = (info.timestep, round(x0, 6), round(x1, 6), tuple(self.size))
        if _strip_cache.get("key") == key:
            return _strip_cache["picture"]
        w, h = self.size[0], self.strip_h
        bx0, bx1, bz0, bz1, _ = self.flume
        top = bz1 + 0.6 * (bz1 - bz0)                         # room above the flume for the notes
        margin = 0.03
        ppm = min(w * (1 - 2 * margin) / max(bx1 - bx0, 1e-9), h * (1 - 2 * margin) / max(top - bz0, 1e-9))
        cx, cz = 0.5 * (bx0 + bx1), 0.5 * (bz0 + top)

        def col(xv):
            return np.floor(0.5 * w + (xv - cx) * ppm)

        def row(zv):
            return np.floor(0.5 * h - (zv - cz) * ppm)

        canvas = draw.Canvas(w, h)
        c, r = col(pts.xyz[:, 0]), row(pts.xyz[:, 2])
        colours = (draw.PHASE0 + pts.state).astype(np.uint8)
        walls = pts.state == 0
        for part in (walls, ~walls):
            canvas.boxes(c[part], c[part] + 2, r[part], r[part] + 2, colours[part])
        canvas.frame(col(x0), col(x1) + 1, row(centre + 0.5 * real), row(centre - 0.5 * real) + 1, draw.RED)
        canvas.text("whole flume, true scale; red: the window below", 4, 3, 11)
        canvas.text("window: %g m behind to %g m ahead of the front, heights x %g"
                    % (self.behind, self.ahead, self.exaggeration), w - 4, 3, 11, "right")
        canvas.fill(0, w, h - 1, h, draw.LIGHT)
        _strip_cache["key"], _strip_cache["picture"] = key, canvas
        return canvas

    def section(self, pts):
        """The particles a side view can show: all in 2-D; in 3-D the layer nearest the
        channel's centre plane (side walls and the flow's near half would hide it)."""
        if dimension() == 2:
            return np.ones(len(pts.state), bool)
        return np.abs(pts.xyz[:, 1] - self.flume[4]) < 0.75 * self.dp

    def window_of(self, front):
        if not math.isfinite(front):
            front = self.flume[0] + self.behind
        return front - self.behind, front + self.ahead

    @staticmethod
    def heights(pts, shown, x0, x1):
        """The lowest and highest debris or sediment shown in [x0, x1] (m); the walls' top
        when there is none."""
        x, z, state = pts.xyz[:, 0], pts.xyz[:, 2], pts.state
        inside = shown & (x >= x0) & (x <= x1)
        material = inside & (state != 0)
        if material.any():
            return float(z[material].min()), float(z[material].max())
        walls = inside & (state == 0)
        if walls.any():
            top = float(z[walls].max())
            return top, top
        return float(z.min()), float(z.max())
