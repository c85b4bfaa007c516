"""Reading and writing pourlab replays (docs/replay-format.md) in plain Python, for
tools/replay-dump and tools/replay-edit. A sample is a tuple of six floats (x, y, z, theta,
phi, psi), then one float per control the header declares ("controls", in its order), or a
string (an invalid sample's message). Values are exact: a token decodes to the
very double the C++ writer wrote, and the writer emits repr(), which reads back exactly."""
import json
import struct

MASK = (1 << 64) - 1
BLOCK = 256


class ReplayError(Exception):
    pass


def fnv1a64(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & MASK
    return h


def _bits(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def _double(b):
    return struct.unpack("<d", struct.pack("<Q", b & MASK))[0]


def _value(token, col):
    """One column token; col = [b1, b0], the bits of the column's last two values."""
    if token == "=":
        b = col[0]
    elif token[0] == "~":
        b = col[0] + int(token[1:], 36)
    elif token[0] == "^":
        b = 2 * col[0] - col[1] + int(token[1:], 36)
    else:
        b = _bits(float(token))
    col[1], col[0] = col[0], b & MASK
    return _double(b)


def read(path):
    """Returns (header dict, list of samples); raises ReplayError naming the file and line."""
    data = open(path, "rb").read()
    lines = data.split(b"\n")
    # A signed recording's last line is its signature (docs/replay-format.md, "Signature"):
    # not a sample; checking it needs the installation's key, which pourlab replay does.
    if len(lines) >= 2 and lines[-2].startswith(b"signature "):
        data = data[: len(data) - len(lines[-2]) - 1]
        lines = lines[:-2] + [b""]
    if lines[-1] != b"" or not lines[0].startswith(b"pourlab-replay "):
        raise ReplayError(f"{path}: not a whole pourlab replay")
    if lines[0] != b"pourlab-replay 1":
        raise ReplayError(f"{path}: line 1: format version {lines[0][15:].decode()} is not 1")
    block = offset = 0
    for n, line in enumerate(lines[:-1], 1):
        if line.startswith(b"check "):
            if fnv1a64(data[block:offset]) != int(line.split()[2], 16):
                raise ReplayError(f"{path}: line {n}: checksum mismatch: the file is corrupt")
            block = offset + len(line) + 1
        offset += len(line) + 1
    header = json.loads(lines[1])
    # A recording of a task with controls carries their values after the pose (a replay
    # without "controls" has six tokens a line, as before).
    cols = [[0, 0] for _ in range(6 + len(header.get("controls", [])))]
    samples = []
    for n, line in enumerate(lines[3:-1], 4):
        text = line.decode()
        if text.startswith("check ") or text.startswith("pause ") or text.startswith("age "):
            continue  # a pause or a pose age (docs/replay-format.md) is no sample: no step ran in it
        if text.startswith("! "):
            samples.append(json.loads(text[2:]))
        else:
            tokens = text.split(" ")
            if len(tokens) != len(cols):
                raise ReplayError(f"{path}: line {n}: expected {len(cols)} values, found {len(tokens)}")
            samples.append(tuple(_value(t, c) for t, c in zip(tokens, cols)))
    return header, samples


def write(path, header, samples):
    """Writes a replay with every value as repr() (exact, readable, larger than pourlab's
    own encoding; `pourlab play --input replay:FILE --record OUT` re-encodes compactly)."""
    header = dict(header)
    header["samples"] = len(samples)
    header["steps"] = sum(1 for s in samples if not isinstance(s, str))
    out = bytearray(b"pourlab-replay 1\n" + json.dumps(header, separators=(",", ":")).encode() + b"\n")

    def seal(start, count):
        out.extend(f"check {count} {fnv1a64(out[start:]):016x}\n".encode())
        return len(out)

    start = seal(0, 0)
    for i, s in enumerate(samples, 1):
        if isinstance(s, str):
            out.extend(b"! " + json.dumps(s).encode() + b"\n")
        else:
            out.extend((" ".join(repr(float(v)) for v in s) + "\n").encode())
        if i % BLOCK == 0 or i == len(samples):
            start = seal(start, i)
    with open(path, "wb") as f:
        f.write(out)


def columns(header):
    """The names of a sample's values: the pose's six, then the declared controls'."""
    return ["x", "y", "z", "theta", "phi", "psi"] + [c["name"] for c in header.get("controls", [])]
