#!/bin/sh
# pourlab play TASK --watch, headless (issue 16): a good save plays again and prints its result,
# a broken save prints its file:line: message and the watch goes on, the next good save plays
# again, and so does a save of a lib/ file; --watch-count ends it, and so does SIGTERM (exit 0 both ways, within seconds).
set -eu
bin=$1
dir=$(mktemp -d)
pid=
trap 'kill $pid 2>/dev/null || true; rm -rf "$dir"' EXIT  # no watch left running after a failure
fail() { echo "FAIL: $*" >&2; exit 1; }
task() {  # a task whose score says which save it is
  cat > "$dir/t.lua" <<LUA
local task = { title = "Watched", brief = "b", time_limit = 0.25 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = {0, 0, 0}, held = true } end
function task.score(scene) return { score = $1, passed = true, breakdown = {} } end
function task.demo(scene, t) return { x = 0, y = 0, z = 0 } end
return task
LUA
}
# Waits until FILE has at least N lines matching PATTERN (30 s at most: CI's two cores may
# be building or testing beside it).
# A file not made yet counts 0 (grep -c then prints nothing: `[` would call the empty count
# an illegal number and end the wait at once, before the watch had played).
count() { n=$(grep -c -- "$2" "$1" 2>/dev/null) || true; echo "${n:-0}"; }
await() {
  i=0
  while [ "$(count "$1" "$3")" -lt "$2" ]; do
    i=$((i + 1)); [ $i -lt 300 ] || fail "no $2 lines like '$3' in $1: $(cat "$1")"; sleep 0.1
  done
}

task 11
"$bin" play "$dir/t.lua" --watch --watch-count 3 --json > "$dir/out" 2> "$dir/err" &
pid=$!
await "$dir/out" 1 '"score":11'
printf 'local task = {\n  title = "Watched",\n  brief = \n' > "$dir/t.lua"   # a broken save
await "$dir/err" 1 "t.lua:[0-9]*:"
task 42
await "$dir/out" 2 '"state_hash"'
i=0; while kill -0 $pid 2>/dev/null; do i=$((i + 1)); [ $i -lt 100 ] || fail "--watch-count 3 did not end it"; sleep 0.1; done
wait $pid || fail "exit $? after --watch-count"
[ "$(grep -c '"state_hash"' "$dir/out")" -eq 2 ] || fail "not two results: $(cat "$dir/out")"
[ "$(grep -c '^{"error"' "$dir/out")" -eq 1 ] || fail "not one error between them: $(cat "$dir/out")"
sed -n 1p "$dir/out" | grep -q '"score":11' || fail "the first result is not the first save's"
sed -n 2p "$dir/out" | grep -q '^{"error":{"file":"[^"]*t.lua","line":[0-9]' || fail "the second line is not the broken save's error"
sed -n 3p "$dir/out" | grep -q '"score":42' || fail "the third line is not the good save's result"
grep -q 'saved: playing again' "$dir/err" || fail "no word of the save on stderr: $(cat "$dir/err")"

# A save of a lib/ file the task requires plays again too.
mkdir -p "$dir/s/tasks" "$dir/s/lib"
echo 'return { points = 5 }' > "$dir/s/lib/w.lua"
sed 's/score = 42/score = require("w").points/' "$dir/t.lua" > "$dir/s/tasks/t.lua"
"$bin" play "$dir/s/tasks/t.lua" --watch --watch-count 2 --json > "$dir/out3" 2> "$dir/err3" &
pid=$!
await "$dir/out3" 1 '"score":5'
echo 'return { points = 7 }' > "$dir/s/lib/w.lua"
await "$dir/out3" 1 '"score":7'
wait $pid || fail "exit $? after a lib save: $(cat "$dir/err3")"

# SIGTERM ends a watch without --watch-count at once, exit 0.
"$bin" play "$dir/t.lua" --watch > "$dir/out2" 2> "$dir/err2" &
pid=$!
await "$dir/out2" 1 'Watched'
kill -TERM $pid
i=0; while kill -0 $pid 2>/dev/null; do i=$((i + 1)); [ $i -lt 30 ] || fail "SIGTERM did not end the watch"; sleep 0.1; done
wait $pid || fail "exit $? after SIGTERM"
# The task's folder removed while watched: a message naming it, exit 1, at once.
mkdir "$dir/gone"
cp "$dir/t.lua" "$dir/gone/t.lua"
"$bin" play "$dir/gone/t.lua" --watch > "$dir/out4" 2> "$dir/err4" &
pid=$!
sleep 1
rm -rf "$dir/gone"
i=0; while kill -0 $pid 2>/dev/null; do i=$((i + 1)); [ $i -lt 30 ] || fail "a removed folder did not end the watch"; sleep 0.1; done
rc=0; wait $pid || rc=$?
[ $rc = 1 ] || fail "exit $rc when the watched folder went away (expected 1)"
grep -q "was removed or moved: nothing left to watch" "$dir/err4" || fail "no message for the removed folder: $(cat "$dir/err4")"
echo "watch: ok"
