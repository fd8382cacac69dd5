"""The end-of-run step (pipelines/debrisflow_finish.py) on bad ground: without ffmpeg
it writes a one-line note and no movie; with a diagnostics.csv it cannot read, the
summary figure fails with one warning line, nothing raises, and the run's files stay
as they were.  python3 check_finish.py PIPELINES_DIR"""
import os
import sys
import tempfile

from PIL import Image

sys.path.insert(0, sys.argv[1])
import debrisflow_finish as finish  # noqa: E402

failures = []
with tempfile.TemporaryDirectory() as out:
    for step in (1, 2):
        Image.new("RGB", (64, 32), (200, 80, 20)).save(os.path.join(out, "map_%06d.png" % step))
    with open(os.path.join(out, "diagnostics.csv"), "w") as f:
        f.write("not,a,diagnostics,file\n1,2\n")
    before = sorted(os.listdir(out))
    os.environ.update({"DEBRISFLOW_INSITU_DIR": out, "DEBRISFLOW_RUN_DIR": out, "DEBRISFLOW_MOVIE": "1",
                       "DEBRISFLOW_SUMMARY": "1", "PATH": "/nonexistent"})
    finish.main()
    notes = open(os.path.join(out, "finish.txt")).read().splitlines()
    print("\n".join(notes))
    if not any(n.startswith("note: no ffmpeg") for n in notes):
        failures.append("no one-line note about the missing ffmpeg")
    if not any(n.startswith("warning: the summary figure failed") for n in notes):
        failures.append("no warning about the failed summary")
    if len(notes) != 2:
        failures.append("expected 2 lines, got %d" % len(notes))
    after = sorted(n for n in os.listdir(out) if n != "finish.txt")
    if after != before:
        failures.append("files changed: %s -> %s" % (before, after))
if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("the end-of-run step fails softly")
