#!/usr/bin/env python3
"""Round trip of `quadlayout run --export msh,inp,bdf`: read every exported file back with an
independent reader that Debian ships and compare it with what `run` wrote beside it.

    fem_roundtrip.py DIR [--thickness T]

The expected model comes from DIR/remeshed.obj (points and quads; the OBJ writer keeps
round-trip coordinates) and DIR/stats.json (layout_patches; boundary_loops of the input, which
the remesh keeps). The boundary node sets are also checked against the boundary computed here
from the OBJ faces (edges used by one face).

Readers: Gmsh's Python API (python3-gmsh) for .msh and .bdf; meshio (python3-meshio) for .inp
(Gmsh 4.8 does not read .inp). Neither Gmsh nor meshio reads Nastran's SET1 cards, so the
boundary sets of the .bdf are counted by a scan of its SET1 cards here (said in the output).
Coordinates must match within 1e-12 of the mesh's largest absolute coordinate (exactly for
.inp). Prints one line per format with the counts read, then PASSED; exits 1 on a mismatch.
"""
import argparse
import json
import os
import sys

import gmsh
import meshio


class Expected:
    def __init__(self, directory):
        self.points, self.quads = [], []
        with open(os.path.join(directory, "remeshed.obj")) as obj:
            for line in obj:
                words = line.split()
                if words and words[0] == "v":
                    self.points.append(tuple(float(w) for w in words[1:4]))
                elif words and words[0] == "f":
                    self.quads.append(tuple(int(w.split("/")[0]) for w in words[1:]))
        with open(os.path.join(directory, "stats.json")) as stats:
            figures = json.load(stats)
        self.patches = figures["layout_patches"]
        self.loops = figures["boundary_loops"]
        edges = {}
        for quad in self.quads:
            for a, b in zip(quad, quad[1:] + quad[:1]):
                key = (min(a, b), max(a, b))
                edges[key] = edges.get(key, 0) + 1
        self.boundary_nodes = {n for edge, uses in edges.items() if uses == 1 for n in edge}
        self.scale = max(max(abs(c) for c in p) for p in self.points)


failures = []


def check(label, condition, detail):
    if not condition:
        failures.append(f"{label}: {detail}")


def compare_points(label, expected, tags, coordinates, exact=False):
    """`coordinates[i]` belongs to node tag `tags[i]` (1-based = OBJ vertex number)."""
    check(label, len(tags) == len(expected.points),
          f"{len(tags)} nodes, expected {len(expected.points)}")
    worst = 0.0
    for tag, xyz in zip(tags, coordinates):
        if not 1 <= tag <= len(expected.points):
            check(label, False, f"node tag {tag} outside 1..{len(expected.points)}")
            return worst
        ref = expected.points[tag - 1]
        error = max(abs(a - b) for a, b in zip(xyz, ref))
        worst = max(worst, error)
        if exact:
            check(label, tuple(xyz) == ref, f"node {tag}: {tuple(xyz)} != {ref}")
    check(label, worst <= 1e-12 * expected.scale,
          f"coordinates differ by {worst:.3g} (> 1e-12 x {expected.scale:.6g})")
    return worst / expected.scale


def check_msh(directory, expected):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(os.path.join(directory, "remeshed.msh"))
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    coordinates = [tuple(xyz[3 * i:3 * i + 3]) for i in range(len(tags))]
    error = compare_points("msh", expected, [int(t) for t in tags], coordinates)
    quad_tags, quad_nodes = gmsh.model.mesh.getElementsByType(3)
    check("msh", len(quad_tags) == len(expected.quads),
          f"{len(quad_tags)} quads, expected {len(expected.quads)}")
    for i, tag in enumerate(quad_tags):
        nodes = tuple(int(n) for n in quad_nodes[4 * i:4 * i + 4])
        if nodes != expected.quads[int(tag) - 1]:
            check("msh", False, f"element {tag} has nodes {nodes}, expected "
                  f"{expected.quads[int(tag) - 1]}")
            break
    names = {(d, t): gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups()}
    patch_groups = [k for k, n in names.items() if k[0] == 2 and n.startswith("PATCH_")]
    loop_groups = [k for k, n in names.items() if k[0] == 1 and n.startswith("BOUNDARY_")]
    all_groups = [k for k, n in names.items() if k[0] == 2 and n == "ALL_ELEMENTS"]
    check("msh", len(patch_groups) == expected.patches,
          f"{len(patch_groups)} PATCH_ groups, expected {expected.patches}")
    check("msh", len(loop_groups) == expected.loops,
          f"{len(loop_groups)} BOUNDARY_ groups, expected {expected.loops}")
    check("msh", len(all_groups) == 1, "no ALL_ELEMENTS group")
    in_patches = 0
    for dim, tag in patch_groups:
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            in_patches += len(gmsh.model.mesh.getElementsByType(3, entity)[0])
    check("msh", in_patches == len(expected.quads),
          f"the PATCH_ groups hold {in_patches} quads, expected {len(expected.quads)}")
    boundary = set()
    for dim, tag in loop_groups:
        boundary.update(int(n) for n in gmsh.model.mesh.getNodesForPhysicalGroup(dim, tag)[0])
    check("msh", boundary == expected.boundary_nodes,
          f"BOUNDARY_ nodes {len(boundary)}, boundary of the OBJ {len(expected.boundary_nodes)}")
    gmsh.finalize()
    print(f"msh: gmsh {gmsh.GMSH_API_VERSION} read {len(tags)} nodes, {len(quad_tags)} quads, "
          f"{len(patch_groups)} PATCH_ element sets + {len(all_groups)} ALL_ELEMENTS, "
          f"{len(loop_groups)} BOUNDARY_ node sets ({len(boundary)} nodes); "
          f"coordinates within {error:.2g} x scale")


def check_bdf(directory, expected, thickness):
    path = os.path.join(directory, "remeshed.bdf")
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    coordinates = [tuple(xyz[3 * i:3 * i + 3]) for i in range(len(tags))]
    error = compare_points("bdf", expected, [int(t) for t in tags], coordinates)
    quad_tags, _ = gmsh.model.mesh.getElementsByType(3)
    check("bdf", len(quad_tags) == len(expected.quads),
          f"{len(quad_tags)} CQUAD4, expected {len(expected.quads)}")
    # Gmsh's BDF reader makes one surface per property id (PID): the patches' element sets.
    surfaces = gmsh.model.getEntities(2)
    check("bdf", len(surfaces) == expected.patches,
          f"{len(surfaces)} PIDs, expected {expected.patches}")
    gmsh.finalize()
    # SET1 cards (small field, "+" continuations): read by no Debian reader, scanned here.
    sets, current = {}, None
    with open(path) as bdf:
        for line in bdf:
            if line.startswith("SET1"):
                fields = [line[8 + 8 * i:16 + 8 * i].strip() for i in range(8)]
                current = int(fields[0])
                sets[current] = [f for f in fields[1:] if f]
            elif line.startswith("+") and current is not None:
                sets[current] += [f for f in (line[8 + 8 * i:16 + 8 * i].strip()
                                              for i in range(8)) if f]
            else:
                current = None
    loop_sets = {k: v for k, v in sets.items() if "THRU" not in v}
    boundary = {int(n) for v in loop_sets.values() for n in v}
    check("bdf", len(loop_sets) == expected.loops,
          f"{len(loop_sets)} boundary SET1, expected {expected.loops}")
    check("bdf", boundary == expected.boundary_nodes, "boundary SET1 grid points differ")
    check("bdf", ["1", "THRU", str(len(expected.quads))] in sets.values(),
          "no SET1 ALL_ELEMENTS 1 THRU n")
    if thickness:
        with open(path) as bdf:
            pshells = sum(1 for line in bdf if line.startswith("PSHELL"))
        check("bdf", pshells == expected.patches, f"{pshells} PSHELL, expected one per patch")
    print(f"bdf: gmsh {gmsh.GMSH_API_VERSION} read {len(tags)} GRID, {len(quad_tags)} CQUAD4, "
          f"{len(surfaces)} PIDs (PATCH_ element sets); SET1 scan: {len(loop_sets)} BOUNDARY_ "
          f"sets ({len(boundary)} grid points) + ALL_ELEMENTS; coordinates within "
          f"{error:.2g} x scale")


def check_inp(directory, expected, thickness):
    path = os.path.join(directory, "remeshed.inp")
    mesh = meshio.read(path)
    quads = [block for block in mesh.cells if block.type == "quad"]
    count = sum(len(block.data) for block in quads)
    check("inp", count == len(expected.quads) and len(mesh.cells) == len(quads),
          f"{count} quads in {len(mesh.cells)} blocks, expected {len(expected.quads)}")
    # meshio numbers points and cells from 0 in file order; the file lists nodes 1..N in order.
    error = compare_points("inp", expected, list(range(1, len(mesh.points) + 1)),
                           [tuple(p) for p in mesh.points], exact=True)
    if quads:
        connectivity = [tuple(int(n) + 1 for n in cell) for cell in quads[0].data]
        check("inp", connectivity == expected.quads, "element connectivity differs from the OBJ")
    patch_sets = [n for n in mesh.cell_sets if n.upper().startswith("PATCH_")]
    all_sets = [n for n in mesh.cell_sets if n.upper() == "ALL_ELEMENTS"]
    loop_sets = [n for n in mesh.point_sets if n.upper().startswith("BOUNDARY_")]
    check("inp", len(patch_sets) == expected.patches,
          f"{len(patch_sets)} PATCH_ element sets, expected {expected.patches}")
    check("inp", len(all_sets) == 1, "no ALL_ELEMENTS element set")
    in_patches = sum(sum(len(part) for part in mesh.cell_sets[n]) for n in patch_sets)
    check("inp", in_patches == len(expected.quads),
          f"the PATCH_ sets hold {in_patches} elements, expected {len(expected.quads)}")
    check("inp", len(loop_sets) == expected.loops,
          f"{len(loop_sets)} BOUNDARY_ node sets, expected {expected.loops}")
    boundary = {int(i) + 1 for n in loop_sets for i in mesh.point_sets[n]}
    check("inp", boundary == expected.boundary_nodes, "BOUNDARY_ nodes differ from the OBJ's")
    with open(path) as text:
        content = text.read().upper()
    check("inp", "*ELEMENT, TYPE=S4R" in content, "elements are not S4R")
    if thickness:
        check("inp", "*SHELL SECTION" in content and "PLACEHOLDER_MATERIAL" in content,
              "no *SHELL SECTION with the placeholder material")
    print(f"inp: meshio {meshio.__version__} read {len(mesh.points)} nodes, {count} S4R, "
          f"{len(patch_sets)} PATCH_ element sets + {len(all_sets)} ALL_ELEMENTS, "
          f"{len(loop_sets)} BOUNDARY_ node sets ({len(boundary)} nodes); coordinates within "
          f"{error:.2g} x scale (bit for bit)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("directory")
    parser.add_argument("--thickness", type=float, default=0.0)
    args = parser.parse_args()
    expected = Expected(args.directory)
    print(f"expected (remeshed.obj, stats.json): {len(expected.points)} nodes, "
          f"{len(expected.quads)} quads, {expected.patches} patches, {expected.loops} boundary "
          f"loops ({len(expected.boundary_nodes)} boundary nodes)")
    check_msh(args.directory, expected)
    check_bdf(args.directory, expected, args.thickness)
    check_inp(args.directory, expected, args.thickness)
    for failure in failures:
        print("FAIL", failure)
    print("PASSED" if not failures else f"FAILED ({len(failures)})")
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
