"""The wrapped QuadLayout modules run the stage chain and annotate it as the C++ filters do.

usage: TestPipeline.py [MESH]

Without MESH: vtkQuadMeshSource (the default input) -> vtkQuadMeshValidator ->
vtkSingularityExtractor -> vtkPortGraphBuilder -> vtkConstrainedMatching -> vtkQuadLayoutRemesher.
With MESH: the same chain behind vtkQuadMeshReader; exits with 77 (ctest's SKIP_RETURN_CODE)
when the file is absent, e.g. without the team's shared folder.
"""
import os
import sys

import quadlayout
from vtkmodules.vtkCommonDataModel import vtkPolyData

SKIP = 77


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def field(data, name):
    """The first value of field array `name` (string arrays give strings)."""
    array = data.GetFieldData().GetAbstractArray(name)
    check(array is not None, "field data %s missing" % name)
    check(array.GetNumberOfTuples() >= 1, "field data %s is empty" % name)
    return array.GetValue(0) if array.IsA("vtkStringArray") else array.GetTuple(0)[0]


def require_arrays(attributes, names, count, where):
    for name in names:
        array = attributes.GetAbstractArray(name)
        check(array is not None, "%s: array %s missing" % (where, name))
        check(array.GetNumberOfTuples() == count,
            "%s: %s has %d tuples, expected %d" % (where, name, array.GetNumberOfTuples(), count))


def update(algorithm, name):
    check(algorithm.GetExecutive().Update() == 1, "%s failed" % name)


def run_chain(source, label):
    validator = quadlayout.vtkQuadMeshValidator()
    validator.SetInputConnection(source.GetOutputPort())
    update(validator, "vtkQuadMeshValidator")
    mesh = validator.GetOutput()
    check(validator.GetIsValid() and field(mesh, "IsValidQuadMesh") == 1,
        "%s is not a valid quad mesh" % label)
    require_arrays(mesh.GetCellData(), ["QuadValidity"], mesh.GetNumberOfCells(), "validator")
    faces, points = mesh.GetNumberOfCells(), mesh.GetNumberOfPoints()
    check(faces > 0, "%s: no faces" % label)

    extractor = quadlayout.vtkSingularityExtractor()
    extractor.SetInputConnection(validator.GetOutputPort())
    update(extractor, "vtkSingularityExtractor")
    annotated = extractor.GetOutput(0)
    singular = extractor.GetSingularitiesOutput()
    separatrices = extractor.GetSeparatricesOutput()
    check(extractor.GetNumberOfOutputPorts() == 3, "the extractor has 3 outputs")
    require_arrays(annotated.GetPointData(), ["Valence", "IsBoundary", "IsSingular"], points,
        "extractor port 0")
    require_arrays(annotated.GetCellData(), ["BaseComplexPatchId"], faces, "extractor port 0")
    is_singular = annotated.GetPointData().GetArray("IsSingular")
    singularities = int(field(annotated, "NumberOfSingularities"))
    check(sum(int(is_singular.GetValue(i)) for i in range(points)) == singularities,
        "IsSingular disagrees with NumberOfSingularities")
    check(singular.GetNumberOfPoints() == singularities, "port 1 holds every singular vertex")
    require_arrays(singular.GetPointData(), ["PointId", "Valence", "IsBoundary"], singularities,
        "extractor port 1")
    separatrix_count = int(field(annotated, "NumberOfSeparatrices"))
    check(separatrices.GetNumberOfCells() == separatrix_count, "port 2 holds every separatrix")
    require_arrays(separatrices.GetCellData(),
        ["SeparatrixId", "PortFrom", "PortTo", "EndKind", "Length"], separatrix_count,
        "extractor port 2")
    patch_ids = annotated.GetCellData().GetArray("BaseComplexPatchId")
    patches = {patch_ids.GetValue(i) for i in range(faces)} - {-1}
    check(len(patches) == int(field(annotated, "NumberOfBaseComplexPatches")),
        "BaseComplexPatchId disagrees with NumberOfBaseComplexPatches")

    builder = quadlayout.vtkPortGraphBuilder()
    builder.SetInputConnection(extractor.GetOutputPort(0))
    update(builder, "vtkPortGraphBuilder")
    graph = builder.GetGraphOutput()
    edges = int(field(builder.GetOutput(), "NumberOfGraphEdges"))
    check(graph.GetNumberOfCells() == edges, "the graph output has one polyline per edge")
    require_arrays(graph.GetCellData(), ["EdgeId", "PortFrom", "PortTo", "BaseLength",
        "OffsetLength", "Side", "InBaseComplex", "IsDiagonal"], edges, "builder port 1")
    check(int(field(builder.GetOutput(), "NumberOfBaseComplexEdges")) <= edges,
        "B is part of G")
    check(int(field(builder.GetOutput(), "NumberOfSingularities")) == singularities,
        "both stages count the same singularities")

    matching = quadlayout.vtkConstrainedMatching()
    matching.SetInputConnection(0, builder.GetOutputPort(0))
    matching.SetGraphConnection(builder.GetOutputPort(1))
    update(matching, "vtkConstrainedMatching")
    selection = matching.GetOutput()
    status = field(selection, "Status")
    objective = field(selection, "Objective")
    base_objective = field(selection, "BaseComplexObjective")
    check(status == "Optimal", "%s: status %s" % (label, status))
    check(objective <= base_objective + 1e-9, "Objective %g > BaseComplexObjective %g"
        % (objective, base_objective))
    check(field(selection, "LowerBound") <= objective + 1e-9, "LowerBound above Objective")
    selected = selection.GetNumberOfCells()
    require_arrays(selection.GetCellData(), ["EdgeId", "PortFrom", "PortTo", "BaseLength",
        "OffsetLength", "Weight"], selected, "matching port 0")
    weights = selection.GetCellData().GetArray("Weight")
    total = sum(weights.GetValue(i) for i in range(selected))
    check(abs(total - objective) <= 1e-6 * max(1.0, objective),
        "the weights sum to %g, Objective is %g" % (total, objective))

    report = {"faces": faces, "singularities": singularities, "separatrices": separatrix_count,
        "patches": len(patches), "graph_edges": edges, "selected": selected,
        "objective": objective, "base_objective": base_objective}

    # The remesher is part of the wrapped Filters module (Filters/CMakeLists.txt): its absence
    # is a failure, not a reason to skip the last stage.
    check(hasattr(quadlayout, "vtkQuadLayoutRemesher"), "quadlayout has no vtkQuadLayoutRemesher")
    remesher = quadlayout.vtkQuadLayoutRemesher()
    remesher.SetInputConnection(0, validator.GetOutputPort())
    remesher.SetSelectionConnection(matching.GetOutputPort())
    remesher.SetSizingModeToUniformGrid()  # the K x K grid, asked for explicitly
    remesher.SetGridResolution(3)
    update(remesher, "vtkQuadLayoutRemesher")
    remeshed = remesher.GetOutput(0)
    layout_patches = int(field(remeshed, "NumberOfLayoutPatches"))
    if singularities > 0:
        check(remeshed.GetNumberOfCells() == layout_patches * 9,
            "the remesh has patches x K^2 quads")
    require_arrays(remeshed.GetCellData(), ["PatchId"], remeshed.GetNumberOfCells(),
        "remesher port 0")
    require_arrays(remeshed.GetPointData(), ["PatchUV"], remeshed.GetNumberOfPoints(),
        "remesher port 0")
    require_arrays(remesher.GetLabelledInputOutput().GetCellData(), ["LayoutPatchId"], faces,
        "remesher port 2")
    report["layout_patches"] = layout_patches
    report["remeshed_faces"] = remeshed.GetNumberOfCells()

    print("%s: %s" % (label, ", ".join("%s %s" % item for item in report.items())))
    return report


def main(argv):
    require_mesh = "--require-mesh" in argv  # QUADLAYOUT_REQUIRE_SHARED_DATA: absent = failure
    argv = [a for a in argv if a != "--require-mesh"]
    if len(argv) > 1:
        path = argv[1]
        if not os.path.isfile(path):
            if require_mesh:
                print("FAILED: %s is absent and the shared data is required" % path)
                return 1
            print("SKIPPED: %s is absent (no shared folder)" % path)
            return SKIP
        reader = quadlayout.vtkQuadMeshReader()
        reader.SetFileName(path)
        run_chain(reader, os.path.basename(path))
    else:
        source = quadlayout.vtkQuadMeshSource()
        check(source.GetShape() == quadlayout.vtkQuadMeshSource.ShellPlate, "default shape")
        report = run_chain(source, "default input")
        check(report["singularities"] > 0, "the shell plate has singularities")
        check(isinstance(source.GetOutput(), vtkPolyData), "the wrapped source yields polydata")
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
