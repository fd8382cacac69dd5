# script-version: 2.0
# renders: no
# A pipeline that fails when Catalyst imports it (tests/insitu).
from paraview.simple import TrivialProducer

particles = TrivialProducer(registrationName="particles")
raise RuntimeError("this pipeline is broken on purpose")


def catalyst_execute(info):
    pass
