# QuadLayoutCore: the VTK-free algorithms (DESIGN §1). Plain CMake; added from the top level
# before VTK is found.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LEMON REQUIRED IMPORTED_TARGET GLOBAL lemon)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET GLOBAL cbc osi-clp)

add_library(QuadLayoutCore STATIC
  BaseComplex.cxx
  CbcMipSolver.cxx
  CliqueCover.cxx
  Conflicts.cxx
  ConstrainedMatching.cxx
  ExactGeometry.cxx
  Layout.cxx
  LayoutCheck.cxx
  LayoutLines.cxx
  MatchingBranchAndBound.cxx
  MatchingCheck.cxx
  MatchingMip.cxx
  MatchingProblemGenerators.cxx
  MeshGenerators.cxx
  MinCostMatching.cxx
  OptimalLayout.cxx
  PatchQuality.cxx
  PatchRemesher.cxx
  PortGraph.cxx
  PortGraphAssembly.cxx
  PortGraphCheck.cxx
  PortGraphProblem.cxx
  QuadMesh.cxx
  RasteriseSeparatrix.cxx
  TraceSeparatrices.cxx
  ValidateQuadMesh.cxx)
set_target_properties(QuadLayoutCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(QuadLayoutCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/QuadLayout/Core>)
target_link_libraries(QuadLayoutCore PUBLIC Eigen3::Eigen PRIVATE PkgConfig::LEMON PkgConfig::CBC)
target_compile_options(QuadLayoutCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
install(TARGETS QuadLayoutCore EXPORT QuadLayout
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
