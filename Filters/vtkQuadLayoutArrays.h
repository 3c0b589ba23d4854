#ifndef vtkQuadLayoutArrays_h
#define vtkQuadLayoutArrays_h

/// Names of the arrays QuadLayout's filters read and write, declared once for filters and tests.
namespace vtkQuadLayoutArrays
{
// vtkQuadMeshValidator
constexpr const char* QuadValidity = "QuadValidity";               // cell, unsigned int bitfield
constexpr const char* IsValidQuadMesh = "IsValidQuadMesh";         // field, int 0/1
constexpr const char* ValidationMessages = "ValidationMessages";   // field, string per problem
constexpr const char* ConnectedComponents = "ConnectedComponents"; // field, int
constexpr const char* FlippedFaces = "FlippedFaces";               // field, int
constexpr const char* DroppedPoints = "DroppedPoints";             // field, int
constexpr const char* OriginalPointId = "OriginalPointId";         // point, id

// vtkSingularityExtractor
constexpr const char* Valence = "Valence";                       // point, int
constexpr const char* IsBoundary = "IsBoundary";                 // point, unsigned char
constexpr const char* IsSingular = "IsSingular";                 // point, unsigned char
constexpr const char* BaseComplexPatchId = "BaseComplexPatchId"; // cell, int
constexpr const char* SeparatrixId = "SeparatrixId";             // cell, int
constexpr const char* PortFrom = "PortFrom";                     // cell, id
constexpr const char* PortTo = "PortTo";                         // cell, id
constexpr const char* EndKind = "EndKind"; // cell, int: 0 singular, 1 virtual boundary node
constexpr const char* Length = "Length";   // cell, int (edges)
constexpr const char* PointId = "PointId"; // point, id of the vertex in the input mesh
constexpr const char* NumberOfSingularities = "NumberOfSingularities";
constexpr const char* NumberOfInteriorSingularities = "NumberOfInteriorSingularities";
constexpr const char* NumberOfBoundarySingularities = "NumberOfBoundarySingularities";
constexpr const char* SingularitiesByValence = "SingularitiesByValence"; // field, 2-comp int
constexpr const char* NumberOfSeparatrices = "NumberOfSeparatrices";
constexpr const char* NumberOfTraces = "NumberOfTraces";
constexpr const char* NumberOfBaseComplexPatches = "NumberOfBaseComplexPatches";
constexpr const char* LongestSeparatrix = "LongestSeparatrix";
constexpr const char* TotalTraceLength = "TotalTraceLength";
constexpr const char* NumberOfBoundaryLoops = "NumberOfBoundaryLoops";
constexpr const char* EulerCharacteristic = "EulerCharacteristic";

// vtkPortGraphBuilder
constexpr const char* EdgeId = "EdgeId";               // cell, int: edge of G
constexpr const char* BaseLength = "BaseLength";       // cell, int: n
constexpr const char* OffsetLength = "OffsetLength";   // cell, int: m
constexpr const char* Side = "Side";                   // cell, int: +1 left, -1 right, 0 B
constexpr const char* InBaseComplex = "InBaseComplex"; // cell, unsigned char
constexpr const char* IsDiagonal = "IsDiagonal";       // cell, unsigned char
constexpr const char* NumberOfGraphNodes = "NumberOfGraphNodes";
constexpr const char* NumberOfGraphEdges = "NumberOfGraphEdges";
constexpr const char* NumberOfBaseComplexEdges = "NumberOfBaseComplexEdges";
constexpr const char* NumberOfDisjointConflicts = "NumberOfDisjointConflicts";
constexpr const char* NumberOfDiagonalConflicts = "NumberOfDiagonalConflicts";
constexpr const char* NumberOfFlatConflicts = "NumberOfFlatConflicts";
constexpr const char* ConflictPairs = "ConflictPairs";     // field, id, 2 components
constexpr const char* Epsilon = "Epsilon";                 // field, double
constexpr const char* GraphSeconds = "GraphSeconds";       // field, double
constexpr const char* ConflictSeconds = "ConflictSeconds"; // field, double

// vtkConstrainedMatching
constexpr const char* Weight = "Weight";                               // cell, double
constexpr const char* Objective = "Objective";                         // field, double
constexpr const char* BaseComplexObjective = "BaseComplexObjective";   // field, double
constexpr const char* LowerBound = "LowerBound";                       // field, double
constexpr const char* Gap = "Gap";                                     // field, double
constexpr const char* SolveSeconds = "SolveSeconds";                   // field, double
constexpr const char* Alpha = "Alpha";                                 // field, double
constexpr const char* Status = "Status";                               // field, string
constexpr const char* Strategy = "Strategy";                           // field, string
constexpr const char* ConflictRowsUsed = "ConflictRowsUsed";           // field, int
constexpr const char* Iterations = "Iterations";                       // field, int
constexpr const char* NoGoodRounds = "NoGoodRounds";                   // field, int
constexpr const char* NumberOfLayoutPatches = "NumberOfLayoutPatches"; // field, int

// vtkQuadLayoutRemesher
constexpr const char* PatchId = "PatchId";             // cell, int: layout patch
constexpr const char* PatchUV = "PatchUV";             // point, double, 2 components
constexpr const char* LayoutPatchId = "LayoutPatchId"; // cell of the input, int
constexpr const char* ArcId = "ArcId";                 // cell, int
constexpr const char* FromNode = "FromNode";           // cell, int
constexpr const char* ToNode = "ToNode";               // cell, int
constexpr const char* LineId = "LineId";               // cell, int: selected separatrix, -1
constexpr const char* NumberOfLayoutNodes = "NumberOfLayoutNodes";
constexpr const char* NumberOfLayoutArcs = "NumberOfLayoutArcs";
constexpr const char* GridResolution = "GridResolution";
constexpr const char* PatchAspectRatio = "PatchAspectRatio";               // field, per patch
constexpr const char* PatchMinimumCornerAngle = "PatchMinimumCornerAngle"; // field, per patch
constexpr const char* PatchMaximumCornerAngle = "PatchMaximumCornerAngle"; // field, per patch
constexpr const char* PatchMeanCornerAngle = "PatchMeanCornerAngle";       // field, per patch
constexpr const char* AspectRatioStatistics = "AspectRatioStatistics";     // field, 3 comp
constexpr const char* CornerAngleStatistics = "CornerAngleStatistics";     // field, 3 comp
constexpr const char* SizingMode = "SizingMode";                           // field, string
constexpr const char* TargetEdgeLength = "TargetEdgeLength";               // field, double: h used
constexpr const char* TargetFaces = "TargetFaces";           // field, double: faces asked for
constexpr const char* NumberOfChords = "NumberOfChords";     // field, int
constexpr const char* SmoothingSweeps = "SmoothingSweeps";   // field, int
constexpr const char* PatchGrid = "PatchGrid";               // field, int, 2 comp per patch
constexpr const char* RemeshSeconds = "RemeshSeconds";       // field, double: meshing
constexpr const char* SmoothingSeconds = "SmoothingSeconds"; // field, double: smoothing
constexpr const char* RemeshCpuSeconds = "RemeshCpuSeconds"; // field, double: both, CPU
// Per sized patch (ChordTaper.h), field, double per patch: the larger of its chords' longest /
// shortest arc, and its shorter chord's length over h; 0 for patches not sized.
constexpr const char* PatchChordTaper = "PatchChordTaper";
constexpr const char* PatchShortestChord = "PatchShortestChord";
// Element quality (Verdict through vtkMeshQuality): cell arrays of the remeshed mesh and of the
// labelled input; field arrays `<measure>Statistics` (5 components: Minimum, P1, Median, P99,
// Maximum) for the output and `Input<measure>Statistics` for the input, and the counts below.
constexpr const char* ScaledJacobian = "ScaledJacobian"; // cell, double
constexpr const char* AspectRatio = "AspectRatio";       // cell, double
constexpr const char* Skew = "Skew";                     // cell, double
constexpr const char* Warpage = "Warpage";               // cell, double
constexpr const char* MinimumAngle = "MinimumAngle";     // cell, double, degrees
constexpr const char* Area = "Area";                     // cell, double
constexpr const char* NumberOfInvertedElements = "NumberOfInvertedElements"; // field: SJ <= 0
constexpr const char* NumberOfPoorElements = "NumberOfPoorElements";         // field: SJ < 0.2
// The scaled Jacobian below which an element counts as poor (issue 10's bound on their share).
constexpr double PoorScaledJacobian = 0.2;
constexpr const char* InputPrefix = "Input"; // prefix of the input's statistics and counts

// vtkFeatureCurveExtractor (DESIGN §8)
constexpr const char* FeatureEdge = "FeatureEdge";         // input cell (lines): nonzero = feature
constexpr const char* FeatureCurveId = "FeatureCurveId";   // cell, int; -1 on corner cells
constexpr const char* IsClosed = "IsClosed";               // cell, unsigned char
constexpr const char* IsFeatureCorner = "IsFeatureCorner"; // point, unsigned char
constexpr const char* NumberOfFeatureEdges = "NumberOfFeatureEdges";
constexpr const char* NumberOfFeatureCurves = "NumberOfFeatureCurves";
constexpr const char* NumberOfFeatureCorners = "NumberOfFeatureCorners";
constexpr const char* NumberOfSkippedFeatureEdges = "NumberOfSkippedFeatureEdges";
constexpr const char* FeatureAngle = "FeatureAngle"; // field, double, degrees
// vtkFeatureCut
constexpr const char* InputPointId = "InputPointId";           // point, id: the point it copies
constexpr const char* NumberOfCutPoints = "NumberOfCutPoints"; // field, int: copies added
constexpr const char* NumberOfUncutFeatureEdges = "NumberOfUncutFeatureEdges"; // field, int
// Singularity-pair removal (DESIGN §9): field arrays of the matching's selection, and the cell
// arrays of its candidate-pair output (one line per pair, from its valence-3 to its valence-5
// vertex).
constexpr const char* RemovablePairs = "RemovablePairs";                   // field, int
constexpr const char* RemovedSingularityPairs = "RemovedSingularityPairs"; // field, int
// field, int, 8 values: greedy attempts; refused for an unmatched port, an invalid layout, cost;
// branch-and-bound nodes of the attempts; crossing edges added to G, selected; the node budget
constexpr const char* PairAttempts = "PairAttempts";
constexpr const char* RemovedSingularities = "RemovedSingularities"; // field, int vertex ids
constexpr const char* RemovedPairPatches =
  "RemovedPairPatches";                            // field, int: layout patch per removed pair
constexpr const char* PairSize = "PairSize";       // cell, int: max(n, m)
constexpr const char* PairRemoved = "PairRemoved"; // cell, int 0/1
}

#endif
