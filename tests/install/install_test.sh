#!/usr/bin/env bash
# install_test.sh BUILD SOURCE: `cmake --install` into a scratch root (DESTDIR), then, from a
# working directory outside both trees, with POURLAB_DATA unset and HOME a scratch folder:
#   * the layout of docs/install.md is there, and bin/pourlab holds no byte of SOURCE's path;
#   * the tree is moved elsewhere (the binary finds its data relative to itself), and there
#     `pourlab play catch` (a shipped exercise by name), `pourlab check` of a shipped task by
#     path, and `pourlab replay` of a stored replay (its task found under share/) all pass;
#   * the binary alone, without its data, exits 2 with one line naming where it looked and
#     POURLAB_DATA; with POURLAB_DATA it runs; a wrong POURLAB_DATA exits 2;
#   * when cpack and dpkg-deb are there: the .deb's fields (Depends from dpkg-shlibdeps and
#     the font, Section, Maintainer), and its unpacked tree checks a task the same way.
set -euo pipefail
build=$1 source=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }
mkdir -p "$scratch/work" "$scratch/home"
# Run $prefix/bin/pourlab far from both trees, with no data path or home of the caller's.
run() { (cd "$scratch/work" && env -u POURLAB_DATA -u POURLAB_RECORDS -u POURLAB_KEY_FILE -u XDG_CONFIG_HOME \
           -u XDG_DATA_HOME HOME="$scratch/home" "$@"); }

DESTDIR="$scratch/root" cmake --install "$build" --prefix /usr >"$scratch/install.log" ||
  fail "cmake --install failed: $(tail -3 "$scratch/install.log")"
prefix=$scratch/root/usr
for f in bin/pourlab bin/fake-isotrak bin/fake-opentrack share/pourlab/scripts/tasks/catch.lua share/pourlab/scripts/lib/scoring.lua \
         share/pourlab/assets/calibration/default.json share/pourlab/assets/calibration/opentrack.json share/pourlab/assets/meshes/cup64.obj \
         share/doc/pourlab/README.md share/doc/pourlab/docs/install.md share/doc/pourlab/scripts/README.md; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
[ ! -L "$prefix/share/pourlab/scripts" ] || fail "share/pourlab/scripts is the build tree's symlink, not a copy"
n=$(grep -c -a -F "$source" "$prefix/bin/pourlab" || true)
[ "$n" = 0 ] || fail "bin/pourlab contains the source path $source ($n lines)"

# Elsewhere than where it was installed: nothing may depend on the install path either.
mv "$prefix" "$scratch/moved"
prefix=$scratch/moved
pourlab=$prefix/bin/pourlab

rc=0
run "$pourlab" play catch --json >"$scratch/play.json" 2>"$scratch/play.err" || rc=$?
((rc == 0)) || fail "play catch exited $rc: $(cat "$scratch/play.err")"
grep -q '"task": "scripts/tasks/catch.lua"' "$scratch/play.json" || fail "play catch did not play the shipped task"

rc=0
run "$pourlab" check "$prefix/share/pourlab/scripts/tasks/pour_to_mark.lua" >"$scratch/check.out" 2>&1 || rc=$?
((rc == 0)) || fail "check pour_to_mark exited $rc: $(cat "$scratch/check.out")"

# A stored replay names its task as scripts/tasks/catch.lua: found under share/pourlab.
cp "$source/tests/replays/catch/good.replay" "$source/tests/replays/catch/good.expected.json" "$scratch/work/"
rc=0
run "$pourlab" replay good.replay --expected good.expected.json >"$scratch/replay.out" 2>&1 || rc=$?
((rc == 0)) || fail "replay of catch/good exited $rc: $(cat "$scratch/replay.out")"

# The binary without its data folder.
mkdir -p "$scratch/lone/bin"
cp "$pourlab" "$scratch/lone/bin/"
rc=0
run "$scratch/lone/bin/pourlab" check catch >/dev/null 2>"$scratch/lone.err" || rc=$?
((rc == 2)) || fail "without data: exit $rc, expected 2"
[ "$(wc -l <"$scratch/lone.err")" = 1 ] || fail "without data: not one line: $(cat "$scratch/lone.err")"
grep -q "POURLAB_DATA" "$scratch/lone.err" && grep -qF "$scratch/lone/share/pourlab" "$scratch/lone.err" ||
  fail "without data: the message names neither where it looked nor POURLAB_DATA: $(cat "$scratch/lone.err")"
rc=0
run env POURLAB_DATA="$prefix/share/pourlab" "$scratch/lone/bin/pourlab" check catch >/dev/null 2>&1 || rc=$?
((rc == 0)) || fail "POURLAB_DATA=$prefix/share/pourlab: check catch exited $rc"
rc=0
run env POURLAB_DATA="$scratch/work" "$pourlab" check catch >/dev/null 2>"$scratch/bad.err" || rc=$?
((rc == 2)) || fail "a POURLAB_DATA without scripts/: exit $rc, expected 2"

# The .deb, when this machine can pack and read one.
if ! command -v cpack >/dev/null || ! command -v dpkg-deb >/dev/null || ! command -v dpkg-shlibdeps >/dev/null; then
  echo "install test: cpack, dpkg-deb or dpkg-shlibdeps missing: the .deb is not checked (tools/setup installs them)" >&2
  exit 0
fi
(cd "$build" && cpack -G DEB -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1) || fail "cpack failed: $(tail -5 "$scratch/cpack.log")"
deb=$(ls "$scratch/pkg"/pourlab_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "cpack made no pourlab_*.deb: $(tail -5 "$scratch/cpack.log")"
dpkg-deb -I "$deb" >"$scratch/info"
for field in '^ Package: pourlab$' '^ Section: education$' '^ Maintainer: .*<.*@.*>' '^ Depends: .*libc6' \
             '^ Depends: .*fonts-dejavu-core' '^ Depends: .*libosmesa6' '^ Depends: .*liblua5\.4' '^ Depends: .*libsqlite3'; do
  grep -qE "$field" "$scratch/info" || fail "the .deb's control has no line like '$field': $(cat "$scratch/info")"
done
dpkg-deb -x "$deb" "$scratch/deb"
n=$(grep -c -a -F "$source" "$scratch/deb/usr/bin/pourlab" || true)
[ "$n" = 0 ] || fail "the .deb's bin/pourlab contains the source path"
rc=0
run "$scratch/deb/usr/bin/pourlab" check skim >"$scratch/deb.out" 2>&1 || rc=$?
((rc == 0)) || fail "the .deb's pourlab check skim exited $rc: $(cat "$scratch/deb.out")"
echo "install test: installed, moved, played, checked, replayed; $(basename "$deb") checked"
