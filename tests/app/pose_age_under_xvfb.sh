#!/usr/bin/env bash
# pose_age_under_xvfb.sh POURLAB FAKE_OPENTRACK: a window session with a live tracker keeps
# each frame's pose age in its replay (issue 20, docs/replay-format.md "Pose ages"). In a
# real window on a virtual X server: fake-opentrack streams poses at 120 Hz on a free UDP port,
# `pourlab play --input opentrack:PORT --record FILE` plays a one-second task (space starts
# it, its result, esc leaves); the replay holds one `age` line per frame that stepped, each a
# few ms, and `pourlab replay` reproduces the session and reports the ages. Run under
# xvfb-run (ctest does). Skips (exit 77) without xdotool.
set -euo pipefail
pourlab=$1
fake=$2
command -v xdotool >/dev/null || { echo "pose_age_under_xvfb: no xdotool; skipped" >&2; exit 77; }
work=$(mktemp -d)
pid= sender=
trap 'kill "$pid" "$sender" 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "pose_age_under_xvfb: $*" >&2; echo "--- log:" >&2; cat "$work/log" >&2; exit 1; }
cat >"$work/held.lua" <<'LUA'
local task = { title = "Held", brief = "Hold it.", time_limit = 1 }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 10, 0 }, held = true }
end
function task.score(scene) return { score = 75, passed = true, breakdown = {} } end
return task
LUA
port=$(python3 -c 'import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export HOME=$work XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data  # no calibration or records of the user's
"$fake" --port "$port" --rate 120 >/dev/null 2>&1 &
sender=$!
"$pourlab" play "$work/held.lua" --display window --size 640x480 --input "opentrack:$port" \
  --record "$work/held.replay" >"$work/out" 2>"$work/log" &
pid=$!
# shellcheck source=game_window.sh
source "$(dirname "$0")/game_window.sh"
wait_for card
press space
wait_for result
press Escape
rc=0
wait "$pid" || rc=$?
((rc <= 1)) || fail "pourlab exited $rc"
ages=$(grep -c '^age ' "$work/held.replay" || true)
((ages >= 10)) || fail "expected an age line per frame, found $ages"
"$pourlab" replay "$work/held.replay" --task "$work/held.lua" >"$work/replayed" || fail "the replay does not reproduce the session"
grep -q "^pose age at the swap: median " "$work/replayed" || fail "the replay does not report the ages: $(cat "$work/replayed")"
"$pourlab" replay "$work/held.replay" --task "$work/held.lua" --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
a = j["pose_age_ms"]
assert a["frames"] >= 10 and 0 <= a["median"] <= a["p95"] <= a["max"] < 500, a
assert j["matches"], j["differences"]
print("pose ages:", a)
' || fail "the replay JSON does not hold the ages"
echo "pose_age_under_xvfb: $ages frames, each with its pose age, in the replay"
