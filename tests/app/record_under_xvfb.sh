#!/usr/bin/env bash
# record_under_xvfb.sh POURLAB: every attempt of a window session is recorded (issue 22,
# "Every attempt recorded"). In a real window on a virtual X server, driven by xdotool: the
# menu, a short task's start card, space starts it, r abandons it and starts again, the
# second attempt runs to its time limit, its result, the menu, the second task played to its
# end with a pause of a second (space, space), esc leaves. With --record DIR and --trainee:
# three replay files named UTCTIME-TASK.replay, each of which `pourlab replay` reproduces,
# and three rows in the records (one abandoned), each with its own replay; the second task's
# replay holds its pause (docs/replay-format.md, "Pauses"). Run under xvfb-run (ctest does). Skips
# (exit 77) without xdotool.
set -euo pipefail
pourlab=$1
command -v xdotool >/dev/null || { echo "record_under_xvfb: no xdotool; skipped" >&2; exit 77; }
work=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "record_under_xvfb: $*" >&2; echo "--- log:" >&2; cat "$work/log" >&2; exit 1; }
for name in a_short b_other; do
  limit=1
  [ $name = b_other ] && limit=4  # long enough to pause in
  cat >"$work/$name.lua" <<LUA
local task = { title = "Short", brief = "Hold it.", time_limit = $limit }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.score(scene) return { score = 75, passed = true, breakdown = {} } end
return task
LUA
done
mkdir "$work/replays"
export POURLAB_KEY_FILE="$work/key"

"$pourlab" play --display window --max-fps 0 --size 640x480 --tasks "$work" --input mouse --record "$work/replays" \
  --trainee "Ann" --records "$work/records.sqlite" >"$work/out" 2>"$work/log" &
pid=$!
# shellcheck source=game_window.sh
source "$(dirname "$0")/game_window.sh"
wait_for menu
press Return
wait_for card
press space
wait_for go
press r
wait_for card
press space
wait_for result
press Return
wait_for menu
press Down Return
wait_for card
press space
wait_for go
press space
wait_for pause
sleep 1
press space
wait_for result
press Return
wait_for menu
press Escape
rc=0
wait "$pid" || rc=$?
((rc == 0)) || fail "pourlab exited $rc"

mapfile -t files < <(ls "$work/replays")
((${#files[@]} == 3)) || fail "expected 3 replay files, got: ${files[*]}"
for f in "${files[@]}"; do
  [[ $f =~ ^[0-9]{8}T[0-9]{6}Z-(a_short|b_other)(-[0-9]+)?\.replay$ ]] || fail "badly named replay file: $f"
  "$pourlab" replay "$work/replays/$f" --task "$work/${BASH_REMATCH[1]}.lua" >/dev/null ||
    fail "pourlab replay $f does not reproduce its attempt"
done
[ "$(ls "$work/replays" | grep -c a_short)" = 2 ] || fail "the restart did not keep its own replay: ${files[*]}"
other=$(ls "$work/replays" | grep b_other)
grep -q '^pause ' "$work/replays/$other" || fail "the pause is not in the replay"
"$pourlab" replay "$work/replays/$other" --task "$work/b_other.lua" >"$work/replayed"
grep -q "^paused 1 time, " "$work/replayed" || fail "the replay does not show the pause: $(cat "$work/replayed")"
"$pourlab" replay "$work/replays/$other" --task "$work/b_other.lua" --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
(p,) = j["pauses"]
assert 0.9 <= p["seconds"] < 10 and 0 < p["at_s"] < 4, p
assert j["matches"], j["differences"]
' || fail "the replay JSON does not hold the pause"
"$pourlab" records --records "$work/records.sqlite" --json >"$work/records.json"
python3 - "$work/records.json" <<'PY' || fail "the records do not hold the three attempts"
import json, sys
attempts = json.load(open(sys.argv[1]))["attempts"]
print("attempts:", [(a["task"], a["outcome"]) for a in attempts])
assert len(attempts) == 3, attempts
assert sorted(a["outcome"] for a in attempts) == ["abandoned", "timed_out", "timed_out"], attempts
assert len({a["id"] for a in attempts}) == 3 and len({a["replay"] for a in attempts}) == 3
assert all(a["trainee"] == "Ann" for a in attempts)
PY
echo "record_under_xvfb: restart and menu attempts each recorded, with their own replays"
