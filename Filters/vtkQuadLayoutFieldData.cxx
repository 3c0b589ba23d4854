#include "vtkQuadLayoutFieldData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkStringArray.h>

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
