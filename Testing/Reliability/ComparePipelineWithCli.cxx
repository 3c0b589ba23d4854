// The VTK pipeline of the stage filters, as a VTK or ParaView user chains them, gives the same
// remeshed surface as `quadlayout run`: same points, same polygons, and every point, cell and
// field array equal, value for value (timings aside).
//
//   ComparePipelineWithCli MESH CLI_OUTPUT_DIR
//
// CLI_OUTPUT_DIR holds the remeshed.vtp of `quadlayout run MESH` with its default parameters.
#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkConstrainedMatching.h>
#include <vtkDataArray.h>
#include <vtkFeatureCut.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPortGraphBuilder.h>
#include <vtkQuadLayoutRemesher.h>
#include <vtkQuadMeshReader.h>
#include <vtkQuadMeshValidator.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <iostream>
#include <string>

namespace
{
int failures = 0;

void check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cout << "MISMATCH: " << what << "\n";
    ++failures;
  }
}

/// Compares every array of `expected` with the array of the same name in `actual`.
int compareArrays(vtkFieldData* expected, vtkFieldData* actual, const std::string& where)
{
  int compared = 0;
  for (int i = 0; i < expected->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = expected->GetAbstractArray(i);
    const std::string name = a->GetName() ? a->GetName() : "";
    if (name.find("Seconds") != std::string::npos)
      continue; // timings differ from run to run
    vtkAbstractArray* b = actual->GetAbstractArray(name.c_str());
    check(b != nullptr, where + " array " + name + " is missing from the pipeline's output");
    if (!b)
      continue;
    ++compared;
    const std::string label = where + " array " + name;
    check(a->GetNumberOfTuples() == b->GetNumberOfTuples() &&
        a->GetNumberOfComponents() == b->GetNumberOfComponents(),
      label + ": sizes differ");
    if (a->GetNumberOfValues() != b->GetNumberOfValues())
      continue;
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
    {
      if (a->GetVariantValue(k) != b->GetVariantValue(k))
      {
        check(false,
          label + ": value " + std::to_string(k) + " is " + a->GetVariantValue(k).ToString() +
            " from the CLI, " + b->GetVariantValue(k).ToString() + " from the pipeline");
        break;
      }
    }
  }
  check(expected->GetNumberOfArrays() == actual->GetNumberOfArrays(),
    where + ": " + std::to_string(expected->GetNumberOfArrays()) + " arrays from the CLI, " +
      std::to_string(actual->GetNumberOfArrays()) + " from the pipeline");
  return compared;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: ComparePipelineWithCli MESH CLI_OUTPUT_DIR\n";
    return 2;
  }
  vtkNew<vtkQuadMeshReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputConnection(reader->GetOutputPort());
  // `run` with its default feature angle (35°) lays out the mesh cut along its feature curves and
  // the remesher glues the cut back (DESIGN §8): the same chain with vtkFeatureCut.
  vtkNew<vtkFeatureCut> cut;
  cut->SetInputConnection(validator->GetOutputPort());
  vtkNew<vtkPortGraphBuilder> graph;
  graph->SetInputConnection(cut->GetOutputPort());
  vtkNew<vtkConstrainedMatching> matcher;
  matcher->SetInputConnection(0, graph->GetOutputPort(0));
  matcher->SetGraphConnection(graph->GetOutputPort(1));
  vtkNew<vtkQuadLayoutRemesher> remesher;
  remesher->SetInputConnection(0, graph->GetOutputPort(0));
  remesher->SetSelectionConnection(matcher->GetOutputPort(0));
  remesher->Update();
  vtkPolyData* pipeline = remesher->GetOutput(0);

  vtkNew<vtkXMLPolyDataReader> cliReader;
  cliReader->SetFileName((std::string(argv[2]) + "/remeshed.vtp").c_str());
  cliReader->Update();
  vtkPolyData* cli = cliReader->GetOutput();

  check(cli->GetNumberOfPoints() > 0, "the CLI's remeshed.vtp is empty");
  check(cli->GetNumberOfPoints() == pipeline->GetNumberOfPoints(),
    std::to_string(cli->GetNumberOfPoints()) + " points from the CLI, " +
      std::to_string(pipeline->GetNumberOfPoints()) + " from the pipeline");
  check(cli->GetNumberOfPolys() == pipeline->GetNumberOfPolys(),
    std::to_string(cli->GetNumberOfPolys()) + " polygons from the CLI, " +
      std::to_string(pipeline->GetNumberOfPolys()) + " from the pipeline");
  if (failures == 0)
  {
    for (vtkIdType p = 0; p < cli->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3];
      cli->GetPoint(p, a);
      pipeline->GetPoint(p, b);
      if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
      {
        check(false, "point " + std::to_string(p) + " differs");
        break;
      }
    }
    vtkNew<vtkIdList> x, y;
    for (vtkIdType c = 0; c < cli->GetNumberOfPolys(); ++c)
    {
      cli->GetPolys()->GetCellAtId(c, x);
      pipeline->GetPolys()->GetCellAtId(c, y);
      bool same = x->GetNumberOfIds() == y->GetNumberOfIds();
      for (vtkIdType i = 0; same && i < x->GetNumberOfIds(); ++i)
        same = x->GetId(i) == y->GetId(i);
      if (!same)
      {
        check(false, "polygon " + std::to_string(c) + " differs");
        break;
      }
    }
  }
  int arrays = compareArrays(cli->GetPointData(), pipeline->GetPointData(), "point");
  arrays += compareArrays(cli->GetCellData(), pipeline->GetCellData(), "cell");
  arrays += compareArrays(cli->GetFieldData(), pipeline->GetFieldData(), "field");
  std::cout << "compared " << cli->GetNumberOfPoints() << " points, " << cli->GetNumberOfPolys()
            << " polygons and " << arrays << " arrays\n";
  if (failures == 0 && arrays > 0)
  {
    std::cout << "PASSED\n";
    return 0;
  }
  return 1;
}
