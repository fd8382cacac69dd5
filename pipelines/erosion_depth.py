# script-version: 2.0
# renders: images
"""Erosion of the bed, colour range fixed by insitu.ranges.erosion_depth (m: initial bed
surface minus the static bed now; negative where material deposits; with
phase_change.criterion: rate, the eroded surface's depth, surface_erosion_depth, which is
not rounded to whole particle layers):
  - erosion_profile_<step>.png: the centre-line erosion depth along the whole bed, the
    axis fixed to that range, the area between zero and the curve coloured by depth
    (2-D and 3-D);
  - erosion_depth_<step>.png (3-D only): a plan view of the bed grid, the flume cut into
    rows stacked top to bottom so that each stays readable (a 2-D bed is one cell
    wide: the profile says all there is).
Every insitu.render_every calls; the title carries time, front and entrained volume."""
import math

import numpy as np

from paraview import catalyst
from paraview.simple import TrivialProducer

import debrisflow_draw as draw
import debrisflow_insitu as df

bed = TrivialProducer(registrationName="bed")
diagnostics = TrivialProducer(registrationName="diagnostics")
palette = draw.Palette(draw.COOL_TO_WARM)
chart = None
plan = None

options = catalyst.Options()


def bed_grid(data):
    """(nx, ny, x of each column, erosion depth as ny x nx) of the bed channel."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    nx, ny = data.GetDimensions()[0], data.GetDimensions()[1]
    x = data.GetOrigin()[0] + data.GetSpacing()[0] * np.arange(nx)
    array = data.GetPointData().GetArray("surface_erosion_depth")  # the rate criterion's
    if array is None:
        array = data.GetPointData().GetArray("erosion_depth")
    if array is None:  # a case without a bed: nothing to draw
        return nx, ny, x, None
    depth = vtk_to_numpy(array).reshape(ny, nx)
    return nx, ny, x, depth


class ProfileChart:
    """Erosion depth against x along the bed's centre line, on fixed axes."""

    LEFT, RIGHT, TOP, BOTTOM = 78, 18, 36, 50  # margins (px)

    def __init__(self, x):
        w, h = df.image_size()
        self.low, self.high = df.erosion_range()
        self.x0, self.x1 = float(x[0]), max(float(x[-1]), float(x[0]) + 1e-6)
        self.c0, self.c1 = self.LEFT, w - self.RIGHT
        self.r0, self.r1 = self.TOP, h - self.BOTTOM
        self.axes = draw.Canvas(w, h)
        self._draw_axes()

    def col(self, x):
        return self.c0 + (np.asarray(x) - self.x0) / (self.x1 - self.x0) * (self.c1 - 1 - self.c0)

    def row(self, v):
        return self.r1 - 1 - (np.asarray(v) - self.low) / (self.high - self.low) * (self.r1 - 1 - self.r0)

    def _draw_axes(self):
        a = self.axes
        ticks = draw.nice_ticks(self.low, self.high)
        for v, label in zip(ticks, draw.labels(ticks)):
            r = int(round(float(self.row(v))))
            a.fill(self.c0, self.c1, r, r + 1, draw.LIGHT)
            a.fill(self.c0 - 4, self.c0, r, r + 1, draw.INK)
            a.text(label, self.c0 - 6, r - 6, 11, "right", background=False)
        ticks = draw.nice_ticks(self.x0, self.x1, 12)
        for x, label in zip(ticks, draw.labels(ticks)):
            c = int(round(float(self.col(x))))
            a.fill(c, c + 1, self.r1, self.r1 + 4, draw.INK)
            a.text(label, c, self.r1 + 6, 11, "centre", background=False)
        a.frame(self.c0 - 1, self.c1 + 1, self.r0 - 1, self.r1 + 1, draw.INK, 1)
        a.text("x along the bed (m)", 0.5 * (self.c0 + self.c1), a.height - 20, 13, "centre", background=False)
        label = np.rot90(draw.text_coverage("erosion depth (m)", 13))  # reads bottom to top
        r = int(0.5 * (self.r0 + self.r1) - label.shape[0] / 2)
        level = (label.astype(np.int32) * draw.INK_LEVELS + 127) // 255
        region = a.pix[r:r + label.shape[0], 6:6 + label.shape[1]]
        region[level > 0] = level[level > 0]

    def draw(self, x, depth, title):
        canvas = self.axes.copy()
        cols = np.arange(self.c0, self.c1)
        xs = self.x0 + (cols - self.c0) / float(self.c1 - 1 - self.c0) * (self.x1 - self.x0)
        v = np.interp(xs, x, depth)
        rows = np.clip(np.round(self.row(v)), self.r0, self.r1 - 1).astype(np.int64)
        zero = int(np.clip(round(float(self.row(0.0))), self.r0, self.r1 - 1))
        canvas.spans(cols, np.full(cols.shape, zero), rows, draw.Palette.index(v, self.low, self.high, below=False))
        canvas.fill(self.c0, self.c1, zero, zero + 1, draw.INK)
        nxt = np.r_[rows[1:], rows[-1]]                      # the curve, joined column to column
        canvas.spans(cols, rows, nxt, draw.CURVE)
        canvas.spans(cols, rows + 1, nxt + 1, draw.CURVE)
        canvas.text("centre-line erosion depth   " + title, self.c0, 10, 14, background=False)
        return canvas


class PlanView:
    """The bed grid from above, coloured by erosion depth, cut along x into rows placed
    one under the other (top row first)."""

    def __init__(self, data):
        w, h = df.image_size()
        nx, ny, x, _ = bed_grid(data)
        cell = data.GetSpacing()[0]
        length, width = nx * cell, max(ny * cell, 1e-9)
        rows, scale = 1, 0.0
        for n in range(1, 9):  # the largest scale at which the rows fit
            s = min(0.96 * w * n / length, 0.72 * h / (n * width * 1.35))
            if s > scale:
                scale, rows = s, n
        per = int(math.ceil(nx / float(rows)))
        px_w = max(1, int(per * cell * scale))
        px_h = max(1, int(width * scale))
        gap = max(2, int(0.35 * px_h))
        top = 34
        dest, src = [], []
        for r in range(rows):
            i0, i1 = r * per, min(nx, (r + 1) * per)
            if i0 >= nx:
                break
            cw = int((i1 - i0) * cell * scale)
            cc, rr = np.meshgrid(np.arange(cw), np.arange(px_h))
            i = np.minimum(i0 + (cc / scale / cell).astype(np.int64), nx - 1)
            j = np.minimum(((px_h - 1 - rr) / scale / cell).astype(np.int64), ny - 1)  # y up
            dest.append(((top + r * (px_h + gap) + rr) * w + (int(0.02 * w) + cc)).ravel())
            src.append((j * nx + i).ravel())
        self.dest, self.src = np.concatenate(dest), np.concatenate(src)
        self.back = draw.Canvas(w, h)
        low, high = df.erosion_range()
        draw.colour_bar(self.back, 0.60 * w, h - 36, 0.30 * w, "erosion depth (m)", low, high)
        self.back.text("plan view, flow left to right; %d rows of %.0f m, top row first" % (rows, per * cell),
                       w - 6, 10, 11, "right")
        self.px_w = px_w

    def draw(self, depth, title):
        canvas = self.back.copy()
        low, high = df.erosion_range()
        canvas.pix.reshape(-1)[self.dest] = draw.Palette.index(depth.reshape(-1)[self.src], low, high, below=False)
        canvas.text(title, 6, 4, 15)
        return canvas


def catalyst_execute(info):
    global chart, plan
    df.begin(info)
    data = df.local(bed, info.time)
    nx, ny, x, depth = bed_grid(data)
    if depth is None:
        return
    row = df.diagnostics_row(diagnostics, info.time)
    title = df.title(info, row, df.front_of(row, None))
    if chart is None:
        chart = ProfileChart(x)
        if df.dimension() == 3 and ny > 1:
            plan = PlanView(data)
    chart.draw(x, depth[ny // 2], title).write_png(df.image_path("erosion_profile", info), palette)
    if plan is not None:
        plan.draw(depth, title).write_png(df.image_path("erosion_depth", info), palette)
