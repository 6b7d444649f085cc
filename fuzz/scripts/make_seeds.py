#!/usr/bin/env python3
"""Builds fuzz/seeds/<target>/ (committed, small) and fuzz/corpus/<target>/ (the starting corpora) from the project's test data (run from the repository root).

triangulate, reconstruct: point sets (Delaunator's fixtures, the crust fixture, the .poly files'
vertices) as raw f64 coordinates (tag byte 255 then 8 little-endian bytes), at most 300 points.
parsers: the real .poly files (selector byte 2 and 6: without and with a companion .node), their
vertex sections as .node files (selector 0), the crust fixture as an x y file (selector 3), and a
few .ele files (selector 1). refine, optimize, structured, fem: small hand-made PSLGs in the byte
layout of fuzz/src/lib.rs (`pslg`).
"""
import glob, json, os, struct, sys

root = os.getcwd()
out = os.path.join(root, "fuzz", "seeds")
delaunator = os.path.join(root, "tests", "fixtures", "delaunator")
MAX_SEED = 4000  # bytes per seed: the seeds stay a few KB


corpus = os.path.join(root, "fuzz", "corpus")


def write(target, name, data):
    """Into fuzz/corpus/<target>/ (not committed) whole, and into fuzz/seeds/<target>/ (committed)
    when small: the parsers' large real files go only into the corpus."""
    for base, keep in ((corpus, True), (out, len(data) <= 12000 or target != "parsers")):
        if not keep:
            continue
        d = os.path.join(base, target)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, name), "wb") as f:
            f.write(data[:MAX_SEED] if target != "parsers" else data)


def raw_points(points, limit=300):
    b = bytearray()
    for x, y in points[:limit]:
        for v in (x, y):
            b.append(255)
            b += struct.pack("<d", float(v))
    return bytes(b)


point_sets = {}
for path in sorted(glob.glob(os.path.join(delaunator, "*.json"))):
    pts = json.load(open(path))
    point_sets[os.path.basename(path)[:-5]] = pts
fixture = os.path.join(root, "crates/crustmesh/tests/fixtures/crust-flat-triangle.txt")
xy = [tuple(map(float, l.split())) for l in open(fixture) if l.strip() and not l.startswith("#")]
point_sets["crust-flat-triangle"] = xy
polys = sorted(glob.glob(os.path.join(root, "target/bench-poly/*.poly")))


def poly_vertices(text):
    lines = [l.split("#")[0].split() for l in text.splitlines()]
    lines = [l for l in lines if l]
    n = int(lines[0][0])
    return [(float(l[1]), float(l[2])) for l in lines[1 : 1 + n]]


for p in polys:
    point_sets[os.path.basename(p)[:-5]] = poly_vertices(open(p).read())

for name, pts in point_sets.items():
    # Keep the seeds small: at most 300 points, and seeds of at most MAX_SEED bytes (about 330 coordinates).
    body = raw_points(pts, 300)
    write("triangulate", name, bytes([0, 2]) + body)  # scale 1, margin 1/4
    write("reconstruct", name, bytes([0]) + body)

# parsers
for p in polys:
    text = open(p, "rb").read()
    base = os.path.basename(p)[:-5]
    write("parsers", base + ".poly", b"\x02" + text)
    # the vertex section as a .node file
    lines = text.decode().splitlines()
    data = [l for l in lines if l.split("#")[0].split()]
    n = int(data[0].split()[0])
    write("parsers", base + ".node", b"\x00" + ("\n".join(data[: n + 1]) + "\n").encode())
write("parsers", "crust.xy", b"\x03" + open(fixture, "rb").read())
write("parsers", "square.node", b"\x00" + b"# a square\n4 2 1 1\n1 0 0 0.5 1\n2 1 0 0.5 1\n3 1 1 0.5 0\n4 0 1 0.5 2\n")
write("parsers", "square.ele", bytes([1 | 4 | 8]) + b"2 3 1\n1 1 2 3 7.5\n2 1 3 4 -1\n")
write("parsers", "square0.ele", bytes([1 | 16]) + b"2 3\n0 0 1 2\n1 0 2 3\n")
# headers with attribute counts near usize::MAX (found: `3 + n_attr` overflowed; tests/regressions.rs)
write("parsers", "node-attr-overflow", b"\x00" + b"1 2 18446744073709551615 0\n0 0 0\n")
write("parsers", "ele-attr-overflow", b"\x01" + b"1 3 18446744073709551615\n0 0 1 2\n")
write("parsers", "companion.poly", bytes([6]) + b"0 2 1 1\n4 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n1\n1 0.5 0.5\n1\n1 0.2 0.2 3 0.01\n")

# meshing targets: the pslg() byte layout (after the target's own header bytes)
square = bytes([1, 4]) + bytes([8, 8, 18, 8, 18, 18, 8, 18])  # mode 1 (ring), n = 3 + 1 = 4 vertices
star_hole = bytes([3, 9]) + bytes(b % 32 for b in [8, 8, 20, 9, 23, 17, 15, 23, 6, 16, 10, 12, 21, 13, 11, 20, 17, 5, 22, 22, 14, 7]) + bytes([2, 0])
graph = bytes([0, 5]) + bytes([8, 8, 20, 8, 14, 18, 11, 12, 17, 12, 14, 9, 9]) + bytes([5, 0, 1, 1, 2, 2, 0, 3, 4, 4, 5])
tail = bytes([0, 1, 1, 1])  # no extras, no hole seed, no region
for name, body in {"square": square, "star-hole": star_hole, "graph": graph}.items():
    write("refine", name, bytes([0, 0, 170, 0, 0]) + body + tail)  # scale 1, all four functions, 20 degrees
    write("optimize", name, bytes([0, 1, 170, 1, 0]) + body + tail)
    write("structured", name, bytes([0, 2, 30]) + body + tail)
    write("fem", name, bytes([0, 0]) + bytes([8] * 12) + bytes([50, 128, 5, 0]) + body + tail)
write("optimize", "arrays", bytes([0, 0, 1, 8, 8, 18, 8, 8, 18, 1, 0, 1, 2, 0]))

# space: the header bytes (scale, theta, normal angle, hole bound), then points in 3D as raw f64
# coordinates: the first samples of the two scans, and a sphere-like spiral.
def raw_points3d(points, limit=80):
    b = bytearray()
    for p in points[:limit]:
        for v in p:
            b.append(255)
            b += struct.pack("<d", float(v))
    return bytes(b)


scans = os.path.join(root, "web", "data", "points3d")
for name in ("bunny", "horse"):
    path = os.path.join(scans, name + ".xyz")
    if os.path.exists(path):
        pts = [tuple(map(float, l.split())) for l in open(path) if l.strip()]
        write("space", name + "-80", bytes([0, 64, 160, 4]) + raw_points3d(pts[::60]))
        text = "\n".join(l.rstrip() for l in open(path).read().splitlines()[:40]) + "\n"
        write("parsers3d", name + "-40.xyz", b"\x00" + text.encode())
import math
spiral = []
for i in range(60):
    z = 1 - (2 * i + 1) / 60
    r = math.sqrt(1 - z * z)
    phi = i * math.pi * (3 - math.sqrt(5))
    spiral.append((r * math.cos(phi), r * math.sin(phi), z))
write("space", "sphere-60", bytes([0, 64, 160, 4]) + raw_points3d(spiral))
write("space", "grid", bytes([0, 30, 200, 0]) + bytes([(7 * i) % 24 for i in range(240)]))

# parsers3d: one small file per reader (selector byte 0 xyz, 1 off, 2 obj, 3 ply)
write("parsers3d", "tetra.off", b"\x01" + b"OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
write("parsers3d", "tetra.obj", b"\x02" + b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4/1 3\nf -3 -2 -1\n")
header = "ply\nformat {} 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
write("parsers3d", "tri-ascii.ply", b"\x03" + header.format("ascii").encode() + b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
body = b"".join(struct.pack("<fff", *p) for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]) + struct.pack("<B3i", 3, 0, 1, 2)
write("parsers3d", "tri-binary.ply", b"\x03" + header.format("binary_little_endian").encode() + body)

# polyhedron: the three test domains untouched and with a few mutations (first byte: 0 cube,
# 1 octahedron, 2 icosphere, 3 the tetrahedral-mesh readers on the rest as text)
for k, name in enumerate(["cube", "octahedron", "icosphere"]):
    write("polyhedron", name, bytes([k, 0]))
    write("polyhedron", name + "-mutated", bytes([k, 3, 0, 5, 2, 2, 7, 1, 4, 9, 5, 3, 1]))
medit = b"MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTriangles\n1\n1 2 3 1\nTetrahedra\n1\n1 2 3 4 1\nEnd\n"
write("polyhedron", "tetra.mesh", b"\x03" + medit)
write("polyhedron", "tetra.node", b"\x03" + b"4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n")
write("polyhedron", "tetra.ele", b"\x03" + b"1 4 0\n1 1 2 3 4\n")
