#include "vtkFeatureCurveExtractor.h"

#include "vtkFeatureCurveDetection.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h" // vtkQuadMeshCore

#include "Mesh/FeatureCurves.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <vector>

vtkStandardNewMacro(vtkFeatureCurveExtractor);

namespace
{
namespace arrays = vtkQuadLayoutArrays;
using Field = vtkQuadLayoutFieldData;

/// Corner vertex cells, then one polyline per curve, with their arrays (see the header).
void buildCurves(vtkPolyData* input, const ql::FeatureCurves& features, vtkPolyData* output)
{
  output->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> verts, lines;
  auto curveId = Field::Named<vtkIntArray>(arrays::FeatureCurveId);
  auto closed = Field::Named<vtkUnsignedCharArray>(arrays::IsClosed);
  auto length = Field::Named<vtkIntArray>(arrays::Length);
  auto isCorner =
    Field::Named<vtkUnsignedCharArray>(arrays::IsFeatureCorner, 1, input->GetNumberOfPoints());
  isCorner->Fill(0);
  for (size_t v = 0; v < features.isCorner.size(); ++v)
    if (features.isCorner[v])
    {
      const vtkIdType id = static_cast<vtkIdType>(v);
      verts->InsertNextCell(1, &id);
      isCorner->SetValue(id, 1);
      curveId->InsertNextValue(-1);
      closed->InsertNextValue(0);
      length->InsertNextValue(0);
    }
  for (size_t c = 0; c < features.curves.size(); ++c)
  {
    const ql::FeatureCurve& curve = features.curves[c];
    std::vector<vtkIdType> ids(curve.vertices.begin(), curve.vertices.end());
    if (curve.closed)
      ids.push_back(ids.front());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    curveId->InsertNextValue(static_cast<int>(c));
    closed->InsertNextValue(curve.closed ? 1 : 0);
    length->InsertNextValue(static_cast<int>(curve.halfedges.size()));
  }
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetCellData()->AddArray(curveId);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->AddArray(length);
  output->GetPointData()->AddArray(isCorner);
}

} // namespace

//------------------------------------------------------------------------------
vtkFeatureCurveExtractor::vtkFeatureCurveExtractor() = default;

//------------------------------------------------------------------------------
void vtkFeatureCurveExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
}

//------------------------------------------------------------------------------
int vtkFeatureCurveExtractor::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out

  ql::FeatureCurves features;
  const std::shared_ptr<const vtkQuadMeshCore> core = vtkFeatureCurveDetection::ConvertAndFind(
    this, input, this->FeatureAngle, this->CornerAngle, features);
  if (!core)
    return 0;
  this->UpdateProgress(0.7);
  vtkNew<vtkPolyData> curves;
  buildCurves(input, features, curves);
  vtkFeatureCurveDetection::AddCounts(features, this->FeatureAngle, curves->GetFieldData());
  output->ShallowCopy(curves);
  return 1;
}
