#!/bin/sh
# records export: the xAPI statements of recorded attempts, checked with Learning Locker's
# validator (tests/records/node), and sent to a fake LRS on 127.0.0.1 that checks the request.
# Usage: xapi_test.sh POURLAB SOURCE_ROOT. Fails (never skips) without Node or the validator:
# tools/setup installs both.
set -eu
pourlab=$1
root=$2
node_dir=$root/tests/records/node
command -v node >/dev/null || { echo "node is missing: run tools/setup" >&2; exit 1; }
work=$(mktemp -d)
db=$work/records.sqlite
fail() { echo "FAIL: $*" >&2; exit 1; }

"$pourlab" play "$root/scripts/tasks/catch.lua" --trainee 'Zoë "O'\''Brien" <script>alert(1)</script>' --records "$db" >/dev/null || true
"$pourlab" play "$root/scripts/tasks/catch.lua" --trainee 'ana' --records "$db" --frames 60 >/dev/null || true
"$pourlab" play "$root/scripts/tasks/pour_to_mark.lua" --trainee 'ana' --records "$db" >/dev/null || true

"$pourlab" records --records "$db" export --xapi "$work/statements.json" --home-page https://school.example/lab
node "$node_dir/validate_xapi.js" "$work/statements.json"
n=$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).length)' "$work/statements.json")
[ "$n" = 3 ] || fail "expected 3 statements, got $n"
node -e '
const s = JSON.parse(require("fs").readFileSync(process.argv[1]));
const verbs = s.map((x) => x.verb.id.split("/").pop());
if (!verbs.includes("attempted")) throw new Error("the abandoned attempt is not \"attempted\": " + verbs);
if (s[0].actor.account.homePage !== "https://school.example/lab") throw new Error("homePage");
if (s[0].object.id !== "https://school.example/lab/exercises/catch") throw new Error("activity IRI " + s[0].object.id);
const names = s.map((x) => x.actor.account.name);
if (!names.includes("Zoë \"O'"'"'Brien\" <script>alert(1)</script>")) throw new Error("name not kept: " + names);
for (const x of s) if (x.result.score.scaled !== x.result.score.raw / 100) throw new Error("scaled");
' "$work/statements.json" || fail "statement contents"
"$pourlab" records --records "$db" export --trainee ana --xapi "$work/ana.json"
[ "$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).length)' "$work/ana.json")" = 2 ] \
  || fail "--trainee ana: expected 2 statements"

# The LRS path: the right credentials are taken (exit 0 both sides) ...
EXPECT_KEY=station-1 EXPECT_SECRET='s3cret:with colon' node "$node_dir/fake_lrs.js" "$work/port" > "$work/lrs.log" 2>&1 &
lrs=$!
for _ in $(seq 50); do [ -s "$work/port" ] && break; sleep 0.1; done
POURLAB_LRS_KEY=station-1 POURLAB_LRS_SECRET='s3cret:with colon' \
  "$pourlab" records --records "$db" export --lrs "http://127.0.0.1:$(cat "$work/port")/" || fail "export --lrs"
wait $lrs || { cat "$work/lrs.log" >&2; fail "the fake LRS found the request wrong"; }
grep -q "3 statements received, 0 problems" "$work/lrs.log" || fail "LRS log: $(cat "$work/lrs.log")"

# ... wrong ones are an LRS's 401: exit 2 and one line saying so.
rm -f "$work/port"
EXPECT_KEY=station-1 EXPECT_SECRET=right node "$node_dir/fake_lrs.js" "$work/port" > "$work/lrs2.log" 2>&1 &
lrs=$!
for _ in $(seq 50); do [ -s "$work/port" ] && break; sleep 0.1; done
set +e
POURLAB_LRS_KEY=station-1 POURLAB_LRS_SECRET=wrong \
  "$pourlab" records --records "$db" export --lrs "http://127.0.0.1:$(cat "$work/port")" 2> "$work/err"
code=$?
wait $lrs
set -e
[ "$code" = 2 ] || fail "wrong credentials: exit $code, expected 2"
grep -q "HTTP 401" "$work/err" || fail "wrong credentials: $(cat "$work/err")"
[ "$(wc -l < "$work/err")" = 1 ] || fail "the message is not one line"
# No credentials at all: refused before anything is sent.
env -u POURLAB_LRS_KEY "$pourlab" records --records "$db" export --lrs http://127.0.0.1:9 2> "$work/err" && fail "no key accepted"
grep -q POURLAB_LRS_KEY "$work/err" || fail "no key: $(cat "$work/err")"
rm -rf "$work"
echo "xapi: ok"
