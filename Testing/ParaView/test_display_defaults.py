"""The plugin's display defaults: what the GUI shows on the first Apply of each proxy.

usage: pvpython test_display_defaults.py PLUGIN MESH

PLUGIN is the plugin library (QuadLayout.so), MESH a valid quad mesh (.obj) from the shared
folder. The first Apply in the GUI (pqApplyBehavior::showData) calls
vtkSMParaViewPipelineControllerWithRendering::ShowInPreferredView for every output port and
then hides the inputs when the filter's Visibility hint asks for it; this script makes the same
calls and checks the representations they create against the proxies' hints:
  - only the main output port (0) is shown; the other ports get no representation;
  - the remesh (Quad Layout Remesher, Optimal Base Complex) is drawn as Surface With Edges;
  - the singular vertices (Singularity Extractor port 1), once shown, are drawn as Points;
  - the filters that replace their input say so (replace_input 1), Constrained Matching keeps
    the mesh under its selected separatrices (replace_input 0).
Prints "SKIPPED" when MESH is absent and "PASSED" at the end.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom; LoadPlugin adds proxies)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def apply_first_time(proxy, view):
    """The representations ParaView's first Apply creates, by port (None: not shown)."""
    controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
    shown = []
    for port in range(proxy.GetNumberOfOutputPorts()):
        controller.ShowInPreferredView(proxy.SMProxy, port, view.SMProxy)
        representation = view.SMProxy.FindRepresentation(proxy.SMProxy, port)
        shown.append(servermanager._getPyProxy(representation) if representation else None)
    return shown


def replace_input(proxy):
    """The value pqPipelineFilter::replaceInput() reads from the hints (ParaView's default 1)."""
    hints = proxy.SMProxy.GetHints()
    visibility = hints.FindNestedElementByName("Visibility") if hints else None
    value = visibility.GetAttribute("replace_input") if visibility else None
    return int(value) if value is not None else 1


def main(argv):
    plugin, mesh_path = argv[1], argv[2]
    if not os.path.isfile(mesh_path):
        print("SKIPPED: %s is absent (no shared folder)" % mesh_path)
        return 0
    LoadPlugin(plugin, remote=False, ns=globals())
    view = CreateView("RenderView")

    reader = QuadMeshOBJReader(FileName=mesh_path)
    validator = QuadMeshValidator(Input=reader)
    extractor = SingularityExtractor(Input=validator)
    builder = PortGraphBuilder(Input=extractor)
    matching = ConstrainedMatching(Input=OutputPort(builder, 0), Graph=OutputPort(builder, 1))
    remesher = QuadLayoutRemesher(Input=validator, Selection=matching, GridResolution=3)
    whole = OptimalBaseComplex(Input=validator, GridResolution=3)
    stages = [validator, extractor, builder, matching, remesher, whole]

    for proxy in stages:
        name = proxy.GetXMLLabel()
        shown = apply_first_time(proxy, view)
        check(shown[0] is not None and shown[0].Visibility == 1,
            "%s: Apply does not show its main output" % name)
        for port, representation in enumerate(shown[1:], start=1):
            check(representation is None, "%s: Apply also shows output port %d (%s)"
                % (name, port, proxy.SMProxy.GetOutputPortName(port)))
        expected = "Surface With Edges" if proxy in (remesher, whole) else "Surface"
        check(shown[0].Representation == expected, "%s: main output drawn as %s, expected %s"
            % (name, shown[0].Representation, expected))
        expected = 0 if proxy is matching else 1
        check(replace_input(proxy) == expected, "%s: replace_input %d, expected %d"
            % (name, replace_input(proxy), expected))

    # The ports left out on Apply still show when asked, with their own defaults.
    singular = Show(OutputPort(extractor, 1), view)
    check(singular.Representation == "Points", "Singularities drawn as %s, expected Points"
        % singular.Representation)
    arcs = Show(OutputPort(remesher, 1), view)
    check(arcs.Representation == "Surface", "Layout Arcs drawn as %s" % arcs.Representation)

    print("%d proxies: main port only, Surface With Edges remesh, Points singularities"
        % len(stages))
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
