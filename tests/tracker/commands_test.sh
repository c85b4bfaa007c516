#!/usr/bin/env bash
# `pourlab tracker` and `pourlab calibrate` end to end against the simulator (a separate
# process on a pseudo terminal): records with --json and --count, exit 1 with the right
# diagnosis for a dead line, a wrong baud rate and a missing port, exit 2 for bad usage,
# and a calibration file from the terminal procedure. Usage: commands_test.sh POURLAB FAKE
set -uo pipefail
pourlab=$1
fake=$2
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# Starts a simulator with the given options; sets $port.
start_fake() {
  local out=$work/fake.$RANDOM
  "$fake" "$@" --seconds 120 >"$out" 2>/dev/null &
  pids+=($!)
  for _ in $(seq 200); do [ -s "$out" ] && break; sleep 0.05; done
  port=$(head -1 "$out")
  [ -n "$port" ] || { fail "fake-isotrak printed no port"; exit 1; }
}

# 1. Records: 5 JSON objects with the four keys, exit 0.
start_fake --rate 100
"$pourlab" tracker "$port" --count 5 --json >"$work/records" 2>"$work/err"
rc=$?
[ $rc = 0 ] || fail "tracker --count 5 exited $rc: $(cat "$work/err")"
[ "$(wc -l <"$work/records")" = 5 ] || fail "expected 5 lines, got $(wc -l <"$work/records")"
for key in '"t":' '"station":1' '"position":\[' '"quaternion":\['; do
  [ "$(grep -c "$key" "$work/records")" = 5 ] || fail "not every line has $key"
done
# Human form, binary records, polled.
"$pourlab" tracker "$port" --count 3 --format binary --polled >"$work/human" 2>"$work/err" ||
  fail "tracker --format binary --polled failed: $(cat "$work/err")"
[ "$(grep -c 'station 1  position' "$work/human")" = 3 ] || fail "human lines: $(cat "$work/human")"

# 2. A dead line: exit 1 within 5 s, saying "dead line".
start_fake --dead-after 0
start=$(date +%s%N)
"$pourlab" tracker "$port" --count 1 >/dev/null 2>"$work/err"
rc=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ $rc = 1 ] || fail "dead line: exit $rc"
grep -q "dead line" "$work/err" || fail "dead line message: $(cat "$work/err")"
# 3 s of silence, then the verdict; 8 s leaves room for a loaded machine.
[ $elapsed_ms -lt 8000 ] || fail "dead line took $elapsed_ms ms"

# 3. Wrong baud: the device streams at 19200, we listen at 9600: garbage.
start_fake --streaming --baud 19200
"$pourlab" tracker "$port" --baud 9600 --count 1 --json >"$work/out" 2>"$work/err"
rc=$?
[ $rc = 1 ] || fail "wrong baud: exit $rc"
grep -q "wrong baud" "$work/err" || fail "wrong baud message: $(cat "$work/err")"
grep -q '"error":"garbage"' "$work/out" || fail "wrong baud json: $(cat "$work/out")"

# 4. Nothing there.
"$pourlab" tracker /dev/pourlab-no-such-port --count 1 >/dev/null 2>"$work/err"
rc=$?
[ $rc = 1 ] || fail "missing port: exit $rc"
grep -q "nothing there" "$work/err" || fail "missing port message: $(cat "$work/err")"

# 5. Bad usage: exit 2.
"$pourlab" tracker "$port" --baud 12345 >/dev/null 2>&1
[ $? = 2 ] || fail "bad baud should exit 2"
"$pourlab" tracker "$port" --format morse >/dev/null 2>&1
[ $? = 2 ] || fail "bad format should exit 2"

# 6. Calibration at the terminal: level, mark A, mark B (the built-in motion moves the cup).
start_fake --rate 100
{ sleep 1; echo; sleep 0.3; echo; sleep 1.5; echo; } |
  "$pourlab" calibrate "$port" --out "$work/cal.json" --measure 0.2 --json >"$work/cal.out" 2>"$work/err"
rc=$?
[ $rc = 0 ] || fail "calibrate exited $rc: $(cat "$work/err")"
grep -q '"format": "pourlab-calibration"' "$work/cal.json" || fail "no calibration file written"
grep -q '"gain"' "$work/cal.out" || fail "calibrate --json: $(cat "$work/cal.out")"
# Input that ends early is bad input.
"$pourlab" calibrate "$port" --out "$work/cal2.json" </dev/null >/dev/null 2>"$work/err"
[ $? = 2 ] || fail "calibrate with no input should exit 2: $(cat "$work/err")"

[ $failures = 0 ] && echo "all command checks passed"
exit $((failures > 0))
