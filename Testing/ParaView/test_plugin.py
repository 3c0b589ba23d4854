"""The QuadLayout ParaView plugin: every proxy runs in pvpython and yields the C++ filters' arrays.

usage: pvpython test_plugin.py [--require-mesh] PLUGIN MESH [WORKDIR]

PLUGIN is the plugin library (QuadLayout.so), MESH a valid quad mesh (.obj) from the shared
folder, WORKDIR where the .off round trip is written (default: a temporary directory). Prints
"SKIPPED" when MESH is absent, or "FAILED" (exit 1) with --require-mesh (the build option
QUADLAYOUT_REQUIRE_SHARED_DATA), and "PASSED" at the end.
"""
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom; LoadPlugin adds proxies)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def fetch(proxy, port=0):
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy, idx=port)
    check(data is not None and data.IsA("vtkPolyData"),
        "%s port %d gives no polydata" % (proxy.GetXMLName(), port))
    return data


def field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    check(array is not None and array.GetNumberOfTuples() > 0, "field data %s missing" % name)
    return array.GetValue(0) if array.IsA("vtkStringArray") else array.GetTuple(0)[0]


def require(attributes, names, count, where):
    for name in names:
        array = attributes.GetAbstractArray(name)
        check(array is not None, "%s: no array %s" % (where, name))
        check(array.GetNumberOfTuples() == count, "%s: %s has %d tuples, expected %d"
            % (where, name, array.GetNumberOfTuples(), count))


def main(argv):
    require_mesh = "--require-mesh" in argv
    argv = [a for a in argv if a != "--require-mesh"]
    plugin, mesh_path = argv[1], argv[2]
    workdir = argv[3] if len(argv) > 3 else tempfile.mkdtemp(prefix="quadlayout-pv-")
    if not os.path.isfile(mesh_path):
        if require_mesh:
            print("FAILED: %s is absent and the shared data is required" % mesh_path)
            return 1
        print("SKIPPED: %s is absent (no shared folder)" % mesh_path)
        return 0
    LoadPlugin(plugin, remote=False, ns=globals())

    # Source: defaults as in vtkQuadMeshSource; every shape is a quad mesh.
    source = QuadMeshSource()
    check(source.Shape == "ShellPlate" and source.Resolution == 2, "source defaults")
    for shape in ["ShellPlate", "Cube", "Torus", "Grid", "GridWithHole"]:
        source.Shape = shape
        generated = fetch(source)
        check(generated.GetNumberOfCells() > 0, "Quad Mesh Source %s is empty" % shape)
    source.Shape = "ShellPlate"

    # Readers: .obj with its connectivity, and the .off round trip through the OFF writer.
    reader = QuadMeshOBJReader(FileName=mesh_path)
    mesh = fetch(reader)
    faces, points = mesh.GetNumberOfCells(), mesh.GetNumberOfPoints()
    check(faces > 0 and points > 0, "the OBJ reader read nothing")
    off_path = os.path.join(workdir, "roundtrip.off")
    SaveData(off_path, proxy=reader)
    check(os.path.isfile(off_path), "the OFF writer wrote nothing")
    off_reader = OpenDataFile(off_path)  # through the ReaderFactory hint
    check(off_reader is not None and off_reader.GetXMLName() == "QuadMeshOFFReader",
        "OpenDataFile(.off) does not pick the Quad Mesh OFF Reader")
    round_trip = fetch(off_reader)
    check((round_trip.GetNumberOfPoints(), round_trip.GetNumberOfCells()) == (points, faces),
        "the .off round trip changed the mesh")

    # Validator.
    validator = QuadMeshValidator(Input=off_reader)
    check(validator.RepairOrientation == 0 and validator.MaximumMessagesPerKind == 100,
        "validator defaults")
    validated = fetch(validator)
    check(field(validated, "IsValidQuadMesh") == 1, "%s is not a valid quad mesh" % mesh_path)
    require(validated.GetCellData(), ["QuadValidity"], faces, "validator")

    # Singularity extractor: three named output ports.
    extractor = SingularityExtractor(Input=validator)
    annotated = fetch(extractor, 0)
    require(annotated.GetPointData(), ["Valence", "IsBoundary", "IsSingular"], points,
        "extractor Mesh")
    require(annotated.GetCellData(), ["BaseComplexPatchId"], faces, "extractor Mesh")
    singularities = int(field(annotated, "NumberOfSingularities"))
    check(singularities > 0, "the test mesh should have singularities")
    check(fetch(extractor, 1).GetNumberOfPoints() == singularities, "Singularities port")
    separatrices = fetch(extractor, 2)
    check(separatrices.GetNumberOfCells() == int(field(annotated, "NumberOfSeparatrices")),
        "Separatrices port")
    require(separatrices.GetCellData(), ["SeparatrixId", "PortFrom", "PortTo", "EndKind",
        "Length"], separatrices.GetNumberOfCells(), "extractor Separatrices")

    # Port graph builder.
    builder = PortGraphBuilder(Input=extractor)
    check(builder.Epsilon == 0 and builder.ComputeConflictCounts == 1, "builder defaults")
    graph_mesh = fetch(builder, 0)
    edges = int(field(graph_mesh, "NumberOfGraphEdges"))
    graph = fetch(builder, 1)
    check(graph.GetNumberOfCells() == edges, "Port Graph port has one polyline per edge")
    require(graph.GetCellData(), ["EdgeId", "PortFrom", "PortTo", "BaseLength", "OffsetLength",
        "Side", "InBaseComplex", "IsDiagonal"], edges, "builder Port Graph")

    # Constrained matching: the mesh on Input, the graph on the named second input.
    matching = ConstrainedMatching(Input=OutputPort(builder, 0), Graph=OutputPort(builder, 1))
    check(matching.Alpha == 10 and matching.TimeLimit == 60, "matching defaults")
    check(matching.Strategy == "LEMON branch-and-bound", "matching default strategy")
    selection = fetch(matching)
    check(field(selection, "Status") == "Optimal", "matching status")
    objective, base = field(selection, "Objective"), field(selection, "BaseComplexObjective")
    check(objective <= base + 1e-9, "Objective %g > BaseComplexObjective %g" % (objective, base))
    require(selection.GetCellData(), ["EdgeId", "Weight", "PortFrom", "PortTo"],
        selection.GetNumberOfCells(), "matching")
    matching.Strategy = "CBC with lazy clique rows"
    cbc = fetch(matching)
    check(field(cbc, "Strategy") != field(selection, "Strategy"), "Strategy reaches the filter")
    check(abs(field(cbc, "Objective") - objective) < 1e-6, "CBC and LEMON agree on the optimum")

    # Remesher: three named outputs.
    remesher = QuadLayoutRemesher(Input=validator, Selection=matching)
    check(remesher.GridResolution == 9, "remesher default")
    remesher.SizingMode = "Uniform Grid (K x K)"  # the K x K grid, asked for explicitly
    remesher.GridResolution = 3
    remeshed = fetch(remesher, 0)
    layout_patches = int(field(remeshed, "NumberOfLayoutPatches"))
    check(remeshed.GetNumberOfCells() == layout_patches * 9, "patches x K^2 quads")
    require(remeshed.GetCellData(), ["PatchId"], remeshed.GetNumberOfCells(), "Remeshed")
    require(remeshed.GetPointData(), ["PatchUV"], remeshed.GetNumberOfPoints(), "Remeshed")
    arcs = fetch(remesher, 1)
    check(arcs.GetNumberOfCells() == int(field(remeshed, "NumberOfLayoutArcs")), "Layout Arcs")
    require(arcs.GetCellData(), ["ArcId", "FromNode", "ToNode", "LineId", "IsBoundary"],
        arcs.GetNumberOfCells(), "Layout Arcs")
    require(fetch(remesher, 2).GetCellData(), ["LayoutPatchId"], faces, "Labelled Input")

    # The finite-element writer through its WriterFactory hint (.inp: only QuadLayout's).
    inp_path = os.path.join(workdir, "remeshed.inp")
    SaveData(inp_path, proxy=remesher, ShellThickness=0.5)
    with open(inp_path) as inp:
        inp_text = inp.read()
    check("TYPE=S4R" in inp_text and "*SHELL SECTION" in inp_text
        and inp_text.count("*ELSET, ELSET=PATCH_") == layout_patches, "the FEM writer's .inp")

    # The whole chain in one filter agrees with the stages.
    whole = OptimalBaseComplex(Input=validator, SizingMode="Uniform Grid (K x K)", GridResolution=3)
    check(whole.Alpha == 10 and whole.Strategy == "LEMON branch-and-bound", "chain defaults")
    chained = fetch(whole, 0)
    check(chained.GetNumberOfCells() == remeshed.GetNumberOfCells(), "chain = stages (cells)")
    check(abs(field(chained, "Objective") - objective) < 1e-6, "chain = stages (objective)")
    check(fetch(whole, 1).GetNumberOfCells() == arcs.GetNumberOfCells(), "chain arcs")
    check(fetch(whole, 2).GetNumberOfCells() == selection.GetNumberOfCells(), "chain selection")

    print("%s: %d faces, %d singularities, %d graph edges, objective %g <= %g, %d layout patches"
        % (os.path.basename(mesh_path), faces, singularities, edges, objective, base,
            layout_patches))
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
