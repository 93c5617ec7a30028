#!/usr/bin/env python3
"""Writes the alpha leaf-shape mask materials/leaf_mask.png (standard library only).

The leaf lies in the unit square of the billboard's uv, stem at v = 0, tip at v = 1. Its
outline is analytic: along the midrib s in [0, 1] (from the blade's base to its tip) the
half-width is
    w(s) = W * sin(pi * s) ** 0.75 * (1 - 0.35 * s)
(rounded base, pointed tip, widest below the middle), plus a short stem (petiole) of half-width
0.02 below the blade. Pixels are 4x4 supersampled, so edges are anti-aliased. The PNG is
grey + alpha with grey = alpha = coverage, so a reader may take either the first channel or A.

Usage: leafmask.py [-o materials/leaf_mask.png] [--size 256]
"""
import argparse
import math
import os
import struct
import zlib

BLADE_START, BLADE_END, HALF_WIDTH, STEM_HALF_WIDTH = 0.12, 0.97, 0.36, 0.02


def inside(u, v):
    x = u - 0.5
    if v < BLADE_START:  # the stem
        return 0.02 <= v and abs(x) <= STEM_HALF_WIDTH
    if v > BLADE_END:
        return False
    s = (v - BLADE_START) / (BLADE_END - BLADE_START)
    w = HALF_WIDTH * math.sin(math.pi * s) ** 0.75 * (1.0 - 0.35 * s)
    return abs(x) <= max(w, STEM_HALF_WIDTH if s < 0.05 else 0.0)


def mask(size, sub=4):
    rows = []
    for j in range(size):
        row = bytearray()
        for i in range(size):
            hits = 0
            for sj in range(sub):
                for si in range(sub):
                    u = (i + (si + 0.5) / sub) / size
                    v = 1.0 - (j + (sj + 0.5) / sub) / size  # image row 0 = top = tip
                    hits += inside(u, v)
            a = round(255 * hits / (sub * sub))
            row += bytes((a, a))
        rows.append(bytes(row))
    return rows


def write_png(path, size, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + r for r in rows)  # filter type 0 per row
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 4, 0, 0, 0))  # 8-bit grey+alpha
    png += chunk(b"tEXt", b"Software\x00iamatree tools/leafmask/leafmask.py")
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    tmp = path + ".tmp-%d" % os.getpid()
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)  # atomic: never a half-written mask


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", default=os.path.join(here, "..", "..", "materials", "leaf_mask.png"))
    ap.add_argument("--size", type=int, default=256)
    a = ap.parse_args()
    if not 8 <= a.size <= 4096:
        ap.error("--size must be in [8, 4096]")
    write_png(os.path.normpath(a.output), a.size, mask(a.size))
    print("wrote", os.path.normpath(a.output))


if __name__ == "__main__":
    main()
