#!/usr/bin/env bash
# video_cli.sh POURLAB ROOT: the issue's `--video` through the command line. A short run of
# catch.lua writes an H.264 file whose decoded frame count and size ffprobe confirms; an
# output ffmpeg cannot write exits 2 with one stderr line naming the file and ffmpeg's
# reason (not a SIGPIPE death). Exit 77 (skipped) without ffmpeg/ffprobe.
set -euo pipefail
pourlab=$1 root=$2
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null || {
  echo "video_cli: ffmpeg/ffprobe not installed (tools/packages.txt lists ffmpeg); skipped"
  exit 77
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "video_cli: $*" >&2; exit 1; }

rc=0
"$pourlab" play "$root/scripts/tasks/catch.lua" --input demo --frames 30 --size 320x180 \
  --video "$work/out.mp4" >/dev/null 2>"$work/err" || rc=$?
((rc <= 1)) || fail "play --video exited $rc: $(cat "$work/err")"
got=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=width,height,nb_read_frames -of csv=p=0 "$work/out.mp4")
[ "$got" = "320,180,30" ] || fail "ffprobe says '$got', expected 320,180,30"

# expect_bad OUTPUT PATTERN: exit 2, one line on stderr naming OUTPUT and matching PATTERN.
expect_bad() {
  local out=$1 pattern=$2 rc=0
  "$pourlab" play "$root/scripts/tasks/catch.lua" --input demo --frames 30 --size 320x180 \
    --video "$out" >/dev/null 2>"$work/err" || rc=$?
  ((rc == 2)) || fail "$out: exit $rc, expected 2 ($(cat "$work/err"))"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$out: stderr is not one line: $(cat "$work/err")"
  grep -qF -e "--video $out" "$work/err" || fail "$out: stderr '$(cat "$work/err")' does not name it"
  grep -qE -e "$pattern" "$work/err" || fail "$out: stderr '$(cat "$work/err")' lacks /$pattern/"
}
expect_bad "$work/out.not-a-container" "output format"
expect_bad "/proc/out.mp4" "ffmpeg"
echo "video_cli: ok"
