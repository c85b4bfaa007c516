#!/usr/bin/env python3
"""pourlab report in headless Chromium (Debian's chromium; tools/setup installs it).

Records attempts (a trainee named with quotes and <script>, an abandoned attempt, an exercise
with a mark), writes the report with two attempts a page, and loads each kind of page --
the index, a trainee's first and second page, an attempt -- from the file system: its DOM must
hold the plots and the numbers of the records, no markup from a name, its screenshot must be a
real page (many colours, not blank), and the console must stay silent (the pages have no
script, so any console line is an error). Fails, never skips, when chromium is missing.
Usage: report_in_chromium.py POURLAB SOURCE_ROOT [KEEP_DIR]
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
NAME = "Zoë \"O'Brien\" <script>alert(1)</script>"


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def chromium(work, url, *extra):
    exe = shutil.which("chromium") or fail("chromium is missing: run tools/setup")
    profile = tempfile.mkdtemp(dir=work, prefix="profile-")  # a new empty profile each time
    r = subprocess.run([exe, *FLAGS, "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
                        *extra, url], capture_output=True, text=True, timeout=120)
    console = [l for l in r.stderr.splitlines() if ":CONSOLE(" in l]
    if console:
        fail(url + ": console messages: " + " | ".join(console[:5]))
    return r


def png_colours(path):
    """(width, height, distinct colours, share of non-white pixels) of an 8-bit RGB(A) PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6):
                fail(path + ": unexpected PNG type")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), w * bpp
    prev, colours, coloured, i = bytearray(stride), set(), 0, 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(0, stride, bpp * 4):  # every fourth pixel is plenty
            px = bytes(line[x:x + 3])
            colours.add(px)
            coloured += px != b"\xff\xff\xff"
        prev = line
    return w, h, len(colours), coloured / (h * w / 4)


def load(work, page, checks, shot_name):
    url = "file://" + page
    dom = chromium(work, url, "--dump-dom").stdout
    for what, ok in checks(dom):
        if not ok:
            fail(os.path.basename(page) + ": " + what)
    shot = os.path.join(work, shot_name)
    chromium(work, url, "--screenshot=" + shot, "--window-size=1000,1300", "--hide-scrollbars")
    w, h, colours, share = png_colours(shot)
    if colours < 8 or share < 0.02:
        fail(f"{shot}: looks blank ({colours} colours, {share:.1%} not white)")
    print(f"{os.path.basename(page)}: DOM ok, screenshot {w}x{h} with {colours} colours, {share:.0%} not white")
    return dom


def main():
    pourlab, root = sys.argv[1], sys.argv[2]
    work = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp(prefix="pourlab-report-")
    os.makedirs(work, exist_ok=True)
    db, out = os.path.join(work, "records.sqlite"), os.path.join(work, "site")
    tasks = os.path.join(root, "scripts", "tasks")
    for args in ([os.path.join(tasks, "catch.lua"), "--trainee", NAME],
                 [os.path.join(tasks, "pour_to_mark.lua"), "--trainee", NAME],
                 [os.path.join(tasks, "catch.lua"), "--trainee", NAME],
                 [os.path.join(tasks, "catch.lua"), "--trainee", "ana", "--frames", "90"]):
        subprocess.run([pourlab, "play", *args, "--records", db], capture_output=True, check=False, timeout=120)
    attempts = json.loads(subprocess.run([pourlab, "records", "--records", db, "--json"], capture_output=True,
                                         text=True, check=True).stdout)["attempts"]
    if len(attempts) != 4:
        fail(f"expected 4 recorded attempts, got {len(attempts)}")
    subprocess.run([pourlab, "report", "--records", db, "--out", out, "--page-size", "2"], check=True)

    escaped = "Zoë &quot;O'Brien&quot; &lt;script&gt;alert(1)&lt;/script&gt;"

    index = load(work, os.path.join(out, "index.html"), lambda d: [
        ("the trainees' links", len(re.findall(r'class="trainee"', d)) == 2),
        ("the name escaped", "&lt;script&gt;alert(1)&lt;/script&gt;" in d),
        ("no <script> element from the name", "<script" not in d.lower()),
        ("ana's count", re.search(r">ana</a></td><td class=\"num\">1<", d) is not None),
    ], "index.png")
    zoe = re.search(r'href="(trainee-[0-9a-f]{16}\.html)">Zoë', index).group(1)
    zoe_scores = [a for a in attempts if a["trainee"] == NAME]
    trainee = load(work, os.path.join(out, zoe), lambda d: [
        ("two progress plots (catch, pour_to_mark)", d.count('class="progress"') == 2),
        ("a point per catch attempt", len(re.findall(r"<circle", d)) == 3),
        ("the newest two attempts on page 1", d.count('class="num score"') == 2),
        ("the scores", all(f"{a['score']:.1f}" in d for a in zoe_scores[1:])),
        ("a link to page 2", zoe.replace(".html", "-2.html") in d),
        ("no <script> element from the name", "<script" not in d.lower()),
    ], "trainee.png")
    load(work, os.path.join(out, zoe.replace(".html", "-2.html")), lambda d: [
        ("the oldest attempt on page 2", d.count('class="num score"') == 1),
        ("its score", f"{zoe_scores[0]['score']:.1f}" in d),
    ], "trainee-2.png")
    pour = [a for a in attempts if a["task"].endswith("pour_to_mark.lua")][0]
    load(work, os.path.join(out, "attempt-" + pour["id"] + ".html"), lambda d: [
        ("the pour curve", 'class="pour-curve"' in d and re.search(r'class="pour-curve".*?<path fill="none"', d, re.S)),
        ("the tilt curve", 'class="tilt-curve"' in d),
        ("the mark", 'class="mark"' in d),
        ("the score", f"{pour['score']:.1f}" in d),
        ("the spill", f"{pour['ledger']['spilled']:.1f} cc" in d),
        ("the breakdown", d.count("<tr>", d.find('class="breakdown"')) >= 1 + len(pour["breakdown"])),
        ("the breakdown's items", all(b["what"] in d for b in pour["breakdown"])),
        ("the replay command", "pourlab replay" in d and pour["id"] + ".replay" in d),
        ("the name escaped", escaped.replace("'", "&#39;") in d or "&lt;script&gt;" in d),
    ], "attempt.png")
    print("report in chromium: ok (" + work + ")")


if __name__ == "__main__":
    main()
