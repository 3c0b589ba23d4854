"""The QuadLayout stages chained through the Python wrapping, printing each stage's field data.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 run_pipeline.py [MESH] [K]

MESH is read by vtkQuadMeshReader (.obj .off .ply .vtk .vtp); without it the default input
(vtkQuadMeshSource's shell plate) is used. K is the remesher's grid resolution (default 9).
"""
import sys

import quadlayout


def run(algorithm, stage):
    if algorithm.GetExecutive().Update() != 1:
        sys.exit("run_pipeline: %s failed" % stage)


def print_stage(stage, data, upstream=None):
    """Prints the size of `data` and the field data it adds to `upstream`'s (the stages pass
    their input's field data through)."""
    print("%s: %d points, %d cells" % (stage, data.GetNumberOfPoints(), data.GetNumberOfCells()))
    field_data = data.GetFieldData()
    for a in range(field_data.GetNumberOfArrays()):
        array = field_data.GetAbstractArray(a)
        if upstream is not None and upstream.GetFieldData().GetAbstractArray(array.GetName()):
            continue
        count = array.GetNumberOfTuples()
        if array.IsA("vtkStringArray"):
            values = " | ".join(array.GetValue(i) for i in range(min(count, 4)))
        else:
            values = ", ".join(" ".join("%g" % v for v in array.GetTuple(i))
                for i in range(min(count, 4)))
        more = " ... (%d values)" % count if count > 4 else ""
        print("  %s = %s%s" % (array.GetName(), values, more))


def main(argv):
    mesh_path = argv[1] if len(argv) > 1 else None
    grid_resolution = int(argv[2]) if len(argv) > 2 else 9

    if mesh_path:
        source = quadlayout.vtkQuadMeshReader()
        source.SetFileName(mesh_path)
    else:
        source = quadlayout.vtkQuadMeshSource()
    run(source, "reading")
    print_stage(source.GetClassName(), source.GetOutput())

    validator = quadlayout.vtkQuadMeshValidator()
    validator.SetInputConnection(source.GetOutputPort())
    run(validator, "vtkQuadMeshValidator")
    print_stage("vtkQuadMeshValidator", validator.GetOutput())
    if not validator.GetIsValid():
        sys.exit("run_pipeline: the input is not a valid quad mesh (see ValidationMessages)")

    extractor = quadlayout.vtkSingularityExtractor()
    extractor.SetInputConnection(validator.GetOutputPort())
    run(extractor, "vtkSingularityExtractor")
    print_stage("vtkSingularityExtractor", extractor.GetOutput(), validator.GetOutput())
    print_stage("vtkSingularityExtractor port 1 (singular vertices)",
        extractor.GetSingularitiesOutput())
    print_stage("vtkSingularityExtractor port 2 (separatrices)", extractor.GetSeparatricesOutput())

    builder = quadlayout.vtkPortGraphBuilder()
    builder.SetInputConnection(extractor.GetOutputPort(0))
    run(builder, "vtkPortGraphBuilder")
    print_stage("vtkPortGraphBuilder", builder.GetOutput(), extractor.GetOutput())
    print_stage("vtkPortGraphBuilder port 1 (graph)", builder.GetGraphOutput())

    # Two inputs: the mesh on port 0, the graph on port 1.
    matching = quadlayout.vtkConstrainedMatching()
    matching.SetInputConnection(0, builder.GetOutputPort(0))
    matching.SetGraphConnection(builder.GetOutputPort(1))
    run(matching, "vtkConstrainedMatching")
    print_stage("vtkConstrainedMatching", matching.GetOutput())

    remesher = quadlayout.vtkQuadLayoutRemesher()
    remesher.SetInputConnection(0, validator.GetOutputPort())
    remesher.SetSelectionConnection(matching.GetOutputPort())
    remesher.SetSizingModeToUniformGrid()  # K given: the K x K grid per patch
    remesher.SetGridResolution(grid_resolution)
    run(remesher, "vtkQuadLayoutRemesher")
    print_stage("vtkQuadLayoutRemesher", remesher.GetOutput(0))
    print_stage("vtkQuadLayoutRemesher port 1 (layout arcs)", remesher.GetLayoutOutput())

    print("run_pipeline: done")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
