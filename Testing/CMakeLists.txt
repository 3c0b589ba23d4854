find_package(GTest REQUIRED)
include(GoogleTest)

set(shared_dir_definition "QL_SHARED_DIR=\"${QUADLAYOUT_SHARED_DIR}\"")
if (QUADLAYOUT_REQUIRE_SHARED_DATA) # missing shared data fails the tests (Common/SharedData.h)
  add_compile_definitions(QL_REQUIRE_SHARED_DATA=1)
endif ()

# --- Core: VTK-free algorithms, one folder per stage as in Filters/Core.
add_executable(QuadLayoutCoreTests
  Core/Mesh/TestQuadMesh.cxx
  Core/Mesh/TestValidateQuadMesh.cxx
  Core/Mesh/TestFeatureCurves.cxx
  Core/BaseComplex/TestBaseComplex.cxx
  Core/PortGraph/TestPortGraph.cxx
  Core/PortGraph/TestConflicts.cxx
  Core/PortGraph/TestExactGeometry.cxx
  Core/Matching/TestConstrainedMatching.cxx
  Core/Matching/TestMatchingAbort.cxx
  Core/Matching/TestMipSolver.cxx
  Core/Layout/TestLayout.cxx
  Core/Layout/TestOptimalLayout.cxx
  Core/Remesh/TestPatchRemesher.cxx
  Core/Remesh/TestPatchQuality.cxx
  Core/Remesh/TestSurfaceSmoothing.cxx
  Core/Remesh/TestTangentRelaxation.cxx
  Core/Remesh/TestWorkerPool.cxx
  Core/Remesh/TestFeatureSmoothing.cxx
  Core/Remesh/TestSharpEdgeGuard.cxx
  Core/Remesh/TestCreaseSharpening.cxx
  Core/Remesh/TestFeatureGlue.cxx
  Core/Remesh/TestGlueClasses.cxx
  Core/Remesh/TestCountSearch.cxx
  Core/Remesh/TestBandGrid.cxx
  Core/Common/TestUnionFind.cxx
  Core/Pairs/TestPairGroups.cxx
  Core/Pairs/TestSingularityPairs.cxx
  Common/BaseComplexChecks.cxx
  Common/MatchingProblemGenerators.cxx
  Common/RidgeMesh.cxx)
target_link_libraries(QuadLayoutCoreTests PRIVATE QuadLayoutCore GTest::gtest_main)
target_compile_definitions(QuadLayoutCoreTests PRIVATE ${shared_dir_definition})
target_include_directories(QuadLayoutCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common"
  "${CMAKE_CURRENT_SOURCE_DIR}/Core/PortGraph")
gtest_discover_tests(QuadLayoutCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)

# The helpers of the VTK-side suites (toPolyData, readMesh, README tables, surface distance).
add_library(QuadLayoutVtkTestUtilities STATIC
  Common/FilterTestUtilities.cxx
  Common/FoldedPlateChecks.cxx
  Common/BaseComplexChecks.cxx
  Common/ElementQuality.cxx
  Common/SurfaceDistance.cxx)
target_link_libraries(QuadLayoutVtkTestUtilities PUBLIC
  QuadLayout::Filters QuadLayout::Readers QuadLayoutCore VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersVerdict GTest::gtest)
target_include_directories(QuadLayoutVtkTestUtilities PUBLIC
  "${CMAKE_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_compile_definitions(QuadLayoutVtkTestUtilities PUBLIC ${shared_dir_definition})

# --- Filters: one test file per stage filter (and the source), on generated meshes.
add_executable(QuadLayoutFiltersTests
  Filters/TestQuadMeshValidator.cxx
  Filters/TestSingularityExtractor.cxx
  Filters/TestPortGraphBuilder.cxx
  Filters/TestQuadLayoutRemesher.cxx
  Filters/TestOptimalBaseComplex.cxx
  Filters/TestConstrainedMatching.cxx
  Filters/TestQuadMeshSource.cxx
  Filters/TestFeatureCurveExtractor.cxx
  Filters/TestFeatureCut.cxx
  Filters/TestFeatureEdgesFromOBJ.cxx
  Filters/TestSingularityPairRemoval.cxx
  Filters/TestSharedCoreMesh.cxx
  Filters/TestFilterProgress.cxx)
target_link_libraries(QuadLayoutFiltersTests PRIVATE QuadLayoutVtkTestUtilities GTest::gtest_main)
gtest_discover_tests(QuadLayoutFiltersTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60)

# --- Real meshes: the whole pipeline on the team's shared meshes (../shared/data), every
# stage's invariants and the README tables of the data.
add_executable(QuadLayoutRealMeshTests
  RealMeshes/TestBaseComplex.cxx
  RealMeshes/TestPortGraph.cxx
  RealMeshes/TestLayoutOfBaseComplex.cxx
  RealMeshes/TestPatchGridLayout.cxx
  RealMeshes/TestOptimalLayout.cxx
  RealMeshes/TestRemesh.cxx
  RealMeshes/TestFeatureLayout.cxx
  RealMeshes/TestSingularityPairRemoval.cxx
  RealMeshes/TestFeatureRemesh.cxx)
target_link_libraries(QuadLayoutRealMeshTests PRIVATE QuadLayoutVtkTestUtilities
  GTest::gtest_main)
gtest_discover_tests(QuadLayoutRealMeshTests TEST_PREFIX "RealMeshes." DISCOVERY_TIMEOUT 60)

# --- Readers and writers: every format, every error path, fuzzed input, the shared meshes.
add_executable(QuadLayoutReadersTests
  Readers/ReaderTestUtilities.cxx
  Readers/TestQuadMeshOBJReader.cxx
  Readers/TestQuadMeshOFFReader.cxx
  Readers/TestQuadMeshReader.cxx
  Readers/TestQuadMeshWriters.cxx
  Readers/TestQuadMeshFEMWriter.cxx
  Readers/TestReaderFuzz.cxx
  Readers/TestSharedMeshFiles.cxx)
target_link_libraries(QuadLayoutReadersTests PRIVATE
  QuadLayout::Readers VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOExodus "${QUADLAYOUT_GMSH_LIBRARY}" GTest::gtest_main) # Exodus read-back, Gmsh state
target_compile_definitions(QuadLayoutReadersTests PRIVATE
  "QL_SHARED_DIR=\"${QUADLAYOUT_SHARED_DIR}\"")
target_include_directories(QuadLayoutReadersTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
gtest_discover_tests(QuadLayoutReadersTests TEST_PREFIX "Readers." DISCOVERY_TIMEOUT 60)

# --- Benchmarks (Google Benchmark), not run by ctest.
add_subdirectory(Benchmarks)

# --- The command-line program, as users run it.
add_subdirectory(CLI)

# Scripts given a shared mesh skip without it, or fail when the shared data is required.
set(require_mesh_flag)
if (QUADLAYOUT_REQUIRE_SHARED_DATA)
  set(require_mesh_flag --require-mesh)
endif ()

# --- Reliability (issue 14): time limits, determinism, memory budget, malformed input.
add_subdirectory(Reliability)

# --- Python: the wrapped modules through the interpreter VTK was built for.
if (QUADLAYOUT_WRAP_PYTHON)
  quadlayout_add_smoke_test(NAME Python.PipelineDefaultInput EXPECT "PASSED"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPipeline.py")
  quadlayout_add_smoke_test(NAME Python.PipelineSharedMesh EXPECT "PASSED"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPipeline.py"
      "${QUADLAYOUT_SHARED_DIR}/data/real/osd_catmark_pawn.obj" ${require_mesh_flag})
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
      ${require_mesh_flag}
      "$<TARGET_FILE:QuadLayout>" "${QUADLAYOUT_SHARED_DIR}/data/real/osd_catmark_pawn.obj"
      "${CMAKE_CURRENT_BINARY_DIR}")
  # The GUI's help: the .qch the plugin build makes from the XML, embedded in the plugin.
  quadlayout_add_smoke_test(NAME ParaView.HelpPages EXPECT "PASSED"
    COMMAND "${QUADLAYOUT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_help.py"
      "$<TARGET_FILE:QuadLayout>" "${CMAKE_BINARY_DIR}/ParaView/paraview_help/QuadLayout.qch"
      "${CMAKE_SOURCE_DIR}/ParaView/QuadLayoutFilters.xml"
      "${CMAKE_SOURCE_DIR}/ParaView/QuadLayoutReaders.xml")
  # What the first Apply shows (the proxies' display hints).
  quadlayout_add_smoke_test(NAME ParaView.DisplayDefaults EXPECT "PASSED"
    COMMAND "${QUADLAYOUT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_display_defaults.py"
      "$<TARGET_FILE:QuadLayout>" "${QUADLAYOUT_SHARED_DIR}/data/real/osd_catmark_pawn.obj")
  # mpiexec -np 2 pvbatch gives the serial result, without errors from the empty rank.
  find_program(QUADLAYOUT_PVBATCH pvbatch DOC "ParaView's pvbatch")
  find_program(QUADLAYOUT_MPIEXEC NAMES mpiexec mpirun DOC "OpenMPI's mpiexec, for pvbatch")
  if (QUADLAYOUT_PVBATCH AND QUADLAYOUT_MPIEXEC)
    quadlayout_add_smoke_test(NAME ParaView.ParallelPvbatch EXPECT "PASSED"
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/run_parallel.sh" "${QUADLAYOUT_PVBATCH}"
        "${QUADLAYOUT_MPIEXEC}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/pipeline_summary.py"
        "$<TARGET_FILE:QuadLayout>" "${QUADLAYOUT_SHARED_DIR}/data/real/qex_fandisk.obj")
  endif ()
endif ()

# --- Installation: `cmake --install` into a prefix in the build tree, then the CLI
# (Examples/quadlayout) built as a separate project that finds the installed package.
set(consumer_args "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DVTK_DIR=${VTK_DIR}")
if (CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif ()
string(REPLACE ";" "|" consumer_args "${consumer_args}")
string(REPLACE ";" "|" consumer_prefix_path "${CMAKE_PREFIX_PATH}")
add_test(NAME Install.ConsumerBuildsTheCLI COMMAND "${CMAKE_COMMAND}"
  "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test" "-DGENERATOR=${CMAKE_GENERATOR}"
  "-DCONFIGURE_ARGS=${consumer_args}" "-DPREFIX_PATH=${consumer_prefix_path}"
  "-DIN_TREE_CLI=$<TARGET_FILE:quadlayout>"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/ConsumerBuildsTheCLI.cmake")
set_tests_properties(Install.ConsumerBuildsTheCLI PROPERTIES TIMEOUT 900)
