#!/usr/bin/env python3
"""Bad grooms from a good HAIR file, for the CLI tests: truncated, a byte too
many (counts that do not match the file's size), a NaN point, 0 strands, a
header claiming 10^9 strands and points; the same faults as USC-HairSalon
.data files (int32 count, per strand int32 n and n float32 xyz).

usage: make_bad_grooms.py OUT_DIR GOOD.hair"""
import os
import struct
import sys

out, good = sys.argv[1], open(sys.argv[2], "rb").read()
os.makedirs(out, exist_ok=True)


def put(name, data):
    open(os.path.join(out, name), "wb").write(data)


put("truncated.hair", good[:-7])
put("trailing.hair", good + b"\0")
put("nan.hair", good[:-8] + struct.pack("<f", float("nan")) + good[-4:])
put("zero_strands.hair", b"HAIR" + struct.pack("<4I", 0, 0, 3, 0) + bytes(112))
put("billion.hair", good[:4] + struct.pack("<2I", 10**9, 10**9) + good[12:])
hairs, points = struct.unpack_from("<2I", good, 4)
segments = struct.unpack_from("<%dH" % hairs, good, 128)
xyz = struct.unpack_from("<%df" % (3 * points), good, 128 + 2 * hairs)
usc, p = [struct.pack("<i", hairs)], 0
for s in segments:
    usc.append(struct.pack("<i", s + 1) + struct.pack("<%df" % (3 * (s + 1)), *xyz[3 * p:3 * (p + s + 1)]))
    p += s + 1
usc = b"".join(usc)
put("good.data", usc)
put("truncated.data", usc[:-5])
put("trailing.data", usc + bytes(4))
put("nan.data", usc[:8] + struct.pack("<f", float("nan")) + usc[12:])
put("zero_strands.data", struct.pack("<i", 0))
put("billion.data", struct.pack("<i", 10**9) + usc[4:])
put("not_a_groom.ply", b"ply\nformat ascii 1.0\nend_header\n")
