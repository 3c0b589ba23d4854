#ifndef QL_CLI_LAYOUT_PICTURE_H
#define QL_CLI_LAYOUT_PICTURE_H

#include <string>

class vtkPolyData;

namespace qlcli
{

/// What the picture shows: left the input surface with the base complex B, middle the remeshed
/// surface coloured by patch with the optimised layout, right the remeshed surface coloured by
/// Verdict's scaled Jacobian with a colour bar. Sharp feature curves (when given) are drawn in
/// green over the left and middle panels; singularity pairs the matching removed (when given)
/// as thick magenta segments, from the valence-3 to the valence-5 vertex, over both.
struct LayoutPictureContent
{
  vtkPolyData* input = nullptr;            ///< the input mesh
  vtkPolyData* baseSeparatrices = nullptr; ///< vtkSingularityExtractor output 2
  vtkPolyData* singularities = nullptr;    ///< vtkSingularityExtractor output 1
  vtkPolyData* remeshed = nullptr;         ///< vtkQuadLayoutRemesher output 0 (PatchId)
  vtkPolyData* layoutArcs = nullptr;       ///< vtkQuadLayoutRemesher output 1
  vtkPolyData* featureCurves = nullptr;    ///< vtkFeatureCurveExtractor output, or none
  vtkPolyData* singularityPairs =
    nullptr; ///< vtkConstrainedMatching output 1 (PairRemoved), or none
  int baseComplexPatches = 0, layoutPatches = 0;
};

/// Renders `content` offscreen into a PNG of width × height pixels. Returns false with `why`
/// when rendering is impossible (no X display: run under xvfb-run; or built without
/// VTK's rendering modules).
bool writeLayoutPicture(const LayoutPictureContent& content,
  const std::string& pngPath,
  int width,
  int height,
  std::string& why);

} // namespace qlcli

#endif
