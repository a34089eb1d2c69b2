#!/usr/bin/env python3
"""Check the host example's frame (examples/host/main.cpp), read with the standard library only.

The scene, 256x192: a near red quad covers columns 0-72, a far blue quad columns 162-255 (both
the whole height), and a band of green splats between them in depth covers rows 46-146 across
the whole width. Where the mesh is nearer the splats must be hidden (pure red); elsewhere they
must show (green), over the background in the middle and over the blue quad on the right,
which shows above the band. Pixels near the quads' edges and the band's soft edge are left out.
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path} is not a PNG file")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour != 6 or interlace != 0:
        sys.exit(f"{path}: expected 8-bit RGBA, not interlaced (bit depth {depth}, colour type {colour})")
    raw, stride, bpp = zlib.decompress(idat), width * 4, 4
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, rows


def main():
    width, height, rows = read_png(sys.argv[1])
    if (width, height) != (256, 192):
        sys.exit(f"the frame is {width}x{height}, expected 256x192")
    band, above = range(64, 128), range(4, 30)
    regions = [  # name, columns, rows, test on (r, g, b), what it means
        ("left", range(4, 66), band, lambda r, g, b: r >= 250 and g <= 4 and b <= 4, "the near red mesh hides the splats"),
        ("middle", range(82, 150), band, lambda r, g, b: g >= 200 and r <= 4 and b <= 4, "the splats show over the background"),
        ("right", range(172, 252), band, lambda r, g, b: g >= 200 and r <= 4 and b <= 40, "the splats show in front of the far blue mesh"),
        ("right, above the band", range(172, 252), above, lambda r, g, b: b >= 250 and r <= 4 and g <= 4, "the far blue mesh shows where no splat is"),
        ("middle, above the band", range(82, 150), above, lambda r, g, b: r <= 4 and g <= 4 and b <= 4, "the background shows where no splat is"),
    ]
    failed = False
    for name, columns, rowRange, test, meaning in regions:
        bad = [(x, y) for y in rowRange for x in columns if not test(*rows[y][4 * x:4 * x + 3])]
        if bad:
            x, y = bad[0]
            print(f"{name}: {len(bad)} pixels break '{meaning}'; the first, ({x}, {y}), is {tuple(rows[y][4 * x:4 * x + 4])}")
            failed = True
        else:
            print(f"{name}: {meaning} ({len(columns) * len(rowRange)} pixels)")
    sys.exit(1 if failed else 0)


main()
