"""Loads the QuadLayout plugin, runs the whole chain and saves a picture of the result.

    xvfb-run -a -s '-screen 0 1024x768x24' pvbatch pipeline_screenshot.py PLUGIN [MESH] [PNG]

PLUGIN is the plugin library (build-paraview/lib/paraview-5.11/plugins/QuadLayout/
QuadLayout.so), MESH an .obj or .off quad mesh ("-" or none: Quad Mesh Source's shell
plate), PNG the picture to write (default quadlayout_pipeline.png). The remeshed surface is
coloured by PatchId, with its K x K grid and the layout arcs drawn on it.
"""
import colorsys
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom; LoadPlugin adds proxies)


def color_by_patch(representation, view, producer, port=0):
    """Colours by PatchId, one distinct colour per patch; returns the number of patches.

    ParaView 5.11 cannot make an integer array categorical by default (no proxy hint does it,
    and a categorical colour map needs one annotation per value), so the script does it: one
    annotation per patch id and hues by the golden ratio, so that neighbours differ."""
    patches = int(servermanager.Fetch(producer, idx=port).GetFieldData()
        .GetArray("NumberOfLayoutPatches").GetValue(0))
    ColorBy(representation, ("CELLS", "PatchId"))
    lut = GetColorTransferFunction("PatchId")
    lut.Annotations = [text for i in range(patches) for text in (str(i), str(i))]
    lut.IndexedColors = [c for i in range(patches)
        for c in colorsys.hsv_to_rgb((i * 0.618034) % 1.0, 0.45, 0.95)]
    # Annotated first: else the GUI tries to annotate the values itself and, past 32 values,
    # stops at a warning dialog.
    lut.AnnotationsInitialized = 1
    lut.InterpretValuesAsCategories = 1
    representation.SetScalarBarVisibility(view, False)
    return patches


def main(argv):
    plugin = argv[1]
    mesh_path = argv[2] if len(argv) > 2 and argv[2] not in ("", "-") else None
    png = argv[3] if len(argv) > 3 else "quadlayout_pipeline.png"
    LoadPlugin(plugin, remote=False, ns=globals())

    if mesh_path is None:
        source = QuadMeshSource()
    elif mesh_path.lower().endswith(".off"):
        source = QuadMeshOFFReader(FileName=mesh_path)
    else:
        source = QuadMeshOBJReader(FileName=mesh_path)
    validator = QuadMeshValidator(Input=source)
    extractor = SingularityExtractor(Input=validator)
    builder = PortGraphBuilder(Input=extractor)
    matching = ConstrainedMatching(Input=OutputPort(builder, 0), Graph=OutputPort(builder, 1))
    remesher = QuadLayoutRemesher(Input=validator, Selection=matching,
        SizingMode="Uniform Grid (K x K)", GridResolution=6)
    remesher.UpdatePipeline()

    view = CreateView("RenderView")
    view.ViewSize = [1200, 800]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0

    surface = Show(OutputPort(remesher, 0), view)
    surface.SetRepresentationType("Surface With Edges")
    surface.EdgeColor = [0.25, 0.25, 0.25]
    surface.Ambient = 0.35  # the plate is seen from both sides: keep its back face readable
    surface.Diffuse = 0.75
    patches = color_by_patch(surface, view, remesher)

    arcs = Show(OutputPort(remesher, 1), view)
    arcs.ColorArrayName = ["POINTS", ""]
    arcs.AmbientColor = arcs.DiffuseColor = [0.0, 0.0, 0.0]
    arcs.LineWidth = 4.0
    arcs.RenderLinesAsTubes = 1

    singular = Show(OutputPort(extractor, 1), view)
    singular.ColorArrayName = ["POINTS", ""]
    singular.SetRepresentationType("Points")
    singular.AmbientColor = singular.DiffuseColor = [0.9, 0.0, 0.0]
    singular.PointSize = 12.0
    singular.RenderPointsAsSpheres = 1

    view.ResetCamera()
    camera = view.GetActiveCamera()
    camera.Elevation(35)
    camera.Azimuth(25)
    view.ResetCamera()
    camera.Zoom(1.3)
    Render(view)
    if os.path.dirname(png):
        os.makedirs(os.path.dirname(png), exist_ok=True)
    SaveScreenshot(png, view, ImageResolution=[1200, 800])
    written = os.path.isfile(png) and os.path.getsize(png) > 0
    print("pipeline_screenshot: wrote %s (%d layout patches)" % (png, patches) if written
        else "pipeline_screenshot: no %s" % png)
    Delete(view)
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
