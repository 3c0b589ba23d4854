#include "vtkQuadLayoutFieldData.h"

#include "vtkQuadLayoutArrays.h"

#include "BaseComplex/BaseComplex.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkStringArray.h>

#include <map>

//------------------------------------------------------------------------------
void vtkQuadLayoutFieldData::AddInt(vtkFieldData* fields, const char* name, long long value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(static_cast<int>(value));
  fields->AddArray(array);
}

//------------------------------------------------------------------------------
void vtkQuadLayoutFieldData::AddDouble(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

//------------------------------------------------------------------------------
void vtkQuadLayoutFieldData::AddString(vtkFieldData* fields,
  const char* name,
  const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

//------------------------------------------------------------------------------
void vtkQuadLayoutFieldData::AddSingularityCounts(vtkFieldData* fields,
  const ql::SingularityCensus& census,
  const std::string& prefix)
{
  namespace arrays = vtkQuadLayoutArrays;
  const auto named = [&prefix](const char* name) { return prefix + name; };
  AddInt(fields, named(arrays::NumberOfSingularities).c_str(), census.total);
  AddInt(fields, named(arrays::NumberOfInteriorSingularities).c_str(), census.interior());
  AddInt(fields, named(arrays::NumberOfBoundarySingularities).c_str(), census.onBoundary());
  std::map<int, int> byValence = census.interiorByValence;
  for (const auto& [k, count] : census.boundaryByValence)
    byValence[k] += count;
  auto histogram = Named<vtkIntArray>(named(arrays::SingularitiesByValence).c_str(), 2, 0);
  histogram->SetComponentName(0, "Valence");
  histogram->SetComponentName(1, "Count");
  for (const auto& [k, count] : byValence)
  {
    const int tuple[2] = { k, count };
    histogram->InsertNextTypedTuple(tuple);
  }
  fields->AddArray(histogram);
}
