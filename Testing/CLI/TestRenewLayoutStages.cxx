// StagePipeline::renewLayoutStages copies every parameter of the stages after the cut by hand
// (and renewedFeatureCut those of the cut): one left out would make `run`'s re-cut and uncut
// trials compute otherwise than the stages they stand in for. Each stage's own PrintSelf lines
// (those after its superclass's, which hold addresses and times) must be the same for the old
// and the new stage, with every parameter set away from its default.
#include "StagePipeline.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The lines `object`'s PrintSelf writes after vtkPolyDataAlgorithm's.
template<typename Stage>
std::string ownLines(Stage* object)
{
  std::ostringstream all, base;
  object->PrintSelf(all, vtkIndent());
  object->vtkPolyDataAlgorithm::PrintSelf(base, vtkIndent());
  std::istringstream lines(all.str());
  std::string line, own;
  const std::string baseText = base.str();
  const auto baseLines = std::count(baseText.begin(), baseText.end(), '\n');
  for (long k = 0; std::getline(lines, line); ++k)
    if (k >= baseLines)
      own += line + "\n";
  return own;
}

int failures = 0;

/// `parameters`: whether the stage has any (vtkSingularityExtractor has none).
template<typename Stage>
void expectSame(const char* name, Stage* before, Stage* after, bool parameters = true)
{
  const std::string a = ownLines(before), b = ownLines(after);
  if (parameters && a.empty())
  {
    std::cerr << "FAIL: " << name << " printed no parameter\n";
    ++failures;
  }
  else if (a != b)
  {
    std::cerr << "FAIL: " << name << " differs after the renewal:\n" << a << "against\n" << b;
    ++failures;
  }
  else
    std::cout << name << " copied:\n" << a;
}
} // namespace

int main()
{
  qlcli::StagePipeline pipeline(""); // (nothing runs: the bundled input is never read)
  vtkPortGraphBuilder* graph = pipeline.graphBuilder();
  graph->SetEpsilon(0.125);
  graph->OutputConflictPairsOn();
  graph->ComputeConflictCountsOn();
  graph->SetMaximumMemory(123);
  vtkConstrainedMatching* matcher = pipeline.matcher();
  matcher->SetAlpha(7.5);
  matcher->SetTimeLimit(12.5);
  matcher->SetStrategy(vtkConstrainedMatching::CbcAllPairs);
  matcher->SetThreads(3);
  matcher->SetRelativeGap(0.25);
  matcher->RemoveSingularityPairsOn();
  matcher->SetMaximumPairSize(9);
  matcher->SetPairWeight(42);
  matcher->AddRefusedPair(11, 17);
  matcher->AddRefusedPair(5, 8);
  pipeline.setFeatures(41, true); // (the pipeline sets the cut's angle with the curves')
  vtkFeatureCut* cut = pipeline.featureCut();
  cut->SetCornerAngle(77);
  cut->SetExtendDanglingEnds(!cut->GetExtendDanglingEnds());
  cut->AddExcludedEdge(3, 4);

  const qlcli::StagePipeline::LayoutStages before = pipeline.layoutStages();
  pipeline.renewLayoutStages();
  const qlcli::StagePipeline::LayoutStages after = pipeline.layoutStages();
  if (after.graphBuilder == before.graphBuilder || after.matcher == before.matcher ||
    after.extractor == before.extractor)
  {
    std::cerr << "FAIL: renewLayoutStages kept a stage\n";
    return 1;
  }
  expectSame("vtkSingularityExtractor", before.extractor.Get(), after.extractor.Get(), false);
  expectSame("vtkPortGraphBuilder", before.graphBuilder.Get(), after.graphBuilder.Get());
  expectSame("vtkConstrainedMatching", before.matcher.Get(), after.matcher.Get());

  expectSame("vtkFeatureCut", cut, pipeline.renewedFeatureCut({}).Get());
  const auto edges = qlcli::StagePipeline::excludedEdges(pipeline.renewedFeatureCut({ { 6, 9 } }));
  if (edges != std::vector<qlcli::StagePipeline::PointPair>{ { 3, 4 }, { 6, 9 } })
  {
    std::cerr << "FAIL: the renewed cut does not exclude the cut's edge and the extra one\n";
    ++failures;
  }
  std::cout << (failures ? "FAILED" : "PASSED") << std::endl;
  return failures ? 1 : 0;
}
