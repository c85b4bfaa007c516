#!/usr/bin/env bash
# `pourlab tracker opentrack:PORT`, `pourlab calibrate opentrack:PORT` and `pourlab play
# --input opentrack:PORT` end to end against tools' fake-opentrack (a separate process
# sending UDP datagrams on localhost): records with --json and --count, exit 1 with the right
# diagnosis 3 s after the stream stops or when only refused datagrams come, exit 2 for bad
# usage, a calibration from the terminal procedure, and a headless exercise played by it.
# Usage: opentrack_commands_test.sh POURLAB FAKE_OPENTRACK
set -uo pipefail
pourlab=$1
fake=$2
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
export HOME=$work/home XDG_CONFIG_HOME=$work/config POURLAB_KEY_FILE=$work/key

# A UDP port free now (python3 is in tools/packages.txt for the replay tools).
free_port() { python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
start_fake() {
  "$fake" --port "$port" "$@" 2>/dev/null &
  pids+=($!)
}

# 1. Records: 5 JSON objects with the four keys, exit 0.
port=$(free_port)
start_fake --rate 100 --seconds 30
"$pourlab" tracker "opentrack:$port,bind=127.0.0.1" --count 5 --json >"$work/records" 2>"$work/err"
rc=$?
[ $rc = 0 ] || fail "tracker --count 5 exited $rc: $(cat "$work/err")"
[ "$(wc -l <"$work/records")" = 5 ] || fail "expected 5 lines, got $(wc -l <"$work/records")"
for key in '"t":' '"station":1' '"position":\[' '"quaternion":\['; do
  [ "$(grep -c "$key" "$work/records")" = 5 ] || fail "not every line has $key"
done
"$pourlab" tracker "opentrack:$port" --latency --count 50 --json >"$work/latency" 2>"$work/err" ||
  fail "tracker --latency failed: $(cat "$work/err")"
grep -q '"latency_ms"' "$work/latency" || fail "--latency --json: $(cat "$work/latency")"

# 2. The stream stops after 60 datagrams: exit 1 about 3 s later, saying no datagram came.
port=$(free_port)
start_fake --rate 60 --dead-after 60 --seconds 30
start=$(date +%s%N)
"$pourlab" tracker "opentrack:$port" >/dev/null 2>"$work/err"
rc=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ $rc = 1 ] || fail "a stopped stream: exit $rc"
grep -q "no datagram" "$work/err" || fail "stopped stream message: $(cat "$work/err")"
[ $elapsed_ms -ge 3000 ] && [ $elapsed_ms -lt 9000 ] || fail "a stopped stream took $elapsed_ms ms"

# 3. Only refused datagrams (cut short, or with a NaN): garbage, with the kinds counted.
port=$(free_port)
start_fake --rate 60 --short 0.5 --nan 0.5 --seconds 30
"$pourlab" tracker "opentrack:$port" --count 1 --json --silence 1 >"$work/out" 2>"$work/err"
rc=$?
[ $rc = 1 ] || fail "refused datagrams: exit $rc"
grep -q '"error":"garbage"' "$work/out" || fail "refused datagrams json: $(cat "$work/out")"
grep -q "short datagram" "$work/err" && grep -q "NaN" "$work/err" || fail "refusals not named: $(cat "$work/err")"

# 4. Bad usage: exit 2.
for bad in opentrack:0 opentrack:70000 opentrack:12x "opentrack:4242,bind=here" "opentrack:4242,parity=odd"; do
  "$pourlab" tracker "$bad" --count 1 >/dev/null 2>"$work/err"
  [ $? = 2 ] || fail "tracker $bad should exit 2"
  [ "$(wc -l <"$work/err")" = 1 ] || fail "tracker $bad: not one line: $(cat "$work/err")"
done

# 5. Calibration at the terminal: level and mark A while the cup is at x = -10, mark B at +10.
port=$(free_port)
{ for _ in $(seq 200); do echo "-10 0 0 0 0 0"; done; for _ in $(seq 300); do echo "10 0 0 0 0 0"; done; } >"$work/marks.motion"
start_fake --rate 100 --motion "$work/marks.motion" --seconds 30
{ sleep 0.8; echo; sleep 0.4; echo; sleep 2.0; echo; } |
  "$pourlab" calibrate "opentrack:$port" --measure 0.2 --json >"$work/cal.out" 2>"$work/err"
rc=$?
[ $rc = 0 ] || fail "calibrate exited $rc: $(cat "$work/err")"
cal=$XDG_CONFIG_HOME/pourlab/calibration-opentrack.json
grep -q '"format": "pourlab-calibration"' "$cal" || fail "no $cal written"
grep -q '"gain": 1' "$cal" || fail "20 cm between the marks in both frames should give gain 1: $(cat "$cal")"

# 6. Played headless by the stream (offscreen: no window), the calibration above in use.
port=$(free_port)
start_fake --rate 60 --seconds 60
"$pourlab" play catch --input "opentrack:$port" --display offscreen --frames 240 --json >"$work/play.json" 2>"$work/err"
rc=$?
[ $rc = 0 ] || [ $rc = 1 ] || fail "play --input opentrack exited $rc: $(cat "$work/err")"
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$work/play.json" "$1" 2>/dev/null; }
[ "$(field input)" = "opentrack:$port" ] || fail "play --json input: $(field input)"
# Paced by the stream in real time: 240 frames are 4 s, most of them stepped (2 steps each).
steps=$(field steps || echo 0)
[ "$steps" -gt 300 ] || fail "play --input opentrack ran $steps steps of 480"

[ $failures = 0 ] && echo "all opentrack command checks passed"
exit $((failures > 0))
