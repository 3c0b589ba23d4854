#ifndef vtkPortGraphPolyData_h
#define vtkPortGraphPolyData_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include "Mesh/PolygonMesh.h"
#include "PortGraph/PortGraphAssembly.h"

#include <string>
#include <vector>

class vtkPolyData;

/**
 * @class vtkPortGraphPolyData
 * @brief private: edges of the port graph as polylines with their arrays, and back.
 *
 * The graph travels between filters as polydata (DESIGN §1): one polyline per edge drawn on the
 * surface, with the ports as point-id pairs (`PortFrom`, `PortTo`) and `BaseLength`,
 * `OffsetLength`, `Side`, `InBaseComplex`, `IsDiagonal`, `EdgeId`. Reading it back gives the
 * records from which ql::assemblePortGraph rebuilds the graph exactly.
 */
class QUADLAYOUTFILTERS_EXPORT vtkPortGraphPolyData
{
public:
  /// Writes `edges` (ids into graph.edges, in the given order) as polylines with all arrays.
  static void Write(const ql::QuadMesh& mesh,
    const ql::PolygonMesh& geometry,
    const ql::PortGraph& graph,
    const std::vector<int>& edges,
    vtkPolyData* output);

  /// Reads the records of every polyline of `input`; false with `why` when an array is missing
  /// or has the wrong shape.
  static bool Read(vtkPolyData* input,
    std::vector<ql::PortGraphEdgeRecord>& records,
    std::vector<int>& edgeIds,
    std::string& why);
};

#endif
