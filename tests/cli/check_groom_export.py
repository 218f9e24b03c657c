#!/usr/bin/env python3
"""An outside reader of a run's exports, written from the formats' specs, not
from hairlod's code: every hair/frame_NNNN.hair (Cem Yuksel's HAIR: 128-byte
header "HAIR", uint32 hair count, uint32 point count, uint32 arrays bitfield
[1 segments, 2 points, 4 thickness, 8 transparency, 16 colours], uint32
default segments, float default thickness, transparency, colour[3], char
info[88]; then the arrays present in that order) and hair.usda (USD's text
format: a BasisCurves prim with curveVertexCounts, widths and
points.timeSamples) must hold the same float32 points, bit for bit, as
frames.bin for the same frame, and the stage's metadata its frames' times.

usage: check_groom_export.py RUN_DIR      exit 0 when all agree, 1 otherwise
"""
import json
import os
import re
import struct
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def read_hair(path):
    data = open(path, "rb").read()
    if len(data) < 128 or data[:4] != b"HAIR":
        fail(path + ": no HAIR header")
    hairs, points, arrays, default_segments = struct.unpack_from("<4I", data, 4)
    offset = 128
    if arrays & 1:
        segments = struct.unpack_from("<%dH" % hairs, data, offset)
        offset += 2 * hairs
    else:
        segments = [default_segments] * hairs
    if sum(s + 1 for s in segments) != points:
        fail(path + ": segments do not add up to the points")
    if not arrays & 2:
        fail(path + ": no points")
    xyz = struct.unpack_from("<%df" % (3 * points), data, offset)
    offset += 12 * points
    offset += (4 if arrays & 4 else 0) * points + (4 if arrays & 8 else 0) * points + (12 if arrays & 16 else 0) * points
    if offset != len(data):
        fail(path + ": %d bytes, the header implies %d" % (len(data), offset))
    return [s + 1 for s in segments], xyz


def f32(text):
    return struct.unpack("<f", struct.pack("<f", float(text)))[0]


def read_usda(path):
    text = open(path).read()
    if not text.startswith("#usda 1.0"):
        fail(path + ": not a USD text layer")
    meta = dict(re.findall(r"^\s*(\w+) = ([^\n]+)$", text.split("def ", 1)[0], re.M))
    prim = re.search(r'def BasisCurves "(\w+)"', text)
    if not prim:
        fail(path + ": no BasisCurves prim")
    counts = [int(c) for c in re.search(r"int\[\] curveVertexCounts = \[([^\]]*)\]", text).group(1).split(",")]
    widths = re.search(r"float\[\] widths = \[([^\]]*)\]", text).group(1).split(",")
    uv = re.findall(r"\(([-0-9.e+]+), ([-0-9.e+]+)\)", re.search(r"texCoord2f\[\] primvars:groom_root_uv = \[([^\]]*)\]", text).group(1))
    block = re.search(r"point3f\[\] points\.timeSamples = \{(.*)\n    \}", text, re.S).group(1)
    samples = {}
    for code, body in re.findall(r"^\s*(\d+): \[(.*)\],$", block, re.M):
        samples[int(code)] = [f32(v) for v in re.findall(r"[-0-9.e+]+(?:e[-+]?\d+)?", body)]
    return meta, counts, widths, uv, samples


def main():
    run = sys.argv[1]
    index = json.load(open(os.path.join(run, "frames.json")))
    masses, strands = index["masses_per_strand"], index["strands"]
    n = masses * strands
    raw = open(os.path.join(run, "frames.bin"), "rb").read()
    frames = {}
    for f in index["frames"]:
        frames[f["index"]] = struct.unpack_from("<%df" % (3 * n), raw, f["offset_bytes"])
    hair_dir = os.path.join(run, "hair")
    checked = 0
    for name in sorted(os.listdir(hair_dir)):
        k = int(name[len("frame_"):-len(".hair")])
        counts, xyz = read_hair(os.path.join(hair_dir, name))
        if counts != [masses] * strands:
            fail(name + ": strands or their points differ from frames.json")
        if xyz != frames[k]:
            fail(name + ": points differ from frames.bin's frame %d" % k)
        checked += 1
    if checked != len(frames):
        fail("%d HAIR files for %d recorded frames" % (checked, len(frames)))
    meta, counts, widths, uv, samples = read_usda(os.path.join(run, "hair.usda"))
    if counts != [masses] * strands or len(widths) != n or len(uv) != strands:
        fail("hair.usda: counts, widths or root UVs do not match the strands")
    if meta.get("upAxis") != '"Y"' or float(meta.get("metersPerUnit", 0)) != 1:
        fail("hair.usda: not metres, +Y up")
    if int(meta["endTimeCode"]) != max(frames) or abs(float(meta["timeCodesPerSecond"]) * index["frame_s"] - 1) > 1e-12:
        fail("hair.usda: time codes do not match the frames' times")
    if sorted(samples) != sorted(frames):
        fail("hair.usda: time samples %s, recorded frames %s" % (sorted(samples)[:5], sorted(frames)[:5]))
    for k, xyz in samples.items():
        if tuple(xyz) != frames[k]:
            fail("hair.usda: time sample %d differs from frames.bin" % k)
    if not all(0 <= float(a) <= 1 and 0 <= float(b) <= 1 for a, b in uv):
        fail("hair.usda: a root UV outside [0, 1]")
    print("ok: %d HAIR files and %d USD time samples of %d strands x %d masses equal frames.bin bit for bit"
          % (checked, len(samples), strands, masses))


if __name__ == "__main__":
    main()
