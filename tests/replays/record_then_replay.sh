#!/usr/bin/env bash
# record_then_replay.sh POURLAB TASK.lua: a demo session recorded with `play --record`
# replays on the same binary to the same score, ledger and state hash -- twice, so "every
# time" is tested too -- and `replay --json` carries recorded and matches.
set -euo pipefail
pourlab=$1 task=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "record_then_replay: $(basename "$task"): $*" >&2; exit 1; }

rc=0
"$pourlab" play "$task" --input demo --record "$work/a.replay" --json >"$work/play.json" || rc=$?
((rc <= 1)) || fail "play exited $rc"
[ -s "$work/a.replay" ] || fail "no recording written"
for run in 1 2; do
  rc=0
  "$pourlab" replay "$work/a.replay" --json >"$work/replay$run.json" || rc=$?
  ((rc == 0)) || fail "replay $run exited $rc: $(cat "$work/replay$run.json")"
done
python3 - "$work" <<'PY' || fail "results differ"
import json, sys
w = sys.argv[1]
play = json.load(open(f"{w}/play.json"))
for run in (1, 2):
    r = json.load(open(f"{w}/replay{run}.json"))
    assert r["matches"] is True, r["differences"]
    for key in ("score", "passed", "ledger", "state_hash", "steps", "breakdown"):
        assert r[key] == play[key], (key, r[key], play[key])
        assert r["recorded"][key] == play[key], key
    assert r["input"].startswith("replay:"), r["input"]
    assert "rescored" not in r
PY
