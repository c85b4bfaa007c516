#!/usr/bin/env bash
# menu_under_xvfb.sh POURLAB: the game's menu in a real window on a virtual X server, driven
# by xdotool's keys: down to a task that does not load, Enter shows its error on screen,
# Enter goes back to the menu, down and Enter show a short task's start card, space starts
# it, r restarts it (its start card again, space), its result shows, Enter goes back to the
# menu, esc leaves with exit 0. The game's log (stderr) must
# tell that story. Run under xvfb-run (ctest does). Skips (exit 77) without xdotool.
set -euo pipefail
pourlab=$1
command -v xdotool >/dev/null || { echo "menu_under_xvfb: no xdotool; skipped" >&2; exit 77; }
work=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "menu_under_xvfb: $*" >&2; echo "--- log:" >&2; cat "$work/log" >&2; exit 1; }
cat >"$work/a_short.lua" <<'LUA'
local task = { title = "Short", brief = "Hold it.", time_limit = 0.5 }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.score(scene) return { score = 75, passed = true, breakdown = {} } end
return task
LUA
printf 'local task = {}\n\nreturn task.nothing.here\n' >"$work/b_broken.lua"

"$pourlab" play --display window --max-fps 0 --size 640x480 --tasks "$work" --input mouse >"$work/out" 2>"$work/log" &
pid=$!
# shellcheck source=game_window.sh
source "$(dirname "$0")/game_window.sh"
wait_for menu
press Down Return
wait_for error
grep -q "b_broken.lua:3:" "$work/log" || fail "the error does not name b_broken.lua:3"
press Return
wait_for menu
press Down Return
wait_for card
press space
wait_for go
press r
wait_for card
press space
wait_for result
press Return
wait_for menu
press Escape
rc=0
wait "$pid" || rc=$?
((rc == 0)) || fail "pourlab exited $rc"
expected=$'menu\nerror\nmenu\nplay\nrestart\nplay\nresult\nmenu\nquit'
got=$(cut -d' ' -f1 "$work/log" | grep -E '^(menu|error|play|restart|result|quit)$')
[ "$got" = "$expected" ] || fail "the screens went: $(echo $got)"
grep -q "75.0" "$work/out" || fail "the result was not printed: $(cat "$work/out")"
echo "menu_under_xvfb: menu, error screen, back, play, restart, result, menu, quit"
