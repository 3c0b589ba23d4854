#ifndef vtkQuadLayoutArrays_h
#define vtkQuadLayoutArrays_h

/// Names of the arrays QuadLayout's filters read and write, declared once for filters and tests.
namespace vtkQuadLayoutArrays
{
// vtkQuadMeshValidator
constexpr const char* QuadValidity = "QuadValidity";       // cell, unsigned int bitfield
constexpr const char* IsValidQuadMesh = "IsValidQuadMesh"; // field, int 0/1
constexpr const char* ValidationMessages = "ValidationMessages"; // field, string per problem
constexpr const char* ConnectedComponents = "ConnectedComponents"; // field, int
constexpr const char* FlippedFaces = "FlippedFaces";               // field, int
constexpr const char* DroppedPoints = "DroppedPoints";             // field, int
constexpr const char* OriginalPointId = "OriginalPointId";         // point, id

// vtkSingularityExtractor
constexpr const char* Valence = "Valence";       // point, int
constexpr const char* IsBoundary = "IsBoundary"; // point, unsigned char
constexpr const char* IsSingular = "IsSingular"; // point, unsigned char
constexpr const char* BaseComplexPatchId = "BaseComplexPatchId"; // cell, int
constexpr const char* SeparatrixId = "SeparatrixId";             // cell, int
constexpr const char* PortFrom = "PortFrom";                     // cell, id
constexpr const char* PortTo = "PortTo";                         // cell, id
constexpr const char* EndKind = "EndKind";   // cell, int: 0 singular, 1 virtual boundary node
constexpr const char* Length = "Length";     // cell, int (edges)
constexpr const char* PointId = "PointId";   // point, id of the vertex in the input mesh
constexpr const char* NumberOfSingularities = "NumberOfSingularities";
constexpr const char* NumberOfInteriorSingularities = "NumberOfInteriorSingularities";
constexpr const char* NumberOfBoundarySingularities = "NumberOfBoundarySingularities";
constexpr const char* SingularitiesByValence = "SingularitiesByValence"; // field, 2-comp int
constexpr const char* NumberOfSeparatrices = "NumberOfSeparatrices";
constexpr const char* NumberOfTraces = "NumberOfTraces";
constexpr const char* NumberOfBaseComplexPatches = "NumberOfBaseComplexPatches";
constexpr const char* LongestSeparatrix = "LongestSeparatrix";
constexpr const char* NumberOfBoundaryLoops = "NumberOfBoundaryLoops";
constexpr const char* EulerCharacteristic = "EulerCharacteristic";
}

#endif
