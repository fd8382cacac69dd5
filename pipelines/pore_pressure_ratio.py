# script-version: 2.0
# renders: yes
"""Particles coloured by the pore-pressure ratio lambda = p_pw / p_tot, over the fixed
range insitu.ranges.lambda (below it pink, walls grey): a side view that follows the front (as
yielded_phase.py) and, in 3-D, a top view of the same window.
Writes <insitu>/pore_pressure_side_<step>.png (and _top_ in 3-D) every
insitu.render_every calls (the adaptor calls rendering pipelines only then)."""
from paraview import catalyst
from paraview.simple import ColorBy, CreateView, Show, TrivialProducer

import debrisflow_insitu as df

particles = TrivialProducer(registrationName="particles")
diagnostics = TrivialProducer(registrationName="diagnostics")
material = df.states(particles, 1, 3, "material")
side = None
top = None

BELOW = [0.85, 0.55, 0.75]  # pink: below the case's range (a drained bed: 0)
TITLE = "pore-pressure ratio p_pw / p_tot (-), pink below %g" % df.lambda_range()[0]
options = catalyst.Options()


def _colour(display, view, exaggerate):
    df.color_legend(display, view, "lambda", TITLE, "Viridis (matplotlib)", df.lambda_range(), below=BELOW)
    walls = Show(df.boxes(df.section(df.states(particles, 0, 0, "walls")), "walls"), view)
    df.flat(walls)
    walls.ColorArrayName = ["POINTS", ""]
    walls.AmbientColor = [0.75, 0.75, 0.75]
    walls.DiffuseColor = [0.75, 0.75, 0.75]
    exaggerate(walls)


def _top_view():
    view = CreateView("RenderView")
    df.white_background(view, df.image_size())
    shown = Show(material, view)
    shown.SetRepresentationType("Points")
    df.color_legend(shown, view, "lambda", TITLE, "Viridis (matplotlib)", df.lambda_range(), below=BELOW)
    return view, shown, df.text_label(view)


def catalyst_execute(info):
    global side, top
    df.begin(info)
    if side is None:
        side = df.SideView(particles, diagnostics, "pore_pressure_side", _colour, shown=material)
        if df.dimension() == 3:
            top = _top_view()
    front, (x0, x1) = side.render(info)
    if top is not None:
        view, shown, label = top
        b = df.bounds_of(particles, info.time)
        df.frame(view, [x0, x1, b[2], b[3], b[4], b[5]], "top")
        df.point_size(shown, view)
        label.Text = side.title.Text
        view.ViewTime = info.time
        df.write_png([df.grab(view)], df.image_path("pore_pressure_top", info))
