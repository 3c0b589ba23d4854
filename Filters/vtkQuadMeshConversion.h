#ifndef vtkQuadMeshConversion_h
#define vtkQuadMeshConversion_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <string>

class vtkAlgorithm;
class vtkPolyData;

/**
 * @class vtkQuadMeshConversion
 * @brief private: vtkPolyData <-> ql::PolygonMesh / ql::QuadMesh, shared by the filters.
 *
 * Point ids are kept: point i of the polydata is vertex i of the core mesh, so that ports
 * (PortFrom, PortTo) mean the same in every filter. Only polygons are converted; vertex and
 * line cells are ignored, triangle strips are refused. Exported only so that the tests and the
 * CLI of this project can use it; its header is not installed.
 */
class QUADLAYOUTFILTERS_EXPORT vtkQuadMeshConversion
{
public:
  /// Copies points and polygons. Returns false (with `why`) when the input has triangle strips.
  static bool ToPolygonMesh(vtkPolyData* input, ql::PolygonMesh& mesh, std::string& why);

  /// ToPolygonMesh, then ql::toQuadMesh: false when the input is not a valid quad mesh, with
  /// one indented line per problem in `why` (ql::ValidationReport::summary).
  static bool ToCore(vtkPolyData* input,
    ql::PolygonMesh& geometry,
    ql::QuadMesh& mesh,
    std::string& why);

  /// The error every filter reports for an invalid input: a first line that names the
  /// ParaView filter to apply, then `problems` (one indented line each, as ToCore gives them).
  static std::string InvalidInputMessage(const std::string& problems);

  /// ToCore for a filter's RequestData: on failure reports InvalidInputMessage through `self`.
  static bool ToCoreOrError(vtkAlgorithm* self,
    vtkPolyData* input,
    ql::PolygonMesh& geometry,
    ql::QuadMesh& mesh);

  /// Points and polygons of `mesh` as new polydata.
  static void ToPolyData(const ql::PolygonMesh& mesh, vtkPolyData* output);

  /// The surface point at (x, y) of face f's unit square (corner i at (0,0), (1,0), (1,1),
  /// (0,1)): bilinear in the quad, so points on a shared edge agree between its two faces.
  static ql::Vec3 SurfacePoint(const ql::QuadMesh& mesh,
    const ql::PolygonMesh& geometry,
    ql::Face f,
    double x,
    double y);
};

#endif
