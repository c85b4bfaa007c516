#!/usr/bin/env bash
# replay_bad_input.sh POURLAB ROOT: `pourlab replay` on bad input -- a truncated, corrupt or
# future-version file, a task changed since the recording, a missing task -- exits 2 with one
# line on stderr naming the file and where, and writes nothing (no --snapshot picture).
# --task rescoring of a changed task works and says so.
set -euo pipefail
pourlab=$1 root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "replay_bad_input: $*" >&2; exit 1; }

cp "$root/scripts/tasks/catch.lua" "$work/mytask.lua"
rc=0
"$pourlab" play "$work/mytask.lua" --input demo --record "$work/a.replay" >/dev/null || rc=$?
((rc <= 1)) || fail "recording failed ($rc)"

# expect_bad NAME PATTERN ARGS...: exit 2, one stderr line matching PATTERN, nothing written.
expect_bad() {
  local name=$1 pattern=$2
  shift 2
  local rc=0
  rm -f "$work/snap.png"
  "$pourlab" replay "$@" --snapshot "$work/snap.png" >"$work/out" 2>"$work/err" || rc=$?
  ((rc == 2)) || fail "$name: exit $rc, expected 2 ($(cat "$work/err"))"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$name: stderr is not one line: $(cat "$work/err")"
  grep -qE -e "$pattern" "$work/err" || fail "$name: stderr '$(cat "$work/err")' lacks /$pattern/"
  [ ! -s "$work/out" ] || fail "$name: wrote to stdout: $(cat "$work/out")"
  [ ! -e "$work/snap.png" ] || fail "$name: wrote the snapshot"
}

head -c 5000 "$work/a.replay" >"$work/truncated.replay"
expect_bad truncated "truncated\.replay: .*(line|byte) [0-9]+.*truncated" "$work/truncated.replay"

python3 - "$work" <<'PY'
import sys
w = sys.argv[1]
data = bytearray(open(f"{w}/a.replay", "rb").read())
i = data.index(b"\n", len(data) // 2) - 2   # a character inside a sample line
data[i] = ord("7") if data[i] != ord("7") else ord("8")
open(f"{w}/corrupt.replay", "wb").write(data)
PY
expect_bad corrupt "corrupt\.replay: lines [0-9]+-[0-9]+ \(bytes [0-9]+-[0-9]+\): checksum mismatch" "$work/corrupt.replay"

sed '1s/.*/pourlab-replay 2/' "$work/a.replay" >"$work/future.replay"
expect_bad future "future\.replay: line 1 \(byte 15\): format version 2 is newer" "$work/future.replay"

expect_bad missing_replay "nope\.replay: cannot open the replay" "$work/nope.replay"
expect_bad bless_alone "--bless: needs --expected" "$work/a.replay" --bless

# The task changes after the recording: refused, unless --task says to rescore.
echo "-- revised" >>"$work/mytask.lua"
expect_bad changed_task "a\.replay: the task '.*mytask\.lua' has changed since the recording .*--task" "$work/a.replay"
rc=0
"$pourlab" replay "$work/a.replay" --task "$work/mytask.lua" --json >"$work/rescored.json" || rc=$?
((rc <= 1)) || fail "rescoring exited $rc"
python3 - "$work/rescored.json" <<'PY' || fail "rescored result"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["rescored"]["task"].endswith("mytask.lua"), r["rescored"]
assert r["rescored"]["task_hash"] != r["rescored"]["recorded_task_hash"]
# A comment changes no score: the same motion scores the same under the revised file.
assert r["matches"] is True, r["differences"]
PY
"$pourlab" replay "$work/a.replay" --task "$work/mytask.lua" | grep -q "^rescored under .*mytask.lua" ||
  fail "the human report does not say it rescored"

# The task is gone.
rm "$work/mytask.lua"
expect_bad missing_task "a\.replay: the recorded task '.*mytask\.lua' is not found" "$work/a.replay"
expect_bad missing_task_option "gone\.lua: cannot read the task file" "$work/a.replay" --task "$work/gone.lua"
echo "replay_bad_input: all refused as they should be"
