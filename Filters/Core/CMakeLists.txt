# QuadLayoutCore: the VTK-free algorithms (DESIGN §1). Plain CMake; added from the top level
# before VTK is found.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LEMON REQUIRED IMPORTED_TARGET GLOBAL lemon)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET GLOBAL cbc osi-clp)

add_library(QuadLayoutCore STATIC
  BaseComplex/BaseComplex.cxx
  BaseComplex/TraceSeparatrices.cxx
  Layout/Layout.cxx
  Layout/LayoutCheck.cxx
  Layout/OptimalLayout.cxx
  Layout/PatchCount.cxx
  Layout/PatchGridLayout.cxx
  Layout/SelectedLine.cxx
  Matching/CbcMipSolver.cxx
  Matching/CliqueCover.cxx
  Matching/ConstrainedMatching.cxx
  Matching/MatchingBranchAndBound.cxx
  Matching/MatchingCheck.cxx
  Matching/MatchingMip.cxx
  Matching/MatchingPortfolio.cxx
  Matching/MatchingProbing.cxx
  Matching/MinCostMatching.cxx
  Mesh/FeatureCurves.cxx
  Mesh/FeatureCut.cxx
  Mesh/MeshGenerators.cxx
  Mesh/QuadMesh.cxx
  Mesh/ValidateQuadMesh.cxx
  Pairs/PairCrossings.cxx
  Pairs/PairGroups.cxx
  Pairs/PairRemovalLayout.cxx
  Pairs/PairRemovalProblem.cxx
  Pairs/SingularityPairs.cxx
  PortGraph/Conflicts.cxx
  PortGraph/ExactGeometry.cxx
  PortGraph/PortGraph.cxx
  PortGraph/PortGraphAssembly.cxx
  PortGraph/PortGraphCheck.cxx
  PortGraph/PortGraphProblem.cxx
  PortGraph/RasteriseSeparatrix.cxx
  Remesh/BandGrid.cxx
  Remesh/ChordSizing.cxx
  Remesh/ChordTaper.cxx
  Remesh/PatchParametrisation.cxx
  Remesh/PatchQuality.cxx
  Remesh/FeatureGlue.cxx
  Remesh/GlueClasses.cxx
  Remesh/CountSearch.cxx
  Remesh/FeatureSnapping.cxx
  Remesh/PatchRemesher.cxx
  Remesh/SharpEdgeGuard.cxx
  Remesh/CreaseSharpening.cxx
  Remesh/SlidingLines.cxx
  Remesh/SurfacePoint.cxx
  Remesh/SurfaceSmoothing.cxx
  Remesh/TangentRelaxation.cxx
  Remesh/WorkerPool.cxx)
set_target_properties(QuadLayoutCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(QuadLayoutCore PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(QuadLayoutCore PUBLIC Eigen3::Eigen PRIVATE PkgConfig::LEMON PkgConfig::CBC)
target_compile_options(QuadLayoutCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
# The filters link the core privately and no public header names a core type: shared modules
# carry it inside, static ones need the archive (not its headers) next to them.
if (NOT BUILD_SHARED_LIBS)
  install(TARGETS QuadLayoutCore EXPORT QuadLayout ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif ()
