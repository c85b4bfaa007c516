#!/usr/bin/env bash
# mouse_under_xvfb.sh POURLAB TASK.lua: a session played with `--input mouse` in a window on
# a virtual X server -- the mouse dragged by xdotool while it runs, the steps paced by the
# wall clock -- and recorded, replays headless to the same score, ledger and state hash.
# Run under xvfb-run (ctest does). Skips (exit 77) without xdotool.
set -euo pipefail
pourlab=$1 task=$2
command -v xdotool >/dev/null || { echo "mouse_under_xvfb: no xdotool; skipped" >&2; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "mouse_under_xvfb: $*" >&2; exit 1; }

rc=0
# 3000 frames: a frame with no step due waits 1 ms, so the session lasts some seconds however
# fast this machine draws (240 frames took 4 s under load and 0.5 s alone, ending before the
# drag began).
"$pourlab" play "$task" --input mouse --display window --max-fps 0 --size 640x480 --frames 3000 \
  --record "$work/m.replay" --json >"$work/play.json" &
pid=$!
# Drag the cup about while the session runs: press, then move in steps.
win=$(xdotool search --sync --onlyvisible --pid "$pid" 2>/dev/null | head -1 || true)
[ -n "$win" ] || win=$(xdotool search --sync --onlyvisible --name . 2>/dev/null | head -1 || true)
sleep 0.5
xdotool mousemove --window "$win" 320 240 mousedown 1 || true
for i in $(seq 1 30); do
  kill -0 "$pid" 2>/dev/null || break
  xdotool mousemove --window "$win" $((320 + 6 * i)) $((240 + 3 * i)) || true
  sleep 0.05
done
xdotool mouseup 1 || true
wait "$pid" || rc=$?
((rc <= 1)) || fail "play exited $rc"
rc=0
"$pourlab" replay "$work/m.replay" --json >"$work/replay.json" || rc=$?
((rc == 0)) || fail "replay exited $rc: $(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["differences"])' "$work/replay.json")"
python3 - "$work" <<'PY' || fail "results differ"
import json, sys
w = sys.argv[1]
play, rep = json.load(open(f"{w}/play.json")), json.load(open(f"{w}/replay.json"))
assert play["input"] == "mouse" and rep["recorded"]["input"] == "mouse"
assert rep["matches"] is True, rep["differences"]
for key in ("score", "ledger", "state_hash", "steps"):
    assert rep[key] == play[key], key
PY
# The drag must have moved the cup, or the test proves less than it says.
"$(dirname "$0")/../../tools/replay-dump" "$work/m.replay" | cut -d, -f3 | sort -u | wc -l >"$work/xs"
(( $(cat "$work/xs") > 3 )) || fail "the drag did not move the cup (x took $(($(cat "$work/xs") - 1)) values)"
echo "mouse_under_xvfb: a mouse session replays to state hash $(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$work/replay.json")"
