#!/usr/bin/env python3
"""tests/layers: the build holds the layers (docs/architecture.md, "Layers").

For every part's sources, taken with their exact compile commands from the build's
compile_commands.json, the preprocessor must
  * find the part's own public header (so the probe's command is sound), and
  * fail with "No such file" on the public header of every part the part may not use
    (an engine part includes no game/ header; a part never one of a part above it), and
    on a private header of every other part.
And no source under engine/ or game/ includes by a relative or absolute path, which would
go around the include directories.

Usage: check_includes.py BUILD/compile_commands.json SOURCE_ROOT
"""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

# What each part may include, besides itself: the layers, lowest first. The view takes the
# tracker part for the gamepad's motion sensors (tracker/imu_fusion.hpp). The view links only
# game/task's input interface (task/input.hpp), not the task runtime.
ALLOWED = {
    "engine/core": [],
    "engine/geometry": ["core"],
    "engine/liquid": ["core", "geometry"],
    "engine/tracker": ["core", "geometry"],
    "engine/render": ["core", "geometry"],
    "engine/audio": ["core", "geometry", "liquid"],
    "game/script": ["core", "geometry", "liquid"],
    "game/scenes": ["core", "geometry", "liquid"],
    "game/task": ["core", "geometry", "liquid", "tracker", "script"],
    "game/view": ["core", "geometry", "liquid", "tracker", "render"],
    "game/app": ["core", "geometry", "liquid", "tracker", "render", "audio", "script", "scenes", "task", "view"],
}
# One public header of each part (what a part above it includes), the one every library of
# the part sees.
PUBLIC = {
    "core": "core/errors.hpp",
    "geometry": "geometry/geometry.hpp",
    "liquid": "liquid/liquid.hpp",
    "tracker": "tracker/tracker.hpp",
    "render": "render/render.hpp",
    "audio": "audio/audio.hpp",
    "script": "script/sandbox.hpp",
    "scenes": "scenes/scene.hpp",
    "task": "task/session.hpp",
    "view": "view/view.hpp",
    "app": "app/support_play.hpp",
}
# A part's own header that each of its libraries sees: one of these. game/task's libraries
# all see the PoseInput interface, but for pourlab_data_dir (where the data is), which
# sees only its own header.
OWN = {p: [h] for p, h in PUBLIC.items()}
OWN["task"] = ["task/input.hpp", "task/data_dir.hpp"]
# Private headers: no other part may include them (each must exist, or the check is empty).
PRIVATE = {
    "geometry": ["geometry/mesh_wall.hpp", "geometry/vessel.hpp"],
    "liquid": ["liquid/world_data.hpp", "liquid/random.hpp", "liquid/lip_flow.hpp"],
    "tracker": ["tracker/serial_line.hpp", "tracker/protocol.hpp"],
    "render": ["render/gl_api.hpp"],
    "audio": ["audio/biquad.hpp"],
    "script": ["script/sandbox_internal.hpp", "script/pattern_cost.hpp"],
    "scenes": ["scenes/scene_list.inc"],
    "task": ["task/task_script.hpp", "task/input_demo.hpp"],
    "view": ["view/window_input.hpp"],
    "app": ["app/commands.hpp"],
}
MISSING = re.compile(r"fatal error: .*: No such file or directory")


def part_dir_of(path, root):
    rel = os.path.relpath(path, root)
    for d in ALLOWED:
        if rel.startswith(d + "/"):
            return d
    return None


def probe_command(entry, probe):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    if os.path.basename(args[0]) in ("ccache", "sccache"):
        args = args[1:]
    out = [args[0]]
    skip = False
    for a in args[1:]:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or a == entry["file"]:
            continue
        out.append(a)
    return out + ["-E", "-o", os.devnull, probe]


def preprocess(cmd, cwd):
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    return r.returncode, r.stderr


def include_probe(entry, tmp, header):
    """Preprocesses '#include "header"' with the entry's compile command: (exit code, stderr)."""
    probe = os.path.join(tmp, "probe.cpp")
    with open(probe, "w") as f:
        f.write(f'#include "{header}"\n')
    return preprocess(probe_command(entry, probe), entry["directory"])


def main():
    db_path, root = sys.argv[1], os.path.realpath(sys.argv[2])
    failures = []
    folder = {d.split("/")[1]: d for d in ALLOWED}
    for p, headers in PRIVATE.items():
        for h in headers:
            if not os.path.exists(os.path.join(root, os.path.dirname(folder[p]), h)):
                failures.append(f"{h}: the sample private header is gone; name another in tests/layers/check_includes.py")

    # Distinct include settings per part (a part of two libraries has two).
    seen = {}
    for entry in json.load(open(db_path)):
        d = part_dir_of(os.path.realpath(os.path.join(entry["directory"], entry["file"])), root)
        if d is None:
            continue
        flags = tuple(a for a in shlex.split(entry.get("command", "")) or entry.get("arguments", [])
                      if a.startswith("-I") or a.startswith("-isystem") or a.startswith("-iquote"))
        seen.setdefault((d, flags), entry)
    parts_found = {d for d, _ in seen}
    for d in ALLOWED:
        if d not in parts_found:
            failures.append(f"{d}: no compile command in {db_path}")

    checks = 0
    with tempfile.TemporaryDirectory() as tmp:
        for (d, _), entry in sorted(seen.items(), key=lambda kv: kv[0][0]):
            own = d.split("/")[1]
            where = os.path.relpath(entry["file"], root)
            own_errors = []
            for header in OWN[own]:
                rc, err = include_probe(entry, tmp, header)
                checks += 1
                if rc == 0:
                    break
                own_errors.append(err)
            else:
                failures.append(f"{where}: none of its own {', '.join(OWN[own])} preprocesses:\n{own_errors[0]}")
            hidden = [PUBLIC[p] for p in PUBLIC if p != own and p not in ALLOWED[d]]
            hidden += [h for p, hs in PRIVATE.items() if p != own for h in hs]
            for header in hidden:
                rc, err = include_probe(entry, tmp, header)
                checks += 1
                if rc == 0:
                    failures.append(f"{where}: sees {header}, which {d} may not include")
                elif not MISSING.search(err):
                    failures.append(f"{where}: {header} failed for another reason than not found:\n{err}")

    relative = re.compile(r'^\s*#\s*include\s+"(\.\.?/|/)')
    for top in ("engine", "game"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in files:
                if not name.endswith((".cpp", ".hpp", ".inc", ".in")):
                    continue
                path = os.path.join(dirpath, name)
                for n, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
                    if relative.match(line):
                        failures.append(f"{os.path.relpath(path, root)}:{n}: includes by path, around the layers: {line.strip()}")

    for f in failures:
        print(f)
    print(f"layers: {checks} include probes over {len(seen)} compile settings of {len(parts_found)} parts; "
          f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
