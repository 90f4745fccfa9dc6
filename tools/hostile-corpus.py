#!/usr/bin/env python3
"""Writes the committed files of tests/data/hostile/: small inputs that a hostile-input campaign
found Mensura accepting silently or explaining badly (docs/testing.md). What must exist only at
test time (FIFOs, symlinks, copies of sets, a trained model) is made by
tests/data/hostile/MakeFixtures.cmake instead.

Usage: tools/hostile-corpus.py [tests/data/hostile]
"""
import os
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..",
                                                           "tests", "data", "hostile")

CUBE_VERTICES = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                 (0, 1, 1)]
CUBE_TRIANGLES = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6),
                  (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def write(name, data):
    path = os.path.join(out, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def ply_header(encoding, vertices, faces, extra=""):
    return (f"ply\nformat {encoding} 1.0\nelement vertex {vertices}\nproperty float x\n"
            f"property float y\nproperty float z\n{extra}element face {faces}\n"
            "property list uchar int vertex_indices\nend_header\n")


def ascii_cube_data():
    lines = [f"{x} {y} {z}" for x, y, z in CUBE_VERTICES]
    lines += [f"3 {a} {b} {c}" for a, b, c in CUBE_TRIANGLES]
    return "\n".join(lines) + "\n"


def binary_cube_data(endian):
    data = b"".join(struct.pack(endian + "fff", *v) for v in CUBE_VERTICES)
    data += b"".join(struct.pack(endian + "Biii", 3, *t) for t in CUBE_TRIANGLES)
    return data


# PLY: a version other than 1.0, a property declared twice.
write("mesh/ply-version-2.ply",
      ply_header("ascii", 8, 12).replace("ascii 1.0", "ascii 2.0") + ascii_cube_data())
write("mesh/ply-duplicate-property.ply",
      ply_header("ascii", 8, 12, "property float x\n") +
      "".join(f"{x} {y} {z} 5\n" for x, y, z in CUBE_VERTICES) +
      "".join(f"3 {a} {b} {c}\n" for a, b, c in CUBE_TRIANGLES))
# PLY whose vertex count is lower than its data: 4 announced, 8 given.
write("mesh/ply-vertex-count-low-ascii.ply", ply_header("ascii", 4, 12) + ascii_cube_data())
write("mesh/ply-vertex-count-low-binary.ply",
      ply_header("binary_little_endian", 4, 12).encode() + binary_cube_data("<"))
# PLY whose header says little-endian over big-endian data.
write("mesh/ply-wrong-byte-order.ply",
      ply_header("binary_little_endian", 8, 12).encode() + binary_cube_data(">"))

# OBJ with the line endings of classic Mac OS (CR alone).
write("mesh/obj-cr-only.obj", "".join(f"v {x} {y} {z}\r" for x, y, z in CUBE_VERTICES) +
      "".join(f"f {a + 1} {b + 1} {c + 1}\r" for a, b, c in CUBE_TRIANGLES))

# OFF without its keyword (Geomview's OFF allows it) and OFF with a count past 64 bits.
off_body = "".join(f"{x} {y} {z}\n" for x, y, z in CUBE_VERTICES) + "".join(
    f"3 {a} {b} {c}\n" for a, b, c in CUBE_TRIANGLES)
write("mesh/off-no-keyword.off", "8 12 0\n" + off_body)
write("mesh/off-huge-count.off", "OFF\n8 99999999999999999999999 0\n" + off_body)


# STL: a binary count lower than its data; ASCII with garbage after the keywords.
def stl_triangle(a, b, c):
    corners = [CUBE_VERTICES[i] for i in (a, b, c)]
    return struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in corners) + \
        b"\0\0"


triangles = b"".join(stl_triangle(*t) for t in CUBE_TRIANGLES)
write("mesh/stl-binary-count-low.stl", b"binary cube".ljust(80, b" ") +
      struct.pack("<I", len(CUBE_TRIANGLES) - 1) + triangles)
facets = "".join(
    "  facet normal 0 0 0\n    outer banana\n" +
    "".join(f"      vertex {x} {y} {z} extra\n" for x, y, z in (CUBE_VERTICES[i] for i in t)) +
    "    endloop\n  endfacet nonsense\n" for t in CUBE_TRIANGLES)
write("mesh/stl-ascii-garbage-keywords.stl", "solid cube\n" + facets + "endsolid cube\n")

# CSVs for predict --csv: UTF-16, a NUL byte, ';' separators, no header, another
# population's columns, subject ids that collide as file names or are no names at all.
rows = [("a/b", 1755), ("a_b", 1650), (".", 1700), ("..", 1720), ("", 1690), ("A_B", 1600)]
header = "subjectid,stature\n"
write("csv/utf16.csv", (header + "1,1755\n").encode("utf-16"))
write("csv/nul-byte.csv", header + "1,17\x0055\n")
write("csv/semicolons.csv", "subjectid;stature\n1;1755\n")
write("csv/no-header.csv", "1,1755\n2,1650\n")
write("csv/other-population.csv", "id,height_cm,weight_kg\n1,175.5,70\n")
write("csv/colliding-ids.csv", header + "".join(f"{i},{s}\n" for i, s in rows))

# The hostile MakeHuman targets (an offset that overflows a float, a gzip bomb) are made by
# tests/app/HostileFixtures.cmake at test time, beside the shared MakeHuman data they shadow.
