# script-version: 2.0
# renders: no
# A pipeline that works on its first call and fails on every later one (tests/insitu).
from paraview.simple import TrivialProducer

particles = TrivialProducer(registrationName="particles")
calls = 0


def catalyst_execute(info):
    global calls
    calls += 1
    if calls > 1:
        raise ValueError("failing at call %d on purpose" % calls)
