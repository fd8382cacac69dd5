# script-version: 2.0
# renders: yes
"""Erosion of the bed: a top view of the bed grid coloured by erosion depth (m, initial
bed surface minus the static bed now; negative where material deposits) and a line plot
of the centre-line erosion depth along the flume.
Writes <insitu>/erosion_depth_<step>.png and <insitu>/erosion_profile_<step>.png."""
from paraview import catalyst
from paraview.simple import (CreateView, PlotOverLine, Show, TrivialProducer)

import debrisflow_insitu as df

bed = TrivialProducer(registrationName="bed")
size = df.image_size()
map_view = None
map_display = None
lut = None
largest = 0.01  # colour range grows with the deepest erosion seen (m)
chart = None
line = None
label = None

options = catalyst.Options()


def _setup():
    global map_view, map_display, chart, line, label, lut
    map_view = CreateView("RenderView")
    df.white_background(map_view, size)
    map_display = Show(bed, map_view)
    map_display.SetRepresentationType("Surface")
    map_display.LineWidth = 12.0  # a 2-D case's bed is a row of cells
    lut = df.color_legend(map_display, map_view, "erosion_depth", "erosion depth (m)", "Cool to Warm", [0.0, largest])
    label = df.time_label(map_view)

    b = df.bounds_of(bed)
    yc = 0.5 * (b[2] + b[3])
    line = PlotOverLine(registrationName="centre_line", Input=bed)
    line.Point1 = [b[0], yc, 0.0]
    line.Point2 = [b[1], yc, 0.0]
    line.Resolution = 1000
    chart = CreateView("XYChartView")
    chart.ViewSize = size
    chart.LeftAxisTitle = "erosion depth (m)"
    chart.BottomAxisTitle = "x along the bed (m)"
    chart.ChartTitle = "centre-line erosion depth"
    chart.LegendLocation = "TopRight"
    chart.LeftAxisTitleFontSize = 13
    chart.BottomAxisTitleFontSize = 13
    chart.LeftAxisLabelFontSize = 11
    chart.BottomAxisLabelFontSize = 11
    chart.ChartTitleFontSize = 14
    series = Show(line, chart)
    series.UseIndexForXAxis = 0
    series.XArrayName = "Points_X"
    series.SeriesVisibility = ["erosion_depth"]
    series.SeriesColor = ["erosion_depth", "0.75", "0.2", "0.1"]
    series.SeriesLineThickness = ["erosion_depth", "2"]


def catalyst_execute(info):
    global largest
    df.begin(info)
    if map_view is None:
        _setup()
    df.update_time(label, info, map_view)
    chart.ViewTime = info.time
    b = df.bounds_of(bed, info.time)
    deepest = bed.PointData["erosion_depth"].GetRange()[1] if "erosion_depth" in bed.PointData.keys() else 0.0
    if deepest > largest:
        largest = deepest
        lut.RescaleTransferFunction(0.0, largest)
    if df.dimension() == 2:
        half = max(0.02 * (b[1] - b[0]), 1e-3)
        b = [b[0], b[1], -half, half, 0.0, 0.0]
    df.frame(map_view, b, "top")
    df.save_image(map_view, "erosion_depth", info, size)
    chart.ChartTitle = "centre-line erosion depth, t = %.2f s" % info.time
    df.save_image(chart, "erosion_profile", info, size)
