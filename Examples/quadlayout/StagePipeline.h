#ifndef QL_CLI_STAGE_PIPELINE_H
#define QL_CLI_STAGE_PIPELINE_H

#include <vtkConstrainedMatching.h>
#include <vtkFeatureCurveExtractor.h>
#include <vtkFeatureCut.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPortGraphBuilder.h>
#include <vtkQuadLayoutRemesher.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>
#include <vtkSmartPointer.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace qlcli
{

/// Thrown when a stage fails on the input: the message names the problem; exit code 1.
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// User + system CPU seconds of the process so far (robust on a loaded machine, unlike wall).
double processCpuSeconds();
/// The process's peak resident set so far, in bytes (getrusage).
long long peakMemoryBytes();

/// Wall time of one stage.
struct StageTime
{
  std::string stage;
  double seconds = 0.0;
  double cpuSeconds = 0.0; ///< user + system CPU of the process (robust on a loaded machine)
  long long peakBytes = 0; ///< peak resident memory of the process when the stage ended
};

/// The CLI's pipeline: source (a file reader, or the bundled default input when no file is
/// given) -> vtkQuadMeshValidator -> vtkSingularityExtractor -> vtkPortGraphBuilder ->
/// vtkConstrainedMatching -> vtkQuadLayoutRemesher, each stage
/// updated and timed in turn so that the figures say where the time goes.
class StagePipeline
{
public:
  /// `meshPath` empty: the bundled default input (vtkQuadMeshSource's ShellPlate).
  explicit StagePipeline(const std::string& meshPath);
  ~StagePipeline();

  /// Runs read, validate, extract. Throws InputError on unreadable or invalid input.
  void runBaseComplex();
  /// runBaseComplex, then the port graph with reduction tolerance `epsilon`.
  void runPortGraph(double epsilon);
  /// runPortGraph, then the constrained matching with the matcher's current parameters
  /// (set them through matcher() first). A failed solve throws InputError.
  void runMatching(double epsilon);
  /// runMatching, then the layout and its K×K remesh (set K through remesher() first).
  void runRemesh(double epsilon);
  /// Feature detection (DESIGN §8) with dihedral angle `degrees` (0 = off), run after the
  /// validation; with `cut`, the later stages work on the mesh cut open along the curves (graph
  /// and match only: the remesh cannot glue the cut back yet).
  void setFeatures(double degrees, bool cut);
  bool cutsFeatures() const { return cutFeatures_; }
  vtkFeatureCurveExtractor* featureCurves() { return featureCurves_.Get(); }
  vtkFeatureCut* featureCut() { return featureCut_.Get(); }
  /// The pipeline's cut from now on (`run` tries a cut with more edges excluded on a new one, so
  /// that the cut before keeps its output for when that trial is given up); fed by the validation.
  void setFeatureCut(vtkFeatureCut* cut);
  /// Point pairs (an edge's two ends), as vtkFeatureCut's excluded edges are given.
  using PointPair = std::array<vtkIdType, 2>;
  /// The excluded edges of `cut`.
  static std::vector<PointPair> excludedEdges(vtkFeatureCut* cut);
  /// A new cut with every parameter of the pipeline's cut and its excluded edges, `extraExcluded`
  /// excluded too, fed by the validation; the pipeline's cut stays (setFeatureCut makes the new
  /// one the pipeline's), so that it keeps its output while `run` tries the new one.
  vtkSmartPointer<vtkFeatureCut> renewedFeatureCut(
    const std::vector<PointPair>& extraExcluded) const;

  /// The stages after the cut (base complex, port graph, matching; the remesher stays one).
  struct LayoutStages
  {
    vtkSmartPointer<vtkSingularityExtractor> extractor;
    vtkSmartPointer<vtkPortGraphBuilder> graphBuilder;
    vtkSmartPointer<vtkConstrainedMatching> matcher;
    bool operator==(const LayoutStages& other) const
    {
      return extractor == other.extractor && graphBuilder == other.graphBuilder &&
        matcher == other.matcher;
    }
    bool operator!=(const LayoutStages& other) const { return !(*this == other); }
  };
  LayoutStages layoutStages() const { return { extractor_, graphBuilder_, matcher_ }; }
  /// Puts `stages` back in, fed by the mesh (cut or not) and feeding the remesher.
  void setLayoutStages(const LayoutStages& stages);
  /// New stages after the cut with the current ones' parameters, so that those keep their
  /// outputs while `run` tries another cut (or none) on the new ones.
  void renewLayoutStages();
  /// Forces every stage to run again on the next run (for benchmarks).
  void invalidate();
  /// Prints "quadlayout: <stage> done in <s> s" on stderr after each stage.
  void setProgress(bool on) { progress_ = on; }

  const std::string& inputName() const { return inputName_; }
  vtkQuadMeshValidator* validator() { return validator_.Get(); }
  vtkSingularityExtractor* extractor() { return extractor_.Get(); }
  vtkPortGraphBuilder* graphBuilder() { return graphBuilder_.Get(); }
  vtkConstrainedMatching* matcher() { return matcher_.Get(); }
  vtkQuadLayoutRemesher* remesher() { return remesher_.Get(); }
  const std::vector<StageTime>& times() const { return times_; }
  /// Puts back the times of an earlier run (a remesh restored instead of made again).
  void setTimes(const std::vector<StageTime>& times) { times_ = times; }

private:
  void timedUpdate(vtkPolyDataAlgorithm* algorithm, const std::string& stage);
  /// The matcher fed by the graph builder's two ports, the remesher by its mesh and the matching.
  void connectMatcherAndRemesher();

  std::string inputName_;
  vtkSmartPointer<vtkPolyDataAlgorithm> source_;
  vtkSmartPointer<vtkQuadMeshValidator> validator_;
  vtkSmartPointer<vtkFeatureCurveExtractor> featureCurves_;
  vtkSmartPointer<vtkFeatureCut> featureCut_;
  bool cutFeatures_ = false;
  vtkSmartPointer<vtkSingularityExtractor> extractor_;
  vtkSmartPointer<vtkPortGraphBuilder> graphBuilder_;
  vtkSmartPointer<vtkConstrainedMatching> matcher_;
  vtkSmartPointer<vtkQuadLayoutRemesher> remesher_;
  std::vector<StageTime> times_;
  bool progress_ = false;
};

} // namespace qlcli

#endif
