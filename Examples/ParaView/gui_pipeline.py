"""The QuadLayout pipeline in ParaView's GUI client, for gui_screenshot.sh.

Run by `paraview --script=gui_pipeline.py` (the GUI passes no arguments, so the inputs come
from the environment): QUADLAYOUT_PLUGIN the plugin library, QUADLAYOUT_MESH an .obj quad mesh,
QUADLAYOUT_EXAMPLES this folder, QUADLAYOUT_DONE a file to write once the pipeline is shown ("shown") or has failed
(the traceback).

Builds what a user builds by hand: Quad Mesh OBJ Reader -> Quad Mesh Validator -> Singularity
Extractor and Optimal Base Complex, each shown as the first Apply shows it (the proxies'
display hints: main port only, the remesh as Surface With Edges, the input hidden), then turns
on the Singularities (as points) and the Layout Arcs and colours the remesh by PatchId.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom; LoadPlugin adds proxies)

sys.path.insert(0, os.environ["QUADLAYOUT_EXAMPLES"])
from pipeline_screenshot import color_by_patch  # noqa: E402


def apply_first_time(proxy, view):
    """What the GUI's Apply does on a new proxy: show each port where its hints say, hide the
    inputs of a filter that replaces them."""
    controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
    for port in range(proxy.GetNumberOfOutputPorts()):
        controller.ShowInPreferredView(proxy.SMProxy, port, view.SMProxy)
    hints = proxy.SMProxy.GetHints()
    visibility = hints.FindNestedElementByName("Visibility") if hints else None
    if proxy.ListProperties().count("Input") and (
            visibility is None or visibility.GetAttribute("replace_input") != "0"):
        Hide(proxy.Input, view)


def main():
    LoadPlugin(os.environ["QUADLAYOUT_PLUGIN"], remote=False, ns=globals())
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0

    mesh = os.environ["QUADLAYOUT_MESH"]
    reader = QuadMeshOBJReader(registrationName=os.path.basename(mesh), FileName=mesh)
    apply_first_time(reader, view)
    validator = QuadMeshValidator(registrationName="QuadMeshValidator1", Input=reader)
    apply_first_time(validator, view)
    extractor = SingularityExtractor(registrationName="SingularityExtractor1", Input=validator)
    apply_first_time(extractor, view)
    whole = OptimalBaseComplex(registrationName="OptimalBaseComplex1", Input=validator,
        GridResolution=6)
    apply_first_time(whole, view)
    Hide(extractor, view)  # its Mesh output is the validator's mesh again, under the remesh

    remeshed = GetDisplayProperties(whole, view)
    remeshed.EdgeColor = [0.25, 0.25, 0.25]
    color_by_patch(remeshed, view, whole)
    arcs = Show(OutputPort(whole, 1), view)
    arcs.ColorArrayName = ["POINTS", ""]
    arcs.AmbientColor = arcs.DiffuseColor = [0.0, 0.0, 0.0]
    arcs.LineWidth = 3.0
    singular = Show(OutputPort(extractor, 1), view)  # Points, by the proxy's hint
    singular.ColorArrayName = ["POINTS", ""]
    singular.AmbientColor = singular.DiffuseColor = [0.9, 0.0, 0.0]
    singular.PointSize = 10.0
    singular.RenderPointsAsSpheres = 1

    SetActiveSource(whole)  # the Properties panel shows Optimal Base Complex
    view.ResetCamera()
    camera = view.GetActiveCamera()
    camera.Elevation(25)
    camera.Azimuth(-30)
    view.ResetCamera()
    Render(view)


# The GUI shows a script's exceptions in its Output Messages window only: the outcome goes to
# QUADLAYOUT_DONE for gui_screenshot.sh ("shown", or the traceback).
try:
    main()
    outcome = "shown\n"
except Exception:  # noqa: BLE001 (reported, not swallowed)
    import traceback
    outcome = traceback.format_exc()
with open(os.environ["QUADLAYOUT_DONE"], "w") as done:
    done.write(outcome)
