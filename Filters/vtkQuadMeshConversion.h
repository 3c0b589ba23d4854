#ifndef vtkQuadMeshConversion_h
#define vtkQuadMeshConversion_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include "BaseComplex/TraceSeparatrices.h"
#include "Layout/Layout.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <memory>
#include <mutex>
#include <string>

class vtkAlgorithm;
class vtkInformationObjectBaseKey;
class vtkPolyData;

/**
 * @class vtkQuadMeshCore
 * @brief private: the core mesh of one vtkPolyData, built once and shared by the filters.
 *
 * Every stage needs the same ql::QuadMesh of the same points and polygons; rebuilding it (and
 * its validation) in each filter was most of the linear stages' time at a million quads
 * (issue 12). `geometry` holds the points only (its polygons are `mesh`'s faces).
 */
struct vtkQuadMeshCore
{
  ql::PolygonMesh geometry; ///< points only; polygons cleared once `mesh` is built
  ql::QuadMesh mesh;

  /// ql::traceSeparatrices(mesh), computed on first use and kept.
  const ql::TraceSet& Traces() const;
  /// Hands traces that were computed elsewhere from this mesh (the base complex's) to the cache.
  void AdoptTraces(ql::TraceSet&& traces) const;

private:
  mutable std::once_flag TracesOnce;
  mutable std::unique_ptr<ql::TraceSet> TracesStore;
};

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

  /// The core mesh of `input`, shared: built (as ToCore) on the first call and attached to the
  /// input's points array, reused while the points and polygons are the same objects with the
  /// same MTime (the filters pass them on by shallow copy). Null on failure, reported as
  /// ToCoreOrError does. The result is read-only: filters must not change it.
  static std::shared_ptr<const vtkQuadMeshCore> SharedCoreOrError(vtkAlgorithm* self,
    vtkPolyData* input);

  /// Points and polygons of `mesh` as new polydata.
  static void ToPolyData(const ql::PolygonMesh& mesh, vtkPolyData* output);

  /// The surface point at (x, y) of face f's unit square (corner i at (0,0), (1,0), (1,1),
  /// (0,1)): bilinear in the quad, so points on a shared edge agree between its two faces.
  static ql::Vec3 SurfacePoint(const ql::QuadMesh& mesh,
    const ql::PolygonMesh& geometry,
    ql::Face f,
    double x,
    double y);

  /// For the validator: `geometry` was just validated with the default options (as ToCore
  /// does) and found valid, and `output` holds exactly its points and polygons. Builds the core
  /// mesh from it (taking `geometry`) and attaches it to `output` as SharedCoreOrError would,
  /// so that the next stage does not convert and validate again.
  static void AttachValidatedCore(vtkPolyData* output, ql::PolygonMesh&& geometry);

  /// For a filter that built its output's core mesh itself (vtkFeatureCut: the cut of a valid
  /// mesh is valid, DESIGN §8): `points` and `mesh` are exactly `output`'s points and polygons,
  /// as ToCore would make them. Attaches them as SharedCoreOrError would, so that the next stage
  /// does not convert and validate the mesh again (issue 12: 3.7 s at a million quads).
  static void AttachBuiltCore(vtkPolyData* output,
    std::vector<ql::Vec3>&& points,
    ql::QuadMesh&& mesh);

  /// Attaches to the matcher's `selection` the layout it built from it on `core`, so that the
  /// remesher does not rebuild it (issue 12: the layout is per face). Kept while the
  /// selection's points and lines and the core stay the same.
  static void AttachLayout(vtkPolyData* selection,
    const std::shared_ptr<const vtkQuadMeshCore>& core,
    std::shared_ptr<const ql::Layout> layout);
  /// The layout AttachLayout attached to `selection` on `core`, detached from it (handed over
  /// once); null when there is none or when the selection or the core changed since.
  static std::shared_ptr<const ql::Layout> TakeAttachedLayout(vtkPolyData* selection,
    const vtkQuadMeshCore& core);

private:
  /// Attaches `core` (built from `input`) to `input`'s points array.
  static void Attach(vtkPolyData* input, std::shared_ptr<vtkQuadMeshCore> core);
  /// The information keys of a points array under which the shared core and layout are kept.
  static vtkInformationObjectBaseKey* SHARED_CORE();
  static vtkInformationObjectBaseKey* SHARED_LAYOUT();
};

#endif
