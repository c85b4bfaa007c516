#!/usr/bin/env bash
# The window's sound under a virtual X server (ctest app.audio_window_under_xvfb): with no sound
# card or server the game says so in one line and plays on silent; with SDL's dummy driver it
# opens that device and plays; either way --audio-out writes the session's sound.
# Usage: window_audio_under_xvfb.sh POURLAB TASK
set -u
pourlab=$1 task=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "window_audio_under_xvfb: $*" >&2; exit 1; }

if [ ! -e /dev/snd ]; then
  env -u SDL_AUDIODRIVER -u PULSE_SERVER XDG_RUNTIME_DIR="$work" \
    "$pourlab" play "$task" --input still --display window --frames 30 --audio-out "$work/a.wav" \
    >"$work/out" 2>"$work/err" || fail "exit $? without a sound system: $(grep -v audio-test "$work/err")"
  n=$(grep -c "no sound card or sound server: playing on silent" "$work/err")
  [ "$n" = 1 ] || fail "expected the one line about no sound, got $n: $(grep -v audio-test "$work/err")"
  [ "$(grep -v -e audio-test -e 'playing on silent' "$work/err" | wc -l)" = 0 ] ||
    fail "more on stderr than the one line: $(grep -v audio-test "$work/err")"
  [ "$(stat -c %s "$work/a.wav")" -gt 44 ] || fail "no sound in the WAV"
fi

SDL_AUDIODRIVER=dummy "$pourlab" play "$task" --input still --display window --frames 30 --audio-out "$work/b.wav" \
  >"$work/out" 2>"$work/err" || fail "exit $? with the dummy driver: $(grep -v audio-test "$work/err")"
grep -q "playing on silent" "$work/err" && fail "the dummy device did not open: $(grep -v audio-test "$work/err")"
[ "$(stat -c %s "$work/b.wav")" -gt 44 ] || fail "no sound in the WAV"
echo "window_audio_under_xvfb: ok"
