"""SIGTERM during a run with Catalyst pipelines stops it as without them: the run writes
a checkpoint and exits 143 (ParaView's logger, started on the first pipeline call, used to
take the signal and end the process with no checkpoint).

  stop_keeps_checkpoint.py BIN CASE OUT
The case runs with time.end far beyond what the test waits for; the signal is sent once
the pipelines have written their first output."""
import glob
import os
import signal
import subprocess
import sys
import time

bin_, case, out = sys.argv[1:4]
proc = subprocess.Popen([bin_, "run", case, "--out", out, "--force", "--quiet", "--threads", "1",
                         "--set", "time.end=100"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
deadline = time.time() + 300
while not glob.glob(os.path.join(out, "insitu", "*")) and proc.poll() is None and time.time() < deadline:
    time.sleep(0.2)
if proc.poll() is not None:
    sys.exit("FAIL: the run ended before the test could stop it:\n" + proc.stdout.read())
# a few pipeline calls more, and not inside one: during a ParaView call its logger's
# handlers are in place (docs/running.md, "Signals")
time.sleep(3.0)
proc.send_signal(signal.SIGTERM)
text = proc.communicate(timeout=120)[0]
print(text)
checkpoints = [f for f in glob.glob(os.path.join(out, "checkpoints", "*.dfc")) if not f.endswith("_000000000.dfc")]
failures = []
if proc.returncode != 143:
    failures.append("exit status %d, not 143" % proc.returncode)
if "stopped by SIGTERM" not in text:
    failures.append("no 'stopped by SIGTERM' line")
if not checkpoints:
    failures.append("no checkpoint written at the stop")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
