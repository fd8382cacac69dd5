# script-version: 2.0
# renders: yes
"""Particles coloured by phase (boundary, debris, static sediment, mobile sediment): a
side view that follows the front (insitu.window, heights x insitu.vertical_exaggeration;
in 3-D the channel's centre section), with the whole flume above it and the window
marked. Writes <insitu>/yielded_phase_<step>.png every insitu.render_every calls."""
from paraview import catalyst
from paraview.simple import TrivialProducer

import debrisflow_insitu as df

particles = TrivialProducer(registrationName="particles")
diagnostics = TrivialProducer(registrationName="diagnostics")
side = None

options = catalyst.Options()


def _colour(display, view, exaggerate):
    df.state_legend(display, view)


def catalyst_execute(info):
    global side
    df.begin(info)
    if side is None:
        side = df.SideView(particles, diagnostics, "yielded_phase", _colour)
    side.render(info)
