#!/usr/bin/env python3
"""Issue 15's independent criterion: how many sharp-edge samples of INPUT a remesh OUTPUT keeps.

usage: sharp_edges_kept.py INPUT.obj OUTPUT.obj [--angle 35] [--tolerance 1e-4] [--min 0.99]

A sharp edge is an interior edge whose two faces' normals (cross product of the quad's
diagonals; polygon normals by Newell's formula otherwise) differ by more than --angle degrees.
Every sharp input edge is sampled at its two ends and its middle; a sample is kept when a sharp
output edge lies within --tolerance × the input's bounding-box diagonal. Prints the counts and
the fraction; exits 1 when the fraction is below --min. Standard library only, independent of
the C++ code.
"""
import argparse
import math
import sys
from collections import defaultdict


def read_obj(path):
    points, faces = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                points.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "f":
                faces.append([int(x.split("/")[0]) - 1 for x in t[1:]])
    return points, faces


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normal(points, face):
    if len(face) == 4:
        p = [points[i] for i in face]
        return cross(sub(p[2], p[0]), sub(p[3], p[1]))
    n = [0.0, 0.0, 0.0]
    for i, a in enumerate(face):
        p, q = points[a], points[face[(i + 1) % len(face)]]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return tuple(n)


def angle(a, b):
    c = cross(a, b)
    return math.degrees(math.atan2(math.sqrt(c[0] ** 2 + c[1] ** 2 + c[2] ** 2),
                                   a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))


def sharp_edges(points, faces, degrees):
    incident = defaultdict(list)
    for f, face in enumerate(faces):
        for i, a in enumerate(face):
            b = face[(i + 1) % len(face)]
            incident[(min(a, b), max(a, b))].append(f)
    normals = [normal(points, face) for face in faces]
    return [e for e, fs in incident.items()
            if len(fs) == 2 and angle(normals[fs[0]], normals[fs[1]]) > degrees]


def point_segment_distance(p, a, b):
    ab, ap = sub(b, a), sub(p, a)
    d = ab[0] ** 2 + ab[1] ** 2 + ab[2] ** 2
    t = 0.0 if d == 0 else max(0.0, min(1.0, (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / d))
    q = (a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2])
    return math.dist(p, q)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--angle", type=float, default=35.0)
    parser.add_argument("--tolerance", type=float, default=1e-4)
    parser.add_argument("--min", type=float, default=0.99)
    args = parser.parse_args()
    ip, if_ = read_obj(args.input)
    op, of = read_obj(args.output)
    lo = [min(p[k] for p in ip) for k in range(3)]
    hi = [max(p[k] for p in ip) for k in range(3)]
    tol = args.tolerance * math.dist(lo, hi)
    segments = [(op[a], op[b]) for a, b in sharp_edges(op, of, args.angle)]
    # A uniform grid of cells of the mean sharp output segment's length holds the segments.
    size = max(tol, sum(math.dist(a, b) for a, b in segments) / max(1, len(segments)))
    grid = defaultdict(list)
    for s, (a, b) in enumerate(segments):
        c0 = [int(math.floor((min(a[k], b[k]) - tol) / size)) for k in range(3)]
        c1 = [int(math.floor((max(a[k], b[k]) + tol) / size)) for k in range(3)]
        for x in range(c0[0], c1[0] + 1):
            for y in range(c0[1], c1[1] + 1):
                for z in range(c0[2], c1[2] + 1):
                    grid[(x, y, z)].append(s)
    samples = kept = 0
    for a, b in sharp_edges(ip, if_, args.angle):
        pa, pb = ip[a], ip[b]
        for p in (pa, pb, tuple((pa[k] + pb[k]) / 2 for k in range(3))):
            samples += 1
            cell = tuple(int(math.floor(p[k] / size)) for k in range(3))
            if any(point_segment_distance(p, *segments[s]) <= tol for s in grid.get(cell, ())):
                kept += 1
    fraction = kept / samples if samples else 1.0
    print(f"sharp input edges sampled: {samples}, kept: {kept} ({100 * fraction:.1f} %)")
    return 0 if fraction >= args.min else 1


if __name__ == "__main__":
    sys.exit(main())
