#ifndef vtkQuadElementQuality_h
#define vtkQuadElementQuality_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

/**
 * @class vtkQuadElementQuality
 * @brief private: Verdict element quality (vtkMeshQuality) of a quad mesh as cell arrays and
 * summary statistics
 *
 * The measures FEM codes use (DESIGN §7), computed by vtkMeshQuality's quad functions, never by
 * hand: `ScaledJacobian`, `AspectRatio`, `Skew`, `Warpage`, `MinimumAngle` (degrees) and
 * `Area`. Cells that are not quads get NaN and are left out of the statistics.
 */
class QUADLAYOUTFILTERS_EXPORT vtkQuadElementQuality
{
public:
  /// Summary of one measure over the quads: minimum, 1st percentile, median, 99th percentile,
  /// maximum (nearest rank).
  struct Summary
  {
    std::string measure;
    double minimum = 0, p1 = 0, median = 0, p99 = 0, maximum = 0;
  };
  struct Report
  {
    std::vector<Summary> measures; ///< in the order of MeasureNames()
    long long quads = 0;           ///< cells measured
    long long inverted = 0;        ///< scaled Jacobian <= 0
    long long poor = 0;            ///< scaled Jacobian < 0.2
  };

  /// The cell array names, in the order the reports list them.
  static const std::vector<std::string>& MeasureNames();

  /// Adds the six cell arrays to `mesh` (replacing arrays of the same names) and summarises
  /// them.
  static Report Measure(vtkPolyData* mesh);

  /// Writes `report` into `fields`: `<prefix><measure>ElementStatistics` (5 components) per
  /// measure,
  /// `<prefix>NumberOfInvertedElements`, `<prefix>NumberOfPoorElements`.
  static void AddToFieldData(vtkFieldData* fields, const Report& report, const std::string& prefix);
};

#endif
