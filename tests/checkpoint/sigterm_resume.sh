# SIGTERM: the run finishes its step, writes a checkpoint, exits with 143 and says how
# to resume; the resumed run ends bitwise where an uninterrupted one ends.
source "$(dirname "$0")/common.sh"
"$BIN" run "$CASE" --out "$OUT/straight" "${SHORT[@]}" --set time.end=1.5 >/dev/null || fail "the uninterrupted run failed"
# the signal twice, back to back, as timeout(1) sends it (to the process, then to its
# group): one request, so still a checkpoint and the resume line (a handler that took the
# second for a second request failed this 7 times in 10 here)
"$BIN" run "$CASE" --out "$OUT/stopped" "${SHORT[@]}" --set time.end=1.5 >"$OUT/stop.out" 2>&1 &
pid=$!
# once it is stepping (its handlers installed: the estimate after its first 100 steps), not
# after a fixed time a loaded machine may not have reached
for _ in $(seq 300); do
  grep -q "estimated wall time" "$OUT/stop.out" && break
  sleep 0.1
done
sleep 0.5
kill -TERM $pid
kill -TERM $pid 2>/dev/null
wait $pid
rc=$?
[ $rc -eq 143 ] || fail "exit status $rc after SIGTERM, expected 143: $(cat "$OUT/stop.out")"
grep -q "resume with: debrisflow run --restart $OUT/stopped" "$OUT/stop.out" || fail "no resume line: $(cat "$OUT/stop.out")"
n=$(ls "$OUT/stopped/checkpoints" | wc -l)
[ "$n" -ge 1 ] || fail "no checkpoint after the stop"
"$BIN" run --restart "$OUT/stopped" --quiet >"$OUT/resume.out" 2>&1 || fail "the restart failed: $(cat "$OUT/resume.out")"
grep -q "resuming from" "$OUT/resume.out" || fail "the restart does not say what it resumed"
last_a=$(ls "$OUT/straight/checkpoints" | tail -1)
last_b=$(ls "$OUT/stopped/checkpoints" | tail -1)
[ "$last_a" = "$last_b" ] || fail "the runs end at different steps ($last_a, $last_b)"
cmp -s "$OUT/straight/checkpoints/$last_a" "$OUT/stopped/checkpoints/$last_b" || fail "the final states differ"
cmp -s "$OUT/straight/diagnostics.csv" "$OUT/stopped/diagnostics.csv" || fail "the diagnostics differ"
echo "ok: stopped ($(grep -o 'at t = [0-9.]* s' "$OUT/stop.out")), resumed, final state identical ($last_a)"
