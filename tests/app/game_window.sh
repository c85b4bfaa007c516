# game_window.sh: sourced by the window tests (menu_under_xvfb.sh, screens_under_xvfb.sh)
# after they start `pourlab play` in the background ($pid) logging to "$work/log" and define
# fail(). Finds the game's window ($win) and gives:
#   wait_for WORD  -- waits until the game's log's last line starts with WORD (it reached that screen)
#   press KEY...   -- xdotool keys to the window, then a moment for the game to take them
win=$(xdotool search --sync --onlyvisible --pid "$pid" 2>/dev/null | head -1 || true)
[ -n "$win" ] || win=$(xdotool search --sync --onlyvisible --name pourlab 2>/dev/null | head -1 || true)
[ -n "$win" ] || fail "no window"
wait_for() {
  for _ in $(seq 1 300); do
    tail -n 1 "$work/log" | grep -q "^$1" && return 0
    sleep 0.05
  done
  fail "the game never reached '$1'"
}
press() { xdotool key --window "$win" "$@"; sleep 0.3; }
