# QuadLayoutCore: the VTK-free algorithms (DESIGN §1). Plain CMake; added from the top level
# before VTK is found.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(QuadLayoutCore STATIC
  BaseComplex.cxx
  Conflicts.cxx
  ExactGeometry.cxx
  Layout.cxx
  LayoutCheck.cxx
  LayoutLines.cxx
  MeshGenerators.cxx
  PatchRemesher.cxx
  PortGraph.cxx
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
target_link_libraries(QuadLayoutCore PUBLIC Eigen3::Eigen)
target_compile_options(QuadLayoutCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
install(TARGETS QuadLayoutCore EXPORT QuadLayout
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
