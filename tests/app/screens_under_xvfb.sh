#!/usr/bin/env bash
# screens_under_xvfb.sh POURLAB: the trainee's screens in a real window on a virtual X server,
# driven by xdotool: the menu, Enter to an exercise's start card, a click starts it with the
# mouse (the default input in a window: no --input), a drag moves the cup, esc stops it and
# the result screen appears (the attempt scored and said to be abandoned), esc on the result
# goes to the menu as its label says, esc leaves with exit 0. The frames the window drew are
# kept (--frames-dir) and checked: the start card and the result card cover the picture's
# middle, the play frames do not. Run under xvfb-run (ctest does). Skips (exit 77) without
# xdotool.
set -euo pipefail
pourlab=$1
command -v xdotool >/dev/null || { echo "screens_under_xvfb: no xdotool; skipped" >&2; exit 77; }
work=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "screens_under_xvfb: $*" >&2; echo "--- log:" >&2; cat "$work/log" >&2; exit 1; }
cat >"$work/a_pour.lua" <<'LUA'
local task = { title = "Hold on", brief = "Keep the cup steady.", time_limit = 60,
  pass_rule = "Keep it for the whole minute." }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.score(scene)
  return { score = 40, passed = false, breakdown = {
    { what = "time held", value = scene:time(), unit = "s", points = 40, max = 100 } } }
end
return task
LUA

"$pourlab" play --display window --max-fps 0 --size 640x480 --tasks "$work" --frames-dir "$work/frames" --every 20 \
  >"$work/out" 2>"$work/log" &
pid=$!
# shellcheck source=game_window.sh
source "$(dirname "$0")/game_window.sh"
wait_for menu
press Return
wait_for card
xdotool mousemove --window "$win" 320 240 click 1
wait_for go
sleep 0.3
xdotool mousemove --window "$win" 320 240 mousedown 1
for i in $(seq 1 20); do
  xdotool mousemove --window "$win" $((320 + 5 * i)) 240
  sleep 0.03
done
xdotool mouseup 1
sleep 0.3
press Escape
wait_for result
sleep 0.5  # a few frames of the result screen
press Escape
wait_for menu
press Escape
rc=0
wait "$pid" || rc=$?
((rc == 0)) || fail "pourlab exited $rc"
got=$(cut -d' ' -f1 "$work/log" | grep -E '^(menu|play|card|go|result|quit)$' | tr '\n' ' ')
[ "$got" = "menu play card go result menu quit " ] || fail "the screens went: $got"
grep -q "(stopped)" "$work/log" || fail "the result does not say the attempt was stopped"
grep -q "abandoned" "$work/out" || fail "the report does not call the attempt abandoned: $(cat "$work/out")"
grep -q "mouse input" "$work/out" || fail "the window's default input is not the mouse: $(cat "$work/out")"
python3 - "$work/frames" <<'PY' || fail "the frames do not show the screens"
import os, struct, sys, zlib
# The mean brightness of the picture's middle fifth: a card (dark, over the dimmed scene)
# against the lit scene of play. PNG decoding with the standard library only.
def rows(path):
    data = open(path, "rb").read()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype == 6, "RGBA 8-bit expected"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, out, prev = zlib.decompress(idat), w * 4, [], bytearray(w * 4)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(line)
        prev = line
    return w, h, out
def middle(path):
    w, h, rs = rows(path)
    total = n = 0
    for y in range(2 * h // 5, 3 * h // 5, 4):
        for x in range(2 * w // 5, 3 * w // 5, 4):
            total += sum(rs[y][4 * x:4 * x + 3]); n += 3
    return total / n
frames = sorted(os.listdir(sys.argv[1]))
assert len(frames) >= 4, frames
levels = [middle(os.path.join(sys.argv[1], f)) for f in frames]
print("middle brightness per kept frame:", [round(v) for v in levels])
# Menu and play frames show the scene; the start card and the result are cards: darker.
assert min(levels) < 0.7 * max(levels), levels
PY
echo "screens_under_xvfb: menu, start card, click, drag, esc, result, menu, quit"
