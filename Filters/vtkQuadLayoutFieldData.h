#ifndef vtkQuadLayoutFieldData_h
#define vtkQuadLayoutFieldData_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include <vtkNew.h>
#include <vtkType.h>

#include <string>

class vtkFieldData;
namespace ql
{
struct SingularityCensus;
}

/**
 * @class vtkQuadLayoutFieldData
 * @brief private: the one-value field arrays and named arrays every stage writes.
 */
class QUADLAYOUTFILTERS_EXPORT vtkQuadLayoutFieldData
{
public:
  /// Adds a vtkIntArray `name` holding the single value `value`.
  static void AddInt(vtkFieldData* fields, const char* name, long long value);
  /// Adds a vtkDoubleArray `name` holding the single value `value`.
  static void AddDouble(vtkFieldData* fields, const char* name, double value);
  /// Adds a vtkStringArray `name` holding the single value `value`.
  static void AddString(vtkFieldData* fields, const char* name, const std::string& value);

  /// Adds the singular-vertex counts: NumberOfSingularities, NumberOfInteriorSingularities,
  /// NumberOfBoundarySingularities and the SingularitiesByValence histogram (valence, count;
  /// interior and boundary together), each name preceded by `prefix`.
  static void AddSingularityCounts(vtkFieldData* fields,
    const ql::SingularityCensus& census,
    const std::string& prefix = "");

  /// A new array of type ArrayT named `name` with `components` components and `tuples` tuples.
  template<typename ArrayT>
  static vtkNew<ArrayT> Named(const char* name, int components = 1, vtkIdType tuples = 0)
  {
    vtkNew<ArrayT> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(tuples);
    return array;
  }
};

#endif
