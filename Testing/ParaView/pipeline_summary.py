"""The plugin's stages in pvbatch, serial or under MPI: one summary line to compare.

usage: pvbatch pipeline_summary.py PLUGIN MESH
       mpirun -np 2 pvbatch pipeline_summary.py PLUGIN MESH

Runs reader, validator, singularity extractor, port graph builder, constrained matching and
remesher on MESH and prints
    summary: input cells N, remeshed cells M, arcs A, objective X, status S
(the same line serial and parallel: the stages are not distributed) and
    ranks: R, remeshed cells per rank [...]
(where the cells are: the readers produce the whole mesh on rank 0 and empty pieces on the
other ranks, so every stage runs on rank 0). Prints "SKIPPED" when MESH is absent.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom; LoadPlugin adds proxies)


def field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    return array.GetValue(0) if array.IsA("vtkStringArray") else array.GetTuple(0)[0]


def main(argv):
    plugin, mesh_path = argv[1], argv[2]
    if not os.path.isfile(mesh_path):
        print("SKIPPED: %s is absent (no shared folder)" % mesh_path)
        return 0
    LoadPlugin(plugin, remote=False, ns=globals())
    validator = QuadMeshValidator(Input=QuadMeshOBJReader(FileName=mesh_path))
    builder = PortGraphBuilder(Input=SingularityExtractor(Input=validator))
    matching = ConstrainedMatching(Input=OutputPort(builder, 0), Graph=OutputPort(builder, 1))
    remesher = QuadLayoutRemesher(Input=validator, Selection=matching)
    remesher.UpdatePipeline()

    # Fetch gathers every rank's piece on the client, as the GUI's spreadsheet does.
    mesh = servermanager.Fetch(validator)
    remeshed = servermanager.Fetch(remesher, idx=0)
    arcs = servermanager.Fetch(remesher, idx=1)
    selection = servermanager.Fetch(matching)
    print("summary: input cells %d, remeshed cells %d, arcs %d, objective %.6f, status %s"
        % (mesh.GetNumberOfCells(), remeshed.GetNumberOfCells(), arcs.GetNumberOfCells(),
            field(selection, "Objective"), field(selection, "Status")))

    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    ids = servermanager.Fetch(ProcessIdScalars(Input=OutputPort(remesher, 0)))
    process = ids.GetCellData().GetArray("ProcessId") or ids.GetPointData().GetArray("ProcessId")
    per_rank = [0] * ranks
    if ids.GetCellData().GetArray("ProcessId") is not None:
        for cell in range(ids.GetNumberOfCells()):
            per_rank[int(process.GetValue(cell))] += 1
    else:  # point ids only: count the cells through their first point
        for cell in range(ids.GetNumberOfCells()):
            per_rank[int(process.GetValue(ids.GetCell(cell).GetPointId(0)))] += 1
    print("ranks: %d, remeshed cells per rank %s" % (ranks, per_rank))
    return 0


if __name__ == "__main__":
    # No sys.exit on success: under MPI it would end rank 0 before pvbatch's MPI_Finalize and
    # mpiexec would kill the other ranks waiting for it.
    if main(sys.argv) != 0:
        sys.exit(1)
