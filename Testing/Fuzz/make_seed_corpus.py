#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets from the team's shared meshes, cut down.

    make_seed_corpus.py SHARED_DIR OUT_DIR [--faces N]

For every OBJ of SHARED_DIR/data/real, data/real/bad and data/quadriflow it takes up to two
connected pieces of at most N faces (default 200; grown face by face across shared edges from
the first face and from the middle one), renumbers their vertices and writes them into
OUT_DIR/off (OFF, also the seeds of the pipeline target), OUT_DIR/obj (OBJ with texture and
normal indices, groups and a line continuation, so that those paths are seeded too) and
OUT_DIR/validator (the binary polygon soup of FuzzValidator.cxx). A few header variants of OFF
(NOFF, C OFF, STOFF, 4OFF, nOFF) come from the smallest piece. Standard library only; nothing is
written into the source tree.
"""
import argparse
import os
import struct
import sys
from collections import deque


def read_obj(path):
    points, faces = [], []
    with open(path, "rb") as f:
        for raw in f:
            parts = raw.split(b"#", 1)[0].split()
            if not parts:
                continue
            if parts[0] == b"v" and len(parts) >= 4:
                try:
                    points.append(tuple(float(x) for x in parts[1:4]))
                except ValueError:
                    points.append((0.0, 0.0, 0.0))
            elif parts[0] == b"f":
                face = []
                for element in parts[1:]:
                    try:
                        i = int(element.split(b"/")[0])
                    except ValueError:
                        continue
                    face.append(i - 1 if i > 0 else len(points) + i)
                if len(face) >= 3:
                    faces.append(face)
    return points, faces


def piece(points, faces, start, limit):
    """Up to `limit` faces grown breadth-first from `start` across shared edges, renumbered."""
    by_edge = {}
    for f, face in enumerate(faces):
        for a, b in zip(face, face[1:] + face[:1]):
            by_edge.setdefault(frozenset((a, b)), []).append(f)
    chosen, seen, queue = [], {start}, deque([start])
    while queue and len(chosen) < limit:
        f = queue.popleft()
        chosen.append(f)
        face = faces[f]
        for a, b in zip(face, face[1:] + face[:1]):
            for g in by_edge.get(frozenset((a, b)), []):
                if g not in seen:
                    seen.add(g)
                    queue.append(g)
    renumber = {}
    new_faces = []
    for f in sorted(chosen):
        new_faces.append([renumber.setdefault(v, len(renumber)) for v in faces[f]])
    new_points = [None] * len(renumber)
    for old, new in renumber.items():
        new_points[new] = points[old] if 0 <= old < len(points) else (0.0, 0.0, 0.0)
    return new_points, new_faces


def fmt(x):
    return "%.6g" % x


def write_off(path, points, faces, header="OFF", extra=lambda i: ""):
    with open(path, "w") as out:
        out.write("%s\n%d %d 0\n" % (header, len(points), len(faces)))
        for i, p in enumerate(points):
            out.write(" ".join(fmt(x) for x in p) + extra(i) + "\n")
        for face in faces:
            out.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_obj(path, points, faces):
    with open(path, "w") as out:
        out.write("# seed\nmtllib seed.mtl\no seed\n")
        for p in points:
            out.write("v %s\n" % " ".join(fmt(x) for x in p))
        out.write("vt 0 0\nvt 1 0\nvn 0 0 1\ng part\nusemtl m\ns 1\n")
        for k, face in enumerate(faces):
            forms = ["%d", "%d/1", "%d//1", "%d/2/1"]
            elements = [forms[(k + j) % 4] % (v + 1) for j, v in enumerate(face)]
            if k == 0 and len(elements) > 2:
                out.write("f %s \\\n  %s\n" % (" ".join(elements[:2]), " ".join(elements[2:])))
            else:
                out.write("f %s\n" % " ".join(elements))


def write_soup(path, points, faces, flags):
    """The binary polygon soup of FuzzValidator.cxx (coordinates scaled to fit int16 / 64)."""
    span = max([abs(x) for p in points for x in p] + [1e-9])
    scale = 400.0 / span
    data = bytearray([flags]) + struct.pack("<H", len(points))
    for p in points:
        data += struct.pack("<3h", *(max(-32767, min(32766, round(x * scale * 64))) for x in p))
    for face in faces:
        data.append(len(face) % 16)
        data += struct.pack("<%dH" % len(face), *(v + 2 for v in face))
    with open(path, "wb") as out:
        out.write(data)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("shared")
    parser.add_argument("out")
    parser.add_argument("--faces", type=int, default=200)
    args = parser.parse_args()
    folders = [os.path.join(args.shared, "data", d) for d in ("real", "real/bad", "quadriflow")]
    meshes = [os.path.join(d, f) for d in folders if os.path.isdir(d)
              for f in sorted(os.listdir(d)) if f.endswith(".obj")]
    if not meshes:
        sys.exit("make_seed_corpus.py: no meshes under %s/data" % args.shared)
    for kind in ("off", "obj", "validator"):
        os.makedirs(os.path.join(args.out, kind), exist_ok=True)
    smallest = None
    for mesh in meshes:
        points, faces = read_obj(mesh)
        if not faces:
            continue
        name = os.path.splitext(os.path.basename(mesh))[0]
        if "/bad/" in mesh.replace(os.sep, "/"):
            name = "bad_" + name
        for start in sorted({0, len(faces) // 2}):
            p, f = piece(points, faces, start, args.faces)
            base = "%s_%d" % (name, start)
            write_off(os.path.join(args.out, "off", base + ".off"), p, f)
            write_obj(os.path.join(args.out, "obj", base + ".obj"), p, f)
            write_soup(os.path.join(args.out, "validator", base + ".bin"), p, f, start % 8)
            if smallest is None or len(f) < len(smallest[1]):
                smallest = (p, f)
    p, f = smallest
    off = os.path.join(args.out, "off")
    write_off(os.path.join(off, "variant_noff.off"), p, f, "NOFF", lambda i: " 0 0 1")
    write_off(os.path.join(off, "variant_coff.off"), p, f, "C OFF", lambda i: " 1 0.5 0 1")
    write_off(os.path.join(off, "variant_stoff.off"), p, f, "ST OFF", lambda i: " 0.5 0.5")
    write_off(os.path.join(off, "variant_4off.off"), p, f, "4OFF", lambda i: " 1")
    write_off(os.path.join(off, "variant_noff3.off"), p, f, "nOFF 3")
    count = sum(len(os.listdir(os.path.join(args.out, k))) for k in ("off", "obj", "validator"))
    print("make_seed_corpus.py: %d seeds from %d meshes in %s" % (count, len(meshes), args.out))


if __name__ == "__main__":
    main()
