# script-version: 2.0
# renders: yes
"""Erosion of the bed, colour range fixed by insitu.ranges.erosion_depth (m: initial bed
surface minus the static bed now; negative where material deposits):
  - erosion_profile_<step>.png: the centre-line erosion depth along the whole bed, the
    axis fixed to that range (2-D and 3-D);
  - erosion_depth_<step>.png (3-D only): a plan view of the bed grid, the flume cut into
    rows stacked top to bottom so that each stays readable (a 2-D bed is one cell
    wide: the profile says all there is).
Every insitu.render_every calls; the title carries time, front and entrained volume."""
import math

from paraview import catalyst
from paraview.simple import (ColorBy, CreateView, ExtractSubset, PlotOverLine, Show, Transform,
                             TrivialProducer)

import debrisflow_insitu as df

bed = TrivialProducer(registrationName="bed")
diagnostics = TrivialProducer(registrationName="diagnostics")
size = df.image_size()
chart = None
plan = None

options = catalyst.Options()


def _chart(b):
    line = PlotOverLine(registrationName="centre_line", Input=bed)
    yc = 0.5 * (b[2] + b[3])
    line.Point1 = [b[0], yc, 0.0]
    line.Point2 = [b[1], yc, 0.0]
    line.Resolution = 1000
    view = CreateView("XYChartView")
    view.ViewSize = size
    view.LeftAxisTitle = "erosion depth (m)"
    view.BottomAxisTitle = "x along the bed (m)"
    view.ShowLegend = 0
    low, high = df.erosion_range()
    view.LeftAxisUseCustomRange = 1
    view.LeftAxisRangeMinimum = low
    view.LeftAxisRangeMaximum = high
    view.BottomAxisUseCustomRange = 1
    view.BottomAxisRangeMinimum = b[0]
    view.BottomAxisRangeMaximum = b[1]
    view.LeftAxisTitleFontSize = 13
    view.BottomAxisTitleFontSize = 13
    view.LeftAxisLabelFontSize = 11
    view.BottomAxisLabelFontSize = 11
    view.ChartTitleFontSize = 14
    series = Show(line, view)
    series.UseIndexForXAxis = 0
    series.XArrayName = "Points_X"
    series.SeriesVisibility = ["erosion_depth"]
    series.SeriesColor = ["erosion_depth", "0.75", "0.2", "0.1"]
    series.SeriesLineThickness = ["erosion_depth", "2"]
    return view


def _rows(b):
    """How many rows the bed is cut into: the largest scale at which the rows fit."""
    length, width = b[1] - b[0], max(b[3] - b[2], 1e-6)
    w, h = size[0] * 0.96, size[1] * 0.72
    best, rows = 0.0, 1
    for n in range(1, 9):
        scale = min(w * n / length, h / (n * width * 1.35))
        if scale > best:
            best, rows = scale, n
    return rows


def _plan(b, data):
    """One render view, the bed cut along x into rows placed one under the other."""
    view = CreateView("RenderView")
    df.white_background(view, size)
    nx, ny = data.GetDimensions()[0], data.GetDimensions()[1]
    rows = _rows(b)
    per = int(math.ceil(nx / float(rows)))
    length = per * data.GetSpacing()[0]
    width = b[3] - b[2]
    gap = 0.35 * width
    lut = None
    for r in range(rows):
        i0, i1 = r * per, min(nx - 1, (r + 1) * per)
        if i0 >= nx - 1:
            break
        piece = ExtractSubset(registrationName="bed_row_%d" % r, Input=bed)
        piece.VOI = [i0, i1, 0, ny - 1, 0, 0]
        moved = Transform(registrationName="bed_row_moved_%d" % r, Input=piece)
        moved.Transform = "Transform"
        moved.Transform.Translate = [-r * length, -r * (width + gap), 0.0]
        shown = Show(moved, view)
        shown.SetRepresentationType("Surface")
        if lut is None:
            lut = df.color_legend(shown, view, "erosion_depth", "erosion depth (m)", "Cool to Warm",
                                  df.erosion_range(), position=(0.60, 0.03))
        else:
            ColorBy(shown, ("POINTS", "erosion_depth"))
        note = df.text_label(view, "Upper Right Corner", 11)
    note.Text = "plan view, flow left to right; %d rows of %.0f m, top row first" % (rows, length)
    bottom = b[2] - (rows - 1) * (width + gap)
    df.frame(view, [b[0], b[0] + length, bottom, b[3], 0.0, 0.0], "top", margin=0.12)
    return view, df.text_label(view, "Upper Left Corner", 15)


def catalyst_execute(info):
    global chart, plan
    df.begin(info)
    data = df.local(bed, info.time)
    b = data.GetBounds()
    row = df.diagnostics_row(diagnostics, info.time)
    front = df.front_of(row, None)
    title = df.title(info, row, front)
    if chart is None:
        chart = _chart(b)
        if df.dimension() == 3 and data.GetDimensions()[1] > 1:
            plan = _plan(b, data)
    chart.ViewTime = info.time
    chart.ChartTitle = "centre-line erosion depth   " + title
    df.write_png([df.grab(chart)], df.image_path("erosion_profile", info))
    if plan is not None:
        view, label = plan
        view.ViewTime = info.time
        label.Text = title
        df.write_png([df.grab(view)], df.image_path("erosion_depth", info))
