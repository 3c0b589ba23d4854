#ifndef QL_STAGE_CHAIN_H
#define QL_STAGE_CHAIN_H

#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutRemesher.h"

#include <vtkAbstractArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <string>

namespace ql
{
namespace test
{

/// The explicit chain port-graph builder -> matching -> remesher on one input, as a user wires
/// it (the matching's second input is the builder's graph port).
struct StageChain
{
  vtkNew<vtkPortGraphBuilder> builder;
  vtkNew<vtkConstrainedMatching> matching;
  vtkNew<vtkQuadLayoutRemesher> remesher;
  explicit StageChain(vtkPolyData* input)
  {
    builder->SetInputData(input);
    matching->SetInputConnection(0, builder->GetOutputPort(0));
    matching->SetGraphConnection(builder->GetOutputPort(1));
    remesher->SetInputConnection(0, builder->GetOutputPort(0));
    remesher->SetSelectionConnection(matching->GetOutputPort(0));
  }
};

/// The single value of a string field-data array, or empty when absent.
inline std::string stringField(vtkPolyData* data, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

} // namespace test
} // namespace ql

#endif
