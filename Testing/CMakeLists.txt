find_package(GTest REQUIRED)
include(GoogleTest)

set(shared_dir_definition "QL_SHARED_DIR=\"${QUADLAYOUT_SHARED_DIR}\"")

# --- Core: VTK-free algorithms.
add_executable(QuadLayoutCoreTests
  Core/TestQuadMesh.cxx
  Core/TestValidateQuadMesh.cxx
  Core/TestBaseComplex.cxx
  Core/TestPortGraph.cxx
  Core/TestConflicts.cxx
  Core/TestLayout.cxx
  Core/TestPatchRemesher.cxx
  Core/TestConstrainedMatching.cxx
  Core/TestOptimalLayout.cxx
  Common/BaseComplexChecks.cxx)
target_link_libraries(QuadLayoutCoreTests PRIVATE QuadLayoutCore GTest::gtest_main)
target_compile_definitions(QuadLayoutCoreTests PRIVATE ${shared_dir_definition})
target_include_directories(QuadLayoutCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
gtest_discover_tests(QuadLayoutCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)

# --- Filters and readers: the VTK side, and the checks on the shared real meshes.
add_executable(QuadLayoutFiltersTests
  Filters/TestQuadMeshValidator.cxx
  Filters/TestSingularityExtractor.cxx
  Filters/TestSharedMeshes.cxx
  Filters/TestLayoutSharedMeshes.cxx
  Filters/TestPortGraphBuilder.cxx
  Filters/TestOptimalLayoutSharedMeshes.cxx
  Filters/TestQuadLayoutRemesher.cxx
  Filters/TestRemeshSharedMeshes.cxx
  Filters/TestPortGraphSharedMeshes.cxx
  Filters/FilterTestUtilities.cxx
  Common/BaseComplexChecks.cxx
  Common/SurfaceDistance.cxx)
target_link_libraries(QuadLayoutFiltersTests PRIVATE
  QuadLayout::Filters QuadLayout::Readers QuadLayoutCore VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel GTest::gtest_main)
target_include_directories(QuadLayoutFiltersTests PRIVATE
  "${CMAKE_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_compile_definitions(QuadLayoutFiltersTests PRIVATE ${shared_dir_definition})
gtest_discover_tests(QuadLayoutFiltersTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60)

# --- Readers and writers: every format, every error path, fuzzed input, the shared meshes.
add_executable(QuadLayoutReadersTests
  Readers/ReaderTestUtilities.cxx
  Readers/TestQuadMeshOBJReader.cxx
  Readers/TestQuadMeshOFFReader.cxx
  Readers/TestQuadMeshReader.cxx
  Readers/TestQuadMeshWriters.cxx
  Readers/TestReaderFuzz.cxx
  Readers/TestSharedMeshFiles.cxx)
target_link_libraries(QuadLayoutReadersTests PRIVATE
  QuadLayout::Readers VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  GTest::gtest_main)
target_compile_definitions(QuadLayoutReadersTests PRIVATE
  "QL_SHARED_DIR=\"${QUADLAYOUT_SHARED_DIR}\"")
gtest_discover_tests(QuadLayoutReadersTests TEST_PREFIX "Readers." DISCOVERY_TIMEOUT 60)

# --- Benchmarks (Google Benchmark), not run by ctest.
add_subdirectory(Benchmarks)

# --- The command-line program, as users run it.
add_subdirectory(CLI)

# --- Python: the wrapped modules through the interpreter VTK was built for.
if (QUADLAYOUT_WRAP_PYTHON)
  quadlayout_add_smoke_test(NAME Python.PipelineDefaultInput EXPECT "PASSED"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPipeline.py")
  quadlayout_add_smoke_test(NAME Python.PipelineSharedMesh EXPECT "PASSED"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPipeline.py"
      "${QUADLAYOUT_SHARED_DIR}/data/real/osd_catmark_pawn.obj")
  quadlayout_add_smoke_test(NAME Python.ParaViewProxiesMatchCxx EXPECT "PASSED"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestParaViewXml.py"
      "${CMAKE_SOURCE_DIR}/ParaView/QuadLayoutFilters.xml"
      "${CMAKE_SOURCE_DIR}/ParaView/QuadLayoutReaders.xml")
endif ()

# --- ParaView: the plugin loaded in pvpython runs every proxy on a shared mesh.
if (QUADLAYOUT_BUILD_PARAVIEW_PLUGIN)
  find_program(QUADLAYOUT_PVPYTHON pvpython DOC "ParaView's pvpython, for the plugin test")
  quadlayout_add_smoke_test(NAME ParaView.Plugin EXPECT "PASSED"
    COMMAND "${QUADLAYOUT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_plugin.py"
      "$<TARGET_FILE:QuadLayout>" "${QUADLAYOUT_SHARED_DIR}/data/real/osd_catmark_pawn.obj"
      "${CMAKE_CURRENT_BINARY_DIR}")
endif ()
