#include "LayoutPicture.h"

#include "vtkQuadLayoutArrays.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>

namespace qlcli
{

namespace
{
/// Distinct, pale colours per patch id: hues spaced by the golden ratio.
vtkNew<vtkUnsignedCharArray> patchColours(vtkPolyData* remeshed)
{
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("PatchColour");
  vtkDataArray* patch = remeshed->GetCellData()->GetArray(vtkQuadLayoutArrays::PatchId);
  for (vtkIdType c = 0; c < remeshed->GetNumberOfCells(); ++c)
  {
    const int id = patch ? static_cast<int>(patch->GetTuple1(c)) : 0;
    const double hue = std::fmod(0.618033988749895 * (id + 1), 1.0) * 6.0;
    const double s = 0.45, v = 0.95, f = hue - std::floor(hue);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double rgb[3];
    switch (static_cast<int>(hue) % 6)
    {
      case 0:
        rgb[0] = v, rgb[1] = t, rgb[2] = p;
        break;
      case 1:
        rgb[0] = q, rgb[1] = v, rgb[2] = p;
        break;
      case 2:
        rgb[0] = p, rgb[1] = v, rgb[2] = t;
        break;
      case 3:
        rgb[0] = p, rgb[1] = q, rgb[2] = v;
        break;
      case 4:
        rgb[0] = t, rgb[1] = p, rgb[2] = v;
        break;
      default:
        rgb[0] = v, rgb[1] = p, rgb[2] = q;
        break;
    }
    colours->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
  }
  return colours;
}

vtkNew<vtkActor> surfaceActor(vtkPolyData* data, bool directColours)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  if (directColours)
  {
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("PatchColour");
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  }
  else
    mapper->ScalarVisibilityOff();
  // Lines drawn on the surface must win the depth test.
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.85, 0.82);
  actor->GetProperty()->SetEdgeColor(0.6, 0.6, 0.6);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetLineWidth(0.5);
  return actor;
}

vtkNew<vtkActor> linesActor(vtkPolyData* data, double r, double g, double b, double width)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->SetPointSize(7);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->LightingOff();
  return actor;
}

/// The candidate pairs whose PairRemoved flag is set, as lines on the same points; null when
/// there is none.
vtkSmartPointer<vtkPolyData> removedPairs(vtkPolyData* pairs)
{
  vtkDataArray* removed =
    pairs ? pairs->GetCellData()->GetArray(vtkQuadLayoutArrays::PairRemoved) : nullptr;
  if (!removed)
    return nullptr;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pairs->GetNumberOfCells(); ++c)
    if (removed->GetTuple1(c) != 0)
    {
      pairs->GetCellPoints(c, ids);
      lines->InsertNextCell(ids);
    }
  if (lines->GetNumberOfCells() == 0)
    return nullptr;
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(pairs->GetPoints());
  result->SetLines(lines);
  return result;
}

/// The remeshed surface coloured by Verdict's scaled Jacobian (cell array ScaledJacobian), red
/// at 0 and below (inverted), through yellow to green at 1 (a square), with its colour bar.
void addQualityPanel(vtkRenderer* renderer, vtkPolyData* remeshed)
{
  vtkNew<vtkLookupTable> colours;
  colours->SetTableRange(0, 1);
  colours->SetHueRange(0.0, 0.33); // red -> green
  colours->SetSaturationRange(0.85, 0.85);
  colours->SetValueRange(0.95, 0.95);
  colours->SetBelowRangeColor(0.5, 0, 0.5, 1); // inverted elements in purple
  colours->UseBelowRangeColorOn();
  colours->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(remeshed);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray(vtkQuadLayoutArrays::ScaledJacobian);
  mapper->SetLookupTable(colours);
  mapper->SetScalarRange(0, 1);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetEdgeColor(0.35, 0.35, 0.35);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetLineWidth(0.5);
  renderer->AddActor(actor);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colours);
  bar->SetTitle("scaled Jacobian");
  bar->SetNumberOfLabels(6);
  bar->DrawBelowRangeSwatchOn();
  bar->SetBelowRangeAnnotation("<= 0");
  bar->SetOrientationToHorizontal();
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.15, 0.86);
  bar->SetWidth(0.7);
  bar->SetHeight(0.12);
  for (vtkTextProperty* text : { bar->GetTitleTextProperty(), bar->GetLabelTextProperty() })
  {
    text->SetColor(0.1, 0.1, 0.1);
    text->ShadowOff();
    text->ItalicOff();
  }
  renderer->AddViewProp(bar);
}

vtkNew<vtkTextActor> caption(const std::string& text)
{
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  actor->GetTextProperty()->SetFontSize(22);
  actor->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(0.03, 0.03);
  return actor;
}
} // namespace

//------------------------------------------------------------------------------
bool writeLayoutPicture(const LayoutPictureContent& content,
  const std::string& pngPath,
  int width,
  int height,
  std::string& why)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    why = "no X display for offscreen rendering (Debian's VTK needs one): run under "
          "xvfb-run -a -s '-screen 0 1600x900x24' quadlayout run ...";
    return false;
  }
  vtkNew<vtkRenderer> left, right, quality;
  left->SetViewport(0, 0, 1.0 / 3, 1);
  right->SetViewport(1.0 / 3, 0, 2.0 / 3, 1);
  quality->SetViewport(2.0 / 3, 0, 1, 1);
  for (vtkRenderer* r : { left.Get(), right.Get(), quality.Get() })
    r->SetBackground(1, 1, 1);
  left->AddActor(surfaceActor(content.input, false));
  left->AddActor(linesActor(content.baseSeparatrices, 0.8, 0.1, 0.1, 2.0));
  left->AddActor(linesActor(content.singularities, 0.1, 0.2, 0.8, 1.0));
  if (content.featureCurves && content.featureCurves->GetNumberOfCells() > 0)
    for (vtkRenderer* r : { left.Get(), right.Get() })
      r->AddActor(linesActor(content.featureCurves, 0.1, 0.65, 0.2, 3.0));
  const vtkSmartPointer<vtkPolyData> pairs = removedPairs(content.singularityPairs);
  if (pairs)
    for (vtkRenderer* r : { left.Get(), right.Get() })
      r->AddActor(linesActor(pairs, 0.85, 0.1, 0.75, 7.0));
  left->AddViewProp(
    caption("base complex B: " + std::to_string(content.baseComplexPatches) + " patches"));
  vtkNew<vtkPolyData> coloured; // the caller's data stays untouched
  coloured->ShallowCopy(content.remeshed);
  coloured->GetCellData()->AddArray(patchColours(content.remeshed));
  right->AddActor(surfaceActor(coloured, true));
  right->AddActor(linesActor(content.layoutArcs, 0.05, 0.05, 0.05, 2.5));
  right->AddActor(linesActor(content.singularities, 0.1, 0.2, 0.8, 1.0));
  right->AddViewProp(
    caption("optimised layout: " + std::to_string(content.layoutPatches) + " patches" +
      (pairs ? ", " + std::to_string(pairs->GetNumberOfCells()) + " singularity pairs removed"
             : std::string())));
  addQualityPanel(quality, content.remeshed);
  quality->AddViewProp(
    caption("element quality: " + std::to_string(content.remeshed->GetNumberOfPolys()) + " quads"));

  // Look along the mesh's thinnest bounding-box axis (a plate is seen face on), tilted a little.
  double bounds[6];
  content.input->GetBounds(bounds);
  int thinnest = 0;
  for (int k = 1; k < 3; ++k)
    if (bounds[2 * k + 1] - bounds[2 * k] < bounds[2 * thinnest + 1] - bounds[2 * thinnest])
      thinnest = k;
  vtkCamera* camera = left->GetActiveCamera();
  double direction[3] = { 0, 0, 0 }, up[3] = { 0, 0, 0 };
  direction[thinnest] = 1;
  up[(thinnest + 2) % 3] = 1;
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(direction);
  camera->SetViewUp(up);
  left->ResetCamera();
  camera->Elevation(-25);
  camera->Azimuth(15);
  camera->OrthogonalizeViewUp();
  left->ResetCamera();
  camera->Zoom(1.1);
  right->SetActiveCamera(left->GetActiveCamera()); // the same view in every panel
  quality->SetActiveCamera(left->GetActiveCamera());

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(4);
  window->AddRenderer(left);
  window->AddRenderer(right);
  window->AddRenderer(quality);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(pngPath.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    why = "cannot write " + pngPath;
    return false;
  }
  return true;
}

} // namespace qlcli
